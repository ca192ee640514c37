#include "accel/packed_primitives.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <limits>

#include "core/next_float.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"
#include "shapes/triangle_kernel.h"

namespace raycast {
namespace {

constexpr int kLanes = 4;  // triangles per kernel call
// Four doubles, and the mask their comparisons give (GCC's vector extensions: the compiler
// uses whatever SIMD the function is built for, AVX2 or SSE2, lane by lane IEEE arithmetic).
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
typedef long LaneMask __attribute__((vector_size(kLanes * sizeof(long))));

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Inline and by reference, so that each target clone keeps the vectors in its own registers.
inline void load(Lanes& lanes, const double* from) {
  std::memcpy(&lanes, from, sizeof lanes);  // unaligned: a leaf may start at any slot
}

// The upper end of the t range a candidate may have: the query's own (open) end until something
// is found, then the best t itself, so that an exact tie is still seen and settled by scene order.
double t_limit(const ClosestSoFar& best) {
  return best.found ? next_double_up(best.t) : best.t;
}

}  // namespace

PackedPrimitives::PackedPrimitives(const std::vector<std::unique_ptr<Shape>>& shapes,
                                   const std::vector<std::uint32_t>& order)
    : shapes_(shapes) {
  // Padding: a block of four read from the last slot of a range stays inside the arrays.
  const std::size_t padded = order.size() + kLanes;
  for (std::vector<double>& component : triangle_) component.assign(padded, kNaN);
  kind_.assign(padded, Kind::kNothing);
  analytic_.assign(order.size(), 0);
  scene_index_.assign(order.begin(), order.end());
  for (std::size_t slot = 0; slot < order.size(); ++slot) {
    const Shape* shape = shapes[order[slot]].get();
    if (const auto* triangle = dynamic_cast<const Triangle*>(shape)) {
      kind_[slot] = Kind::kTriangle;
      if (triangle->degenerate()) continue;  // NaN: never hit, as Triangle::intersect
      const Vec3 parts[3] = {triangle->vertex_a(), triangle->edge_ab(), triangle->edge_ac()};
      for (int part = 0; part < 3; ++part)
        for (int axis = 0; axis < 3; ++axis) triangle_[part * 3 + axis][slot] = parts[part][axis];
    } else if (const auto* sphere = dynamic_cast<const Sphere*>(shape)) {
      kind_[slot] = Kind::kSphere;
      analytic_[slot] = std::uint32_t(spheres_.size());
      spheres_.push_back({sphere->center(), sphere->radius()});
    } else if (const auto* box = dynamic_cast<const Box*>(shape)) {
      kind_[slot] = Kind::kBox;
      analytic_[slot] = std::uint32_t(boxes_.size());
      boxes_.push_back({box->min(), box->max()});
    } else if (const auto* cylinder = dynamic_cast<const Cylinder*>(shape)) {
      kind_[slot] = Kind::kCylinder;
      analytic_[slot] = std::uint32_t(cylinders_.size());
      cylinders_.push_back({cylinder->base(), cylinder->axis(), cylinder->radius()});
    } else {
      throw std::logic_error("PackedPrimitives: a shape of a kind it does not know");
    }
  }
}

void PackedPrimitives::test_analytic(const Ray& ray, const Vec3& inverse_direction, std::uint32_t slot,
                                     ClosestSoFar& best) const {
  // Ties must still be seen, so the interval reaches one step past the best t.
  const Interval interval{best.t_min, t_limit(best)};
  double t = 0;
  bool hit = false;
  switch (kind_[slot]) {
    case Kind::kSphere: {
      const SphereData& s = spheres_[analytic_[slot]];
      hit = sphere_nearest_t(s.center, s.radius, ray, interval, t);
      break;
    }
    case Kind::kBox: {
      const BoxData& b = boxes_[analytic_[slot]];
      int axis = 0;
      double outward = 0;
      hit = box_nearest_t(b.min, b.max, ray, inverse_direction, interval, t, axis, outward);
      break;
    }
    case Kind::kCylinder: {
      const CylinderData& c = cylinders_[analytic_[slot]];
      Vec3 normal;
      hit = cylinder_nearest_t(c.base, c.axis, c.radius, ray, interval, t, normal);
      break;
    }
    case Kind::kTriangle:
    case Kind::kNothing: break;
  }
  if (hit && best.improved_by(t, scene_index_[slot])) best.take(t, scene_index_[slot]);
}

// Built twice, for AVX2 and for plain x86-64, and chosen when the program starts: the same
// lane arithmetic either way, so the same answers. Each block of four triangles is read once
// and tested against every ray of the packet while it is in registers: the list is limited by
// how fast the triangles stream from memory, not by the arithmetic.
__attribute__((target_clones("avx2", "default"))) void PackedPrimitives::closest_in_range(
    const Ray* rays, const Vec3* inverse_directions, int ray_count, std::uint32_t first, std::uint32_t count,
    ClosestSoFar* best) const {
  Lanes o[kMaxPacket][3], d[kMaxPacket][3];
  double t_max[kMaxPacket];
  for (int r = 0; r < ray_count; ++r) {
    for (int axis = 0; axis < 3; ++axis) {
      o[r][axis] = Lanes{} + rays[r].origin[axis];  // the scalar in every lane
      d[r][axis] = Lanes{} + rays[r].direction[axis];
    }
    t_max[r] = t_limit(best[r]);
  }
  const std::uint32_t end = first + count;
  for (std::uint32_t block = first; block < end; block += kLanes) {
    Lanes a[3], e1[3], e2[3];
    for (int axis = 0; axis < 3; ++axis) {
      load(a[axis], &triangle_[axis][block]);
      load(e1[axis], &triangle_[3 + axis][block]);
      load(e2[axis], &triangle_[6 + axis][block]);
    }
    std::uint32_t kinds;  // four slot kinds at once: all zero means four triangles
    std::memcpy(&kinds, &kind_[block], sizeof kinds);
    const std::uint32_t lanes = std::min<std::uint32_t>(kLanes, end - block);
    for (int r = 0; r < ray_count; ++r) {
      TriangleNumerators<Lanes> n;
      triangle_numerators(o[r], d[r], a, e1, e2, n);
      LaneMask may_hit;
      triangle_may_hit(n, best[r].t_min, t_max[r], may_hit);
      if (((may_hit[0] | may_hit[1]) | (may_hit[2] | may_hit[3])) == 0 && kinds == 0) continue;
      // In slot order, so that within a block the earlier scene shape also wins a tie. Each
      // candidate's decision is triangle_hit on its lane's numerators, exactly as
      // Triangle::intersect decides.
      for (std::uint32_t lane = 0; lane < lanes; ++lane) {
        const std::uint32_t slot = block + lane;
        if (kind_[slot] != Kind::kTriangle) {
          test_analytic(rays[r], inverse_directions[r], slot, best[r]);
          t_max[r] = t_limit(best[r]);
          continue;
        }
        if (!may_hit[lane]) continue;
        const TriangleNumerators<double> lane_numerators{n.det[lane], n.u_num[lane], n.v_num[lane], n.t_num[lane]};
        double t = 0, u = 0, v = 0;
        if (triangle_hit(lane_numerators, best[r].t_min, t_max[r], t, u, v) &&
            best[r].improved_by(t, scene_index_[slot])) {
          best[r].take(t, scene_index_[slot]);
          t_max[r] = t_limit(best[r]);
        }
      }
    }
  }
}

std::optional<SceneHit> PackedPrimitives::resolve(const Ray& ray, const ClosestSoFar& best) const {
  if (!best.found) return std::nullopt;
  const Interval around{best.t_min, std::nextafter(best.t, std::numeric_limits<double>::infinity())};
  std::optional<Hit> hit = shapes_[best.index]->intersect(ray, around);
  if (!hit) return std::nullopt;  // cannot happen: the same code found it a moment ago
  return SceneHit{*hit, best.index};
}

}  // namespace raycast
