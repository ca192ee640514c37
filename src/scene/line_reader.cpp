#include "scene/line_reader.h"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "scene/scene_error.h"

namespace raycast {

namespace {

// How many bytes of the token std::strtod reads as a number (0: none), and that number.
std::size_t leading_number(const std::string& token, double& value) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return static_cast<std::size_t>(end - begin);
}

// Trailing text after a number that is most likely a typo inside it rather than junk after it:
// a letter that looks like a digit (`3OO`, `1O`, `2l`) or a comma before a digit (`2,4`). Other
// letters (`2.900874b`, in a real course file) and a lone comma (`1.0,`) are tolerated.
bool looks_like_more_digits(const std::string& rest) {
  if (rest.empty()) return false;
  if (std::strchr("OoIl", rest[0]) != nullptr) return true;
  return rest[0] == ',' && rest.size() > 1 && std::isdigit(static_cast<unsigned char>(rest[1]));
}

}  // namespace

std::vector<std::string> split_tokens(const std::string& line) {
  const auto is_space = [&line](std::size_t i) { return std::isspace(static_cast<unsigned char>(line[i])) != 0; };
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(i)) ++i;
    const std::size_t start = i;
    if (i < line.size() && line[i] == '"') {  // to the closing quote, over escaped ones
      for (++i; i < line.size() && line[i] != '"'; ++i)
        if (line[i] == '\\' && i + 1 < line.size()) ++i;
      if (i < line.size()) ++i;
    }
    while (i < line.size() && !is_space(i)) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::string quoted_file_name(const std::string& name) {
  std::string token = "\"";
  for (const char c : name) {
    if (c == '"' || c == '\\') token += '\\';
    token += c;
  }
  return token + "\"";
}

std::string quoted(const std::string& token, std::size_t longest) {
  std::string text = token.substr(0, longest);
  for (char& c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) c = '?';
  }
  return "'" + text + (token.size() > longest ? "...'" : "'");
}

LineReader::LineReader(std::string file, std::size_t line, std::vector<std::string> tokens, GroupedWarnings& warnings)
    : file_(std::move(file)), line_(line), tokens_(std::move(tokens)), warnings_(&warnings) {
  if (tokens_.empty()) tokens_.emplace_back();
}

std::string LineReader::where() const { return file_ + ":" + std::to_string(line_); }

void LineReader::require(std::size_t count, const std::string& what) const {
  if (remaining() < count) fail("expected " + what + ", found " + std::to_string(remaining()));
}

std::string LineReader::next_word() { return tokens_[next_++]; }

std::string LineReader::next_file_name() {
  const std::string token = next_word();
  if (token.empty() || token[0] != '"') return token;
  std::string name;
  for (std::size_t i = 1; i < token.size(); ++i) {
    if (token[i] == '"') {
      if (i + 1 < token.size())
        fail("expected white space after the closing quote of the file name " + quoted(token) + ", found " +
             quoted(token.substr(i + 1)));
      return name;
    }
    if (token[i] == '\\') {
      if (i + 1 == token.size() || (token[i + 1] != '"' && token[i + 1] != '\\'))
        fail("expected \\\" or \\\\ after a backslash in the quoted file name " + quoted(token) +
             " (a backslash in a quoted name is written \\\\)");
      ++i;
    }
    name += token[i];
  }
  fail("expected a closing quote after the file name " + quoted(token));
}

double LineReader::next_number(const std::string& what) {
  if (at_end()) fail("expected " + what + " (a number), found end of line");
  const std::string& token = tokens_[next_];
  double value = 0;
  const std::size_t used = leading_number(token, value);
  if (used == 0) fail("expected " + what + " (a number), found " + quoted(token));
  // strtod turns "nan", "inf" and overflow such as 1e999 into non-finite values.
  if (!std::isfinite(value)) fail("expected " + what + " (a finite number), found " + quoted(token));
  if (std::abs(value) > kLargestSceneNumber) {
    fail("expected " + what + " (a number of magnitude at most 1e100: the squares and products of larger ones " +
         "overflow the intersection arithmetic and quietly give a wrong picture), found " + quoted(token));
  }
  if (used < token.size()) {
    const std::string rest = token.substr(used);
    if (looks_like_more_digits(rest))
      fail("expected " + what + " (a number), found " + quoted(token) + ": " + quoted(rest) +
           " after the digits looks like more of the number (a letter O or l for a digit, a decimal comma), so " +
           token.substr(0, used) + " is probably not what was meant; write it with digits and a point");
    warn("trailing text",
         "read " + quoted(token) + " as " + token.substr(0, used) + " (ignored trailing " + quoted(rest) + ")");
  }
  ++next_;
  return value;
}

float LineReader::next_float(const std::string& what) {
  const std::string token = at_end() ? std::string() : peek();
  const double value = next_number(what);
  // Converting a double beyond FLT_MAX to float is undefined behaviour, so refuse it here.
  if (std::abs(value) > FLT_MAX) {
    fail("expected " + what + " (a number within float range), found " + quoted(token));
  }
  return static_cast<float>(value);
}

Vec3 LineReader::next_vec3(const std::string& what) {
  Vec3 v;
  v.x() = next_number(what + " x");
  v.y() = next_number(what + " y");
  v.z() = next_number(what + " z");
  return v;
}

Vec3f LineReader::next_color(const std::string& what) {
  Vec3f c;
  c.x() = next_float(what + " red");
  c.y() = next_float(what + " green");
  c.z() = next_float(what + " blue");
  return c;
}

Numbers LineReader::next_numbers(const NumberFields& fields, bool more_may_follow, const std::string& after) {
  const std::size_t needed = number_count(fields);
  if (remaining() < needed)
    fail("expected " + std::string(more_may_follow ? "at least " : "") + std::to_string(needed) + " numbers" + after +
         " (" + field_list(fields) + "), found " + std::to_string(remaining()) + ": " +
         missing_fields(fields, remaining()) + " missing");
  Numbers numbers;
  for (const NumberField& field : fields) {
    const bool is_float = field.kind == FieldKind::kFloat || field.kind == FieldKind::kColour;
    for (const std::string& name : component_names(field)) {
      const std::string token = peek();
      numbers.add(token, is_float ? next_float(name) : next_number(name));
    }
    numbers.end_field();
  }
  return numbers;
}

std::size_t LineReader::numbers_ahead() const {
  std::size_t count = 0;
  double value = 0;
  while (next_ + count < tokens_.size() && leading_number(tokens_[next_ + count], value) > 0) {
    ++count;
  }
  return count;
}

bool LineReader::next_is_whole_number() const {
  if (at_end()) return false;
  double value = 0;
  return leading_number(peek(), value) == peek().size();
}

void LineReader::ignore_rest() {
  if (at_end()) return;
  std::string rest;
  for (std::size_t i = next_; i < tokens_.size() && rest.size() <= kQuotedLength; ++i) {
    rest += (i > next_ ? " " : "") + tokens_[i];
  }
  warn("extra values", "ignored extra values " + quoted(rest));
  next_ = tokens_.size();
}

void LineReader::fail(const std::string& message) const {
  throw SceneError(where() + ": " + command() + ": " + message);
}

void LineReader::warn(const std::string& kind, const std::string& message) const {
  warnings_->add(file_, line_, kind, command() + ": " + message);
}

}  // namespace raycast
