// The names of a command's numbers, and what a short line is missing, counted by hand.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "scene/number_fields.h"

using raycast::FieldKind;
using raycast::NumberFields;

namespace {

const NumberFields kCylinderFields = {
    {"base", FieldKind::kPoint}, {"axis", FieldKind::kPoint}, {"radius", FieldKind::kNumber}};

}  // namespace

TEST_CASE("Number fields: a point and a colour are three numbers, each named after its part",
          "[scene][number_fields]") {
  CHECK(raycast::number_count(kCylinderFields) == 7);
  CHECK(raycast::number_count({{"kd", FieldKind::kColour}, {"alpha", FieldKind::kFloat}}) == 4);
  CHECK(raycast::component_names({"centre", FieldKind::kPoint}) ==
        std::vector<std::string>{"centre x", "centre y", "centre z"});
  CHECK(raycast::component_names({"ks", FieldKind::kColour}) ==
        std::vector<std::string>{"ks red", "ks green", "ks blue"});
  CHECK(raycast::component_names({"radius", FieldKind::kNumber}) == std::vector<std::string>{"radius"});
  CHECK(raycast::field_list(kCylinderFields) == "base x y z, axis x y z, radius");
}

TEST_CASE("Number fields: what is missing names whole fields, and only the missing parts of a cut one",
          "[scene][number_fields]") {
  CHECK(raycast::missing_fields(kCylinderFields, 6) == "radius");
  CHECK(raycast::missing_fields(kCylinderFields, 5) == "axis z, radius");
  CHECK(raycast::missing_fields(kCylinderFields, 4) == "axis y z, radius");
  CHECK(raycast::missing_fields(kCylinderFields, 3) == "axis x y z, radius");
  CHECK(raycast::missing_fields(kCylinderFields, 1) == "base y z, axis x y z, radius");
  CHECK(raycast::missing_fields(kCylinderFields, 0) == "base x y z, axis x y z, radius");
  CHECK(raycast::missing_fields(kCylinderFields, 7).empty());
  CHECK(raycast::missing_fields({{"kd", FieldKind::kColour}}, 1) == "kd green blue");
}
