#pragma once
// A minimal ordered JSON object writer for summary.json (and later plan files).
// Non-finite numbers become null, so the output always parses.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace carry::sandbox {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, long long value);
  JsonObject& add(const std::string& key, int value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(const std::string& key, std::uint64_t value);
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonObject& add(const std::string& key, const std::vector<double>& values);
  JsonObject& add(const std::string& key, const std::vector<std::string>& values);
  JsonObject& add(const std::string& key, const JsonObject& value);
  JsonObject& add_null(const std::string& key);

  std::string dump(int indent = 0) const;

  static std::string quote(const std::string& s);
  static std::string number(double x);

 private:
  std::vector<std::pair<std::string, std::string>> fields_;  // key, serialized value
  std::vector<JsonObject> children_;                          // nested, indexed by marker
};

}  // namespace carry::sandbox
