#include "scene/number_fields.h"

namespace raycast {

std::vector<std::string> component_names(const NumberField& field) {
  const std::string name = field.name;
  switch (field.kind) {
    case FieldKind::kPoint: return {name + " x", name + " y", name + " z"};
    case FieldKind::kColour: return {name + " red", name + " green", name + " blue"};
    case FieldKind::kNumber:
    case FieldKind::kFloat: break;
  }
  return {name};
}

std::size_t number_count(const NumberFields& fields) {
  std::size_t count = 0;
  for (const NumberField& field : fields) count += component_names(field).size();
  return count;
}

namespace {

// "centre x y z" for all three of a point, "centre y z" for its last two, "radius" for one.
std::string components_from(const NumberField& field, std::size_t first) {
  const std::vector<std::string> names = component_names(field);
  if (names.size() == 1) return names[0];
  std::string text = field.name;
  for (std::size_t i = first; i < names.size(); ++i) text += names[i].substr(names[i].rfind(' '));
  return text;
}

}  // namespace

std::string field_list(const NumberFields& fields) { return missing_fields(fields, 0); }

std::string missing_fields(const NumberFields& fields, std::size_t found) {
  std::string text;
  std::size_t before = 0;  // numbers in the fields before this one
  for (const NumberField& field : fields) {
    const std::size_t size = component_names(field).size();
    if (found < before + size) {
      const std::size_t first = found > before ? found - before : 0;
      text += (text.empty() ? "" : ", ") + components_from(field, first);
    }
    before += size;
  }
  return text;
}

void Numbers::add(const std::string& token, double value) {
  tokens_.push_back(token);
  values_.push_back(value);
}

Vec3 Numbers::point(std::size_t field) const {
  const std::size_t i = start(field);
  return Vec3(values_[i], values_[i + 1], values_[i + 2]);
}

Vec3f Numbers::colour(std::size_t field) const { return point(field).cast<float>(); }

}  // namespace raycast
