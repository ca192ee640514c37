// The benchmark's synthetic scenes: N random spheres or N random triangles in a box in front
// of a fixed camera, the same for the same seed on every machine.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/camera.h"
#include "shapes/shape.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

enum class SweepKind { kSpheres, kTriangles };

std::string sweep_kind_name(SweepKind kind);  // "spheres", "triangles"
std::optional<SweepKind> parse_sweep_kind(const std::string& name);

struct SweepScene {
  SweepKind kind = SweepKind::kSpheres;
  Camera camera;  // eye at the origin looking down -z
  // The faces the triangles refer to (none for spheres): declared before shapes so that it
  // outlives them, behind a pointer so that moving the scene moves no mesh.
  std::unique_ptr<TriangleMesh> triangles = std::make_unique<TriangleMesh>();
  std::vector<std::unique_ptr<Shape>> shapes;  // in generation order
  Box3 region;                                 // world space, where the shapes' centres lie
  double size = 0;                             // world units: sphere radius, or triangle spread
};

// n shapes of the kind, drawn from a generator seeded with seed (and n, so each scene of a
// sweep is independent of the others). Sizes shrink as n^(-1/3), which keeps the fraction
// of the region's volume they fill the same for every n.
SweepScene make_sweep_scene(SweepKind kind, std::size_t n, std::uint64_t seed);

// The shape counts of a sweep: 1 to max_n (included), points_per_decade per factor of ten,
// rounded to whole numbers, duplicates removed, ascending.
std::vector<std::size_t> sweep_counts(std::size_t max_n, int points_per_decade);

}  // namespace raycast
