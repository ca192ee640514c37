// The packed primitives' hot loop, inline: the linear list calls it through one function built
// for AVX2 and for plain x86-64, and the BVH inlines it into its own traversal, built the same
// two ways, so that a leaf's triangles are tested in the traversal's registers.
#pragma once

#include <algorithm>
#include <cstring>
#include <limits>

#include "accel/lanes.h"
#include "accel/packed_primitives.h"
#include "shapes/triangle_kernel.h"

namespace raycast {

// Four one-byte flags (0 or 1) read as one little-endian word, as one bit per lane.
inline unsigned analytic_lanes(std::uint32_t flags) {
  return (flags & 1u) | ((flags >> 7) & 2u) | ((flags >> 14) & 4u) | ((flags >> 21) & 8u);
}

// Four slots' triangles, loaded into registers.
struct PackedPrimitives::LoadedBlock {
  Lanes a[3], e1[3], e2[3];
  unsigned analytic;  // a bit for each lane that holds an analytic shape instead
};

inline __attribute__((always_inline)) PackedPrimitives::LoadedBlock PackedPrimitives::load_block(
    std::uint32_t block) const {
  LoadedBlock loaded;
  for (int axis = 0; axis < 3; ++axis) {
    load(loaded.a[axis], &triangle_[axis][block]);
    load(loaded.e1[axis], &triangle_[3 + axis][block]);
    load(loaded.e2[axis], &triangle_[6 + axis][block]);
  }
  std::uint32_t analytic;  // four flags at once
  std::memcpy(&analytic, &is_analytic_[block], sizeof analytic);
  loaded.analytic = analytic == 0 ? 0 : analytic_lanes(analytic);
  return loaded;
}

// The `lanes` (1 to 4) slots from slot `block` on against one ray, whose origin
// and direction are o and d in every lane. A watching ShapeObserver (ray_walk's) is told of every
// slot tested, in slot order, and whether it became the best.
template <typename ShapeObserver>
inline __attribute__((always_inline)) void PackedPrimitives::test_block(
    const LoadedBlock& loaded, std::uint32_t block, std::uint32_t lanes, const Lanes o[3], const Lanes d[3],
    const Ray& ray, const Vec3& inverse_direction, ClosestSoFar& best, ShapeObserver& observer) const {
  TriangleNumerators<Lanes> n;
  triangle_numerators(o, d, loaded.a, loaded.e1, loaded.e2, n);
  LaneMask may_hit;
  triangle_may_hit(n, best.t_min, best.search_limit(), may_hit);
  // Only the first `lanes` lanes are this range's: the others belong to the next slots.
  const unsigned in_range = (1u << lanes) - 1;
  const unsigned candidates = lane_bits(may_hit) & in_range;
  if (!ShapeObserver::kWatches && (candidates | (loaded.analytic & in_range)) == 0) return;
  // In slot order, so that within a block the earlier scene shape also wins a tie. Each
  // candidate's decision is triangle_hit on its lane's numerators, exactly as Triangle::intersect
  // decides.
  for (std::uint32_t lane = 0; lane < lanes; ++lane) {
    const std::uint32_t slot = block + lane;
    const double best_before = best.found ? best.t : std::numeric_limits<double>::infinity();
    bool took = false;
    if ((loaded.analytic >> lane) & 1) {
      took = test_analytic(ray, inverse_direction, slot, best);
    } else if ((candidates >> lane) & 1) {
      const TriangleNumerators<double> lane_numerators{n.det[lane], n.u_num[lane], n.v_num[lane], n.t_num[lane]};
      double t = 0, u = 0, v = 0;
      if (triangle_hit(lane_numerators, best.t_min, best.search_limit(), t, u, v) &&
          best.improved_by(t, scene_index_[slot])) {
        best.take(t, scene_index_[slot]);
        took = true;
      }
    }
    if constexpr (ShapeObserver::kWatches) observer.tested(scene_index_[slot], took, best.t, best_before);
  }
}

// Each block of four triangles is read once and tested against every ray of the packet while
// it is in registers: the list is limited by how fast the triangles stream from memory, not by
// the arithmetic.
inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_inline(const Ray* rays,
                                                                                     const Vec3* inverse_directions,
                                                                                     int ray_count, std::uint32_t first,
                                                                                     std::uint32_t count,
                                                                                     ClosestSoFar* best) const {
  NoShapeObserver no_shape_observer;
  Lanes o[kMaxPacket][3], d[kMaxPacket][3];
  for (int r = 0; r < ray_count; ++r) {
    for (int axis = 0; axis < 3; ++axis) {
      o[r][axis] = Lanes{} + rays[r].origin[axis];  // the scalar in every lane
      d[r][axis] = Lanes{} + rays[r].direction[axis];
    }
  }
  const std::uint32_t end = first + count;
  for (std::uint32_t block = first; block < end; block += kLanes) {
    const LoadedBlock loaded = load_block(block);
    const std::uint32_t lanes = std::min<std::uint32_t>(kLanes, end - block);
    for (int r = 0; r < ray_count; ++r)
      test_block(loaded, block, lanes, o[r], d[r], rays[r], inverse_directions[r], best[r], no_shape_observer);
  }
}

template <typename ShapeObserver>
inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_of_ray(
    const Ray& ray, const Vec3& inverse_direction, const Lanes origin[3], const Lanes direction[3], std::uint32_t first,
    std::uint32_t count, ClosestSoFar& best, ShapeObserver& observer) const {
  const std::uint32_t end = first + count;
  for (std::uint32_t block = first; block < end; block += kLanes)
    test_block(load_block(block), block, std::min<std::uint32_t>(kLanes, end - block), origin, direction, ray,
               inverse_direction, best, observer);
}

}  // namespace raycast
