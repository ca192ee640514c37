// The accelerator kinds' one table and the functions that read it: names both ways, the order
// `b` cycles in, the kinds this build lacks, and the factory building the kind asked for.
#include <catch2/catch.hpp>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "accel/bvh.h"
#include "accel/kdbvh.h"
#include "accel/linear_list.h"
#include "shapes/sphere.h"

using namespace raycast;

namespace {

// The kinds this build holds, as the README lists them.
std::vector<std::string> expected_names() {
#ifdef RAYCAST_HAVE_EMBREE
  return {"linear", "kdbvh", "bvh", "embree"};
#else
  return {"linear", "kdbvh", "bvh"};
#endif
}

}  // namespace

TEST_CASE("Accelerator kinds: the table lists linear first, then kdbvh, bvh and what else is built in",
          "[accel][accel_kinds]") {
  const std::vector<AccelInfo>& table = accel_table();
  std::vector<std::string> names;
  for (const AccelInfo& info : table) names.push_back(info.name);
  CHECK(names == expected_names());
  REQUIRE(!table.empty());
  CHECK(table.front().kind == AccelKind::kLinear);
  for (const AccelInfo& info : table) {
    INFO(info.name);
    CHECK(std::string(info.description).size() > 10);
    CHECK(info.make != nullptr);
  }
  CHECK(accel_names("|") == (table.size() == 4 ? "linear|kdbvh|bvh|embree" : "linear|kdbvh|bvh"));
  CHECK(accel_names(", ") == (table.size() == 4 ? "linear, kdbvh, bvh, embree" : "linear, kdbvh, bvh"));
}

TEST_CASE("Accelerator kinds: every name parses to its kind and back, and nothing else parses",
          "[accel][accel_kinds]") {
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const std::optional<AccelKind> kind = parse_accel_name(info.name);
    REQUIRE(kind);
    CHECK(*kind == info.kind);
    CHECK(accel_name(info.kind) == info.name);
    CHECK(&accel_info(info.kind) == &info);
  }
  for (const char* other : {"", "Linear", "LINEAR", " linear", "linear ", "kd-bvh", "kdtree", "bvh2", "list"}) {
    INFO("'" << other << "'");
    CHECK_FALSE(parse_accel_name(other));
  }
}

TEST_CASE("Accelerator kinds: a kind this build lacks is known by name but parses to nothing", "[accel][accel_kinds]") {
#ifdef RAYCAST_HAVE_EMBREE
  CHECK(accels_not_built_in().empty());
#else
  CHECK(accels_not_built_in() == std::vector<std::string>{"embree"});
#endif
  for (const std::string& missing : accels_not_built_in()) {
    INFO(missing);
    CHECK_FALSE(parse_accel_name(missing));
    CHECK(accel_names("|").find(missing) == std::string::npos);
  }
  // A kind outside the table is refused with an exception, not looked up past its end.
  CHECK_THROWS_AS(accel_info(static_cast<AccelKind>(99)), std::invalid_argument);
}

TEST_CASE("Accelerator kinds: next_accel visits every kind once in the table's order, then the list again",
          "[accel][accel_kinds]") {
  const std::vector<AccelInfo>& table = accel_table();
  AccelKind kind = AccelKind::kLinear;
  std::set<AccelKind> seen;
  for (std::size_t i = 0; i < table.size(); ++i) {
    CHECK(kind == table[i].kind);
    seen.insert(kind);
    kind = next_accel(kind);
  }
  CHECK(seen.size() == table.size());
  CHECK(kind == AccelKind::kLinear);
  CHECK(next_accel(table.back().kind) == AccelKind::kLinear);
}

TEST_CASE("Accelerator kinds: the factory builds the structure of the kind asked for, over the shapes given",
          "[accel][accel_kinds]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, -5), 1.0));
  shapes.push_back(std::make_unique<Sphere>(Vec3(3, 0, -8), 2.0));
  const Ray ray{Vec3::Zero(), -Vec3::UnitZ()};
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const BuiltAccelerator built = build_accelerator(info.kind, shapes);
    REQUIRE(built.structure);
    CHECK(built.build_ms >= 0);
    const std::unique_ptr<Accelerator> made = make_accelerator(info.kind, shapes);
    REQUIRE(made);
    for (const Accelerator* structure : {built.structure.get(), made.get()}) {
      CHECK((dynamic_cast<const LinearList*>(structure) != nullptr) == (info.kind == AccelKind::kLinear));
      CHECK((dynamic_cast<const KdBvh*>(structure) != nullptr) == (info.kind == AccelKind::kKdBvh));
      CHECK((dynamic_cast<const Bvh*>(structure) != nullptr) == (info.kind == AccelKind::kBvh));
      CHECK(structure->counts_tests() == info.exact);  // the structures we wrote: exact and counting
      const std::optional<SceneHit> hit = structure->closest_hit(ray, Interval{});
      REQUIRE(hit);
      CHECK(hit->shape_index == 0);
      CHECK(hit->hit.t == Approx(4.0).epsilon(1e-6));  // float precision for Embree
    }
  }
}
