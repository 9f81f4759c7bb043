#pragma once
// A number for people to read: three significant digits ("0.2", "1.5e+03"), as the window's
// values, the slider labels and the status line show them; a formatted number, a vector.

#include <cstdio>
#include <string>

namespace carry::sandbox {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// One number in a printf format ("%.2f s old").
inline std::string formatted(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// A 2-vector in number_text's digits, with its unit: "(0.1, -0.2) m/s".
template <class Vector2>
std::string vector_text(const Vector2& v, const char* unit) {
  return "(" + number_text(v.x()) + ", " + number_text(v.y()) + ") " + unit;
}

}  // namespace carry::sandbox
