#pragma once
// An error the user caused: a bad file, value or option. carry exits with 2.

#include <stdexcept>
#include <string>

namespace carry::sandbox {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace carry::sandbox
