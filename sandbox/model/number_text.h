#pragma once
// A number for people to read: three significant digits ("0.2", "1.5e+03"), as the window's
// values, the slider labels and the status line show them.

#include <cstdio>
#include <string>

namespace carry::sandbox {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace carry::sandbox
