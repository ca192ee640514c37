// A tiny writer for flat JSON objects: the only JSON this project emits.
#pragma once

#include <string>
#include <vector>

namespace raycast {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, long long value);
  JsonObject& add(const std::string& key, int value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(const std::string& key, std::size_t value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(const std::string& key, const std::vector<double>& values);

  std::string str() const { return "{" + body_ + "}"; }

 private:
  void add_raw(const std::string& key, const std::string& json_value);

  std::string body_;  // "key": value pairs written so far, comma separated
};

std::string json_quote(const std::string& text);
std::string json_number(double value);  // finite values as shortest round-trip text; others as null

}  // namespace raycast
