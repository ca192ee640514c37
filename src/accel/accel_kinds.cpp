#include "accel/accel_kinds.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "accel/bvh.h"
#ifdef RAYCAST_HAVE_EMBREE
#include "accel/embree_accelerator.h"
#endif
#include "accel/kdbvh.h"
#include "accel/linear_list.h"
#include "core/stopwatch.h"

namespace raycast {
namespace {

template <typename Structure>
std::unique_ptr<Accelerator> make(const std::vector<std::unique_ptr<Shape>>& shapes) {
  return std::make_unique<Structure>(shapes);
}

}  // namespace

const std::vector<AccelInfo>& accel_table() {
  static const std::vector<AccelInfo> table = {
      {AccelKind::kLinear, "linear", "every shape tested in scene order (the course's list)", true, make<LinearList>},
      {AccelKind::kKdBvh, "kdbvh", "Eigen's KdBVH, median split (the course's tree)", true, make<KdBvh>},
      {AccelKind::kBvh, "bvh", "our own BVH: binned SAH build, up to 8 shapes per leaf", true, make<Bvh>},
#ifdef RAYCAST_HAVE_EMBREE
      {AccelKind::kEmbree, "embree", "Intel Embree 3 (float; boxes as triangles, our code for spheres, cylinders)",
       false, make<EmbreeAccelerator>},
#endif
  };
  return table;
}

const AccelInfo& accel_info(AccelKind kind) {
  const std::vector<AccelInfo>& table = accel_table();
  const auto found =
      std::find_if(table.begin(), table.end(), [kind](const AccelInfo& info) { return info.kind == kind; });
  // Only a kind this build lacks (kEmbree without Embree) can be missing; parse_accel_name never
  // gives one, so reaching here is a caller's mistake, not the user's.
  if (found == table.end())
    throw std::invalid_argument("accel_info: accelerator kind " + std::to_string(int(kind)) + " is not built in");
  return *found;
}

std::string accel_name(AccelKind kind) { return accel_info(kind).name; }

std::optional<AccelKind> parse_accel_name(const std::string& name) {
  for (const AccelInfo& info : accel_table())
    if (name == info.name) return info.kind;
  return std::nullopt;
}

std::string accel_names(const std::string& separator) {
  std::string names;
  for (const AccelInfo& info : accel_table()) names += (names.empty() ? "" : separator) + info.name;
  return names;
}

AccelKind next_accel(AccelKind kind) {
  const std::vector<AccelInfo>& table = accel_table();
  const auto current =
      std::find_if(table.begin(), table.end(), [kind](const AccelInfo& info) { return info.kind == kind; });
  return std::next(current) == table.end() ? table.front().kind : std::next(current)->kind;
}

std::vector<std::string> accels_not_built_in() {
#ifdef RAYCAST_HAVE_EMBREE
  return {};
#else
  return {"embree"};
#endif
}

std::unique_ptr<Accelerator> make_accelerator(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes) {
  return accel_info(kind).make(shapes);
}

BuiltAccelerator build_accelerator(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes) {
  const Stopwatch build;
  BuiltAccelerator built;
  built.structure = make_accelerator(kind, shapes);
  built.build_ms = build.elapsed_ms();
  return built;
}

}  // namespace raycast
