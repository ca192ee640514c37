#include "bench/json_fields.h"

#include "core/json_writer.h"

namespace raycast {

JsonFields& JsonFields::add_raw(const std::string& key, const std::string& json_value) {
  if (!body_.empty()) body_ += ", ";
  body_ += json_quote(key) + ": " + json_value;
  return *this;
}

JsonFields& JsonFields::add(const std::string& key, const std::string& value) {
  return add_raw(key, json_quote(value));
}

JsonFields& JsonFields::add(const std::string& key, double value) { return add_raw(key, json_number(value)); }

JsonFields& JsonFields::add(const std::string& key, long long value) { return add_raw(key, std::to_string(value)); }

JsonFields& JsonFields::add(const std::string& key, bool value) { return add_raw(key, value ? "true" : "false"); }

JsonFields& JsonFields::add(const std::string& key, const std::optional<double>& value) {
  return add_raw(key, value ? json_number(*value) : "null");
}

JsonFields& JsonFields::add(const std::string& key, const std::vector<double>& values) {
  std::vector<std::string> items;
  items.reserve(values.size());
  for (double value : values) items.push_back(json_number(value));
  return add_raw(key, json_array(items));
}

JsonFields& JsonFields::add(const std::string& key, const JsonFields& object) { return add_raw(key, object.str()); }

std::string json_array(const std::vector<std::string>& json_values) {
  std::string list = "[";
  for (std::size_t i = 0; i < json_values.size(); ++i) list += (i ? ", " : "") + json_values[i];
  return list + "]";
}

}  // namespace raycast
