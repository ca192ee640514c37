// A JSON object built field by field, with nested objects and arrays: the benchmark's
// results are a tree, where core/json_writer.h only writes flat records.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace raycast {

class JsonFields {
 public:
  JsonFields& add(const std::string& key, const std::string& value);
  JsonFields& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonFields& add(const std::string& key, double value);  // non-finite values become null
  JsonFields& add(const std::string& key, long long value);
  JsonFields& add(const std::string& key, int value) { return add(key, static_cast<long long>(value)); }
  JsonFields& add(const std::string& key, std::size_t value) { return add(key, static_cast<long long>(value)); }
  JsonFields& add(const std::string& key, bool value);
  JsonFields& add(const std::string& key, const std::optional<double>& value);  // nothing is null
  JsonFields& add(const std::string& key, const std::vector<double>& values);
  JsonFields& add(const std::string& key, const JsonFields& object);
  JsonFields& add_raw(const std::string& key, const std::string& json_value);  // already JSON text

  std::string str() const { return "{" + body_ + "}"; }

 private:
  std::string body_;  // "key": value pairs written so far, comma separated
};

// [a, b, ...] of values that are already JSON text.
std::string json_array(const std::vector<std::string>& json_values);

}  // namespace raycast
