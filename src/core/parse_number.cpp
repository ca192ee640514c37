#include "core/parse_number.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace raycast {
namespace {

// std::from_chars takes no '+', but strtol and strtod did, and "--threads +4" should keep working.
// A sign after the '+' ("+-4") stays an error.
const char* skip_plus(const std::string& text) {
  const char* first = text.data();
  if (text.size() >= 2 && text[0] == '+' && text[1] != '-' && text[1] != '+') ++first;
  return first;
}

}  // namespace

std::optional<long long> parse_whole_number(const std::string& text, long long min_value, long long max_value) {
  const char* last = text.data() + text.size();
  long long value = 0;
  const std::from_chars_result result = std::from_chars(skip_plus(text), last, value, 10);
  if (text.empty() || result.ec != std::errc() || result.ptr != last) return std::nullopt;
  if (value < min_value || value > max_value) return std::nullopt;
  return value;
}

std::optional<double> parse_finite_number(const std::string& text) {
  const char* last = text.data() + text.size();
  double value = 0;
  const std::from_chars_result result = std::from_chars(skip_plus(text), last, value, std::chars_format::general);
  if (text.empty() || result.ec != std::errc() || result.ptr != last || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace raycast
