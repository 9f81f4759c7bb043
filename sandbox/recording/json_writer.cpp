#include "sandbox/recording/json_writer.h"

#include <cmath>
#include <cstdio>

namespace carry::sandbox {

namespace {
// A nested object is stored as this marker followed by its index in children_.
const std::string kChild = std::string("\x01", 1);
}  // namespace

std::string JsonObject::quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string JsonObject::number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

JsonObject& JsonObject::add(const std::string& key, double value) {
  fields_.emplace_back(key, number(value));
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, long long value) {
  fields_.emplace_back(key, std::to_string(value));
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, std::uint64_t value) {
  fields_.emplace_back(key, std::to_string(value));
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, bool value) {
  fields_.emplace_back(key, value ? "true" : "false");
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
  fields_.emplace_back(key, quote(value));
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + number(values[i]);
  fields_.emplace_back(key, s + "]");
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<std::string>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + quote(values[i]);
  fields_.emplace_back(key, s + "]");
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const JsonObject& value) {
  fields_.emplace_back(key, kChild + std::to_string(children_.size()));
  children_.push_back(value);
  return *this;
}
JsonObject& JsonObject::add_null(const std::string& key) {
  fields_.emplace_back(key, "null");
  return *this;
}

std::string JsonObject::dump(int indent) const {
  const std::string pad(indent + 2, ' ');
  std::string out = "{\n";
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const auto& [key, value] = fields_[i];
    out += pad + quote(key) + ": ";
    if (value.rfind(kChild, 0) == 0)
      out += children_[std::stoul(value.substr(1))].dump(indent + 2);
    else
      out += value;
    out += i + 1 < fields_.size() ? ",\n" : "\n";
  }
  return out + std::string(indent, ' ') + "}";
}

}  // namespace carry::sandbox
