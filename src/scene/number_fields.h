// The numbers a scene command's line starts with, named for its messages: "cylinder: expected
// 7 numbers (base x y z, axis x y z, radius), found 6: radius missing". The command table
// (scene_file.cpp) gives each command its fields; LineReader::next_numbers reads them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/math.h"

namespace raycast {

enum class FieldKind {
  kNumber,  // one double
  kFloat,   // one number within float range (a material's)
  kPoint,   // three doubles, "NAME x", "NAME y", "NAME z"
  kColour,  // three floats, "NAME red", "NAME green", "NAME blue"
};

struct NumberField {
  const char* name;  // "centre", "radius": what the messages call it
  FieldKind kind;
};

using NumberFields = std::vector<NumberField>;

// How many numbers the fields hold in all (a point or a colour is three).
std::size_t number_count(const NumberFields& fields);

// "base x y z, axis x y z, radius".
std::string field_list(const NumberFields& fields);

// What is missing when only found of the numbers are there: "radius", "centre z, radius",
// "axis x y z, radius" (a point or colour partly there names only its missing parts).
std::string missing_fields(const NumberFields& fields, std::size_t found);

// The name each number of a field is read by: "radius", "centre x", "kd blue".
std::vector<std::string> component_names(const NumberField& field);

// A line's numbers, read field by field; accessed by the field's index in its list.
class Numbers {
 public:
  void add(const std::string& token, double value);
  void end_field() { field_start_.push_back(values_.size()); }

  double number(std::size_t field) const { return values_[start(field)]; }
  float real(std::size_t field) const { return static_cast<float>(number(field)); }
  Vec3 point(std::size_t field) const;
  Vec3f colour(std::size_t field) const;
  const std::string& token(std::size_t field) const { return tokens_[start(field)]; }  // as written

 private:
  std::size_t start(std::size_t field) const { return field == 0 ? 0 : field_start_[field - 1]; }

  std::vector<double> values_;
  std::vector<std::string> tokens_;
  std::vector<std::size_t> field_start_;  // index in values_ just past each field
};

}  // namespace raycast
