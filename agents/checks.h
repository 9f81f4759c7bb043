#pragma once
// Input checks for the agents' hot paths: inline and allocation-free, the message is
// built only on failure.

#include <sstream>
#include <stdexcept>

namespace carry::agents::detail {

[[noreturn, gnu::cold, gnu::noinline]] inline void fail(const char* who, const char* what, double value) {
  std::ostringstream msg;
  msg << who << ": " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

/// Throws std::invalid_argument "who: what, got value" unless ok.
inline void require(bool ok, const char* who, const char* what, double value) {
  if (__builtin_expect(!ok, 0)) fail(who, what, value);
}

}  // namespace carry::agents::detail
