// Text to numbers for command lines, the same in every locale: the whole text must be the number.
// (The scene reader keeps strtod on purpose: course files rely on its grammar.)
#pragma once

#include <optional>
#include <string>

namespace raycast {

// A base-10 whole number from min_value to max_value, or nothing for anything else: empty text,
// a trailing character, a value out of range. One leading '+' is allowed, as strtol allowed it.
std::optional<long long> parse_whole_number(const std::string& text, long long min_value, long long max_value);

// A finite decimal number such as "5", "-0.25" or "1e3", or nothing (empty, trailing characters,
// "inf", "nan", out of double's range). One leading '+' is allowed.
std::optional<double> parse_finite_number(const std::string& text);

}  // namespace raycast
