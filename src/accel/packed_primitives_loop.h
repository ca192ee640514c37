// The packed primitives' hot loop, inline: the linear list calls it through one function built
// for each SIMD level (simd_clones.h), and the BVH inlines it into its own traversal, built the
// same ways, so that a leaf's triangles are tested in the traversal's registers.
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

// The `lanes` (1 to 4) slots from slot `block` on against one ray, whose numerators against the
// block's triangles are n. A watching ShapeObserver (ray_walk's) is told of every slot tested, in
// slot order, and whether it became the best.
template <typename ShapeObserver>
inline __attribute__((always_inline)) void PackedPrimitives::test_block(
    const LoadedBlock& loaded, std::uint32_t block, std::uint32_t lanes, const TriangleNumerators<Lanes>& n,
    const Ray& ray, const Vec3& inverse_direction, ClosestSoFar& best, ShapeObserver& observer) const {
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
          best.improved_by(t, slots_[slot].scene_index)) {
        best.take(t, slots_[slot].scene_index, slot, u, v);
        took = true;
      }
    }
    if constexpr (ShapeObserver::kWatches) observer.tested(slots_[slot].scene_index, took, best.t, best_before);
  }
}

inline __attribute__((always_inline)) void PackedPrimitives::make_packet(const Ray* rays,
                                                                         const Vec3* inverse_directions, int ray_count,
                                                                         RayPacket& packet) {
  packet.rays = rays;
  packet.inverse_directions = inverse_directions;
  packet.one_origin = true;
  for (int r = 0; r < ray_count; ++r) {
    for (int axis = 0; axis < 3; ++axis) {
      packet.origin[r][axis] = Lanes{} + rays[r].origin[axis];  // the scalar in every lane
      packet.direction[r][axis] = Lanes{} + rays[r].direction[axis];
    }
    // Bit for bit: -0 and 0 give the same numbers but are kept apart, and a NaN never matches.
    packet.one_origin = packet.one_origin && std::memcmp(&rays[r].origin, &rays[0].origin, sizeof rays[0].origin) == 0;
  }
}

// Each block of four triangles is read once and tested against every active ray of the packet
// while it is in registers: the list is limited by how fast the triangles stream from memory,
// not by the arithmetic. When the rays share their origin (a frame's primary rays), the terms of
// the origin are computed once per block for all of them: the same operations on the same
// numbers, so the same bits, in little more than half the arithmetic.
inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_of_packet(
    const RayPacket& packet, unsigned active, std::uint32_t first, std::uint32_t count, ClosestSoFar* best) const {
  NoShapeObserver no_shape_observer;
  const std::uint32_t end = first + count;
  for (std::uint32_t block = first; block < end; block += kLanes) {
    const LoadedBlock loaded = load_block(block);
    const std::uint32_t lanes = std::min<std::uint32_t>(kLanes, end - block);
    TriangleOriginTerms<Lanes> shared;
    if (packet.one_origin) triangle_origin_terms(packet.origin[0], loaded.a, loaded.e1, loaded.e2, shared);
    for (unsigned rays = active; rays != 0; rays &= rays - 1) {
      const int r = __builtin_ctz(rays);
      TriangleNumerators<Lanes> n;
      if (packet.one_origin) {
        triangle_direction_terms(packet.direction[r], loaded.e1, loaded.e2, shared, n);
      } else {
        triangle_numerators(packet.origin[r], packet.direction[r], loaded.a, loaded.e1, loaded.e2, n);
      }
      test_block(loaded, block, lanes, n, packet.rays[r], packet.inverse_directions[r], best[r], no_shape_observer);
    }
  }
}

inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_inline(const Ray* rays,
                                                                                     const Vec3* inverse_directions,
                                                                                     int ray_count, std::uint32_t first,
                                                                                     std::uint32_t count,
                                                                                     ClosestSoFar* best) const {
  RayPacket packet;
  make_packet(rays, inverse_directions, ray_count, packet);
  closest_in_range_of_packet(packet, (1u << ray_count) - 1, first, count, best);
}

template <typename ShapeObserver>
inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_of_ray(
    const Ray& ray, const Vec3& inverse_direction, const Lanes origin[3], const Lanes direction[3], std::uint32_t first,
    std::uint32_t count, ClosestSoFar& best, ShapeObserver& observer) const {
  const std::uint32_t end = first + count;
  for (std::uint32_t block = first; block < end; block += kLanes) {
    const LoadedBlock loaded = load_block(block);
    TriangleNumerators<Lanes> n;
    triangle_numerators(origin, direction, loaded.a, loaded.e1, loaded.e2, n);
    test_block(loaded, block, std::min<std::uint32_t>(kLanes, end - block), n, ray, inverse_direction, best, observer);
  }
}

}  // namespace raycast
