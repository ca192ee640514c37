#include "core/json_writer.h"

#include <cmath>
#include <cstdio>

namespace raycast {

std::string json_quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";  // JSON has no infinity or NaN
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  double back = 0;
  for (int digits = 6; digits < 17; ++digits) {  // the shortest text that reads back exactly
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, value);
    if (std::sscanf(shorter, "%lf", &back) == 1 && back == value) return shorter;
  }
  return text;
}

void JsonObject::add_raw(const std::string& key, const std::string& json_value) {
  if (!body_.empty()) body_ += ", ";
  body_ += json_quote(key) + ": " + json_value;
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
  add_raw(key, json_quote(value));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, double value) {
  add_raw(key, json_number(value));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, long long value) {
  add_raw(key, std::to_string(value));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values) {
  std::string list = "[";
  for (std::size_t i = 0; i < values.size(); ++i) list += (i ? ", " : "") + json_number(values[i]);
  add_raw(key, list + "]");
  return *this;
}

}  // namespace raycast
