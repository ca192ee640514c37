// The packed primitives' hot loop, inline: the linear list calls it through one function built
// for each SIMD level (simd_clones.h), and the BVH inlines it into its own traversal, built the
// same ways, so that a leaf's triangles are tested in the traversal's registers.
#pragma once

#include <algorithm>
#include <cstring>
#include <limits>

#include "accel/lanes.h"
#include "accel/packed_primitives.h"
#include "shapes/box.h"
#include "shapes/box_kernel.h"
#include "shapes/sphere_kernel.h"
#include "shapes/triangle_kernel.h"

namespace raycast {

// Four slots' numbers, loaded into registers.
struct PackedPrimitives::LoadedBlock {
  // A triangle's vertex and edges; a sphere's centre and r^2; a box's corners, or those of a
  // cylinder's box.
  Lanes a[3], e1[3], e2[3];
  unsigned analytic = 0;  // a bit for each lane that holds an analytic shape, not a triangle
  unsigned spheres = 0, boxes = 0, cylinders = 0;
};

inline __attribute__((always_inline)) PackedPrimitives::LoadedBlock PackedPrimitives::load_block(
    std::uint32_t block) const {
  LoadedBlock loaded;
  for (int axis = 0; axis < 3; ++axis) {
    load(loaded.a[axis], &numbers_[axis][block]);
    load(loaded.e1[axis], &numbers_[3 + axis][block]);
    load(loaded.e2[axis], &numbers_[6 + axis][block]);
  }
  static_assert(sizeof(Kind) == 1, "four kinds are read as one word");
  std::uint32_t kinds;
  std::memcpy(&kinds, &kinds_[block], sizeof kinds);
  if (kinds == 0) return loaded;  // four triangles: the common case
  for (int lane = 0; lane < kLanes; ++lane) {
    const auto kind = Kind((kinds >> (8 * lane)) & 0xff);  // little-endian: slot block + lane
    loaded.analytic |= unsigned(kind != Kind::kTriangle) << lane;
    loaded.spheres |= unsigned(kind == Kind::kSphere) << lane;
    loaded.boxes |= unsigned(kind == Kind::kBox) << lane;
    loaded.cylinders |= unsigned(kind == Kind::kCylinder) << lane;
  }
  return loaded;
}

inline __attribute__((always_inline)) unsigned PackedPrimitives::analytic_candidates(
    const LoadedBlock& loaded, const Lanes origin[3], const Lanes direction[3], double direction_squared,
    const Vec3& inverse_direction, const ClosestSoFar& best, BoxCrossing<Lanes>& crossing) const {
  unsigned candidates = 0;
  if (loaded.spheres != 0) {
    Lanes to_origin[3];
    for (int axis = 0; axis < 3; ++axis) to_origin[axis] = origin[axis] - loaded.a[axis];
    // sphere_nearest_t misses where the discriminant is negative; a NaN one it settles itself.
    Lanes discriminant;
    sphere_discriminant(to_origin, direction, direction_squared, loaded.e1[0], discriminant);
    const LaneMask passes_by = discriminant < 0.0;
    candidates |= ~lane_bits(passes_by) & loaded.spheres;
  }
  if ((loaded.boxes | loaded.cylinders) != 0) {
    const Lanes inverse[3] = {Lanes{} + inverse_direction.x(), Lanes{} + inverse_direction.y(),
                              Lanes{} + inverse_direction.z()};
    BoxCrossing<Lanes>& k = crossing;
    box_crossing(loaded.a, loaded.e1, origin, inverse, k);
    // box_nearest_t takes t_enter or t_exit only inside (t_min, limit), and only when
    // t_enter <= t_exit; cylinder_nearest_t asks the same of its box. The limit only shrinks while
    // the block is tested, so this is the widest.
    const LaneMask may_hit = ~(k.t_enter > k.t_exit) & (k.t_exit > best.t_min) & (k.t_enter < best.search_limit());
    candidates |= lane_bits(may_hit) & (loaded.boxes | loaded.cylinders);
  }
  return candidates;
}

// The `lanes` (1 to 4) slots from slot `block` on against one ray (its origin and direction also
// in every lane), whose numerators against the block's triangles are n, when it holds any. A
// watching ShapeObserver (ray_walk's) is told of every slot tested, in slot order, and whether it
// became the best. kMixed is false where the caller knows the block holds triangles only: the
// common case then compiles to the triangle test alone.
template <bool kMixed, typename ShapeObserver>
inline __attribute__((always_inline)) void PackedPrimitives::test_block(
    const LoadedBlock& loaded, std::uint32_t block, std::uint32_t lanes, const TriangleNumerators<Lanes>& n,
    const Lanes origin[3], const Lanes direction[3], double direction_squared, const Ray& ray,
    const Vec3& inverse_direction, ClosestSoFar& best, ShapeObserver& observer) const {
  // Only the first `lanes` lanes are this range's: the others belong to the next slots.
  const unsigned in_range = (1u << lanes) - 1;
  unsigned candidates = 0;
  BoxCrossing<Lanes> crossing;  // the block's boxes' and cylinders' boxes', when it holds any
  if (!kMixed || loaded.analytic == 0) {
    // Triangles only, the common case, in as few steps as the loop can take.
    LaneMask may_hit;
    triangle_may_hit(n, best.t_min, best.search_limit(), may_hit);
    candidates = lane_bits(may_hit) & in_range;
  } else {
    if ((~loaded.analytic & in_range) != 0) {
      LaneMask may_hit;
      triangle_may_hit(n, best.t_min, best.search_limit(), may_hit);
      candidates = lane_bits(may_hit) & ~loaded.analytic;
    }
    candidates |= analytic_candidates(loaded, origin, direction, direction_squared, inverse_direction, best, crossing);
    candidates &= in_range;
  }
  if (!ShapeObserver::kWatches && candidates == 0) return;
  // In slot order, so that within a block the earlier scene shape also wins a tie. Each
  // candidate's decision is triangle_hit on its lane's numerators, exactly as Triangle::intersect
  // decides.
  for (std::uint32_t lane = 0; lane < lanes; ++lane) {
    const std::uint32_t slot = block + lane;
    const double best_before = best.found ? best.t : std::numeric_limits<double>::infinity();
    bool took = false;
    if (((candidates >> lane) & 1) == 0) {
      // Sure to miss: nothing to settle.
    } else if (!kMixed || ((loaded.analytic >> lane) & 1) == 0) {
      const TriangleNumerators<double> lane_numerators{n.det[lane], n.u_num[lane], n.v_num[lane], n.t_num[lane]};
      double t = 0, u = 0, v = 0;
      if (triangle_hit(lane_numerators, best.t_min, best.search_limit(), t, u, v) &&
          best.improved_by(t, slots_[slot].scene_index)) {
        best.take(t, slots_[slot].scene_index, slot, u, v);
        took = true;
      }
    } else if ((loaded.boxes >> lane) & 1) {
      // box_nearest_t's answer from the crossing already in the lanes: the same numbers.
      double t = 0, outward = 0;
      int axis = 0;
      if (box_hit_from_crossing(crossing.t_enter[lane], crossing.t_exit[lane], int(crossing.enter_axis[lane]),
                                int(crossing.exit_axis[lane]), ray.direction, Interval{best.t_min, best.search_limit()},
                                t, axis, outward) &&
          best.improved_by(t, slots_[slot].scene_index)) {
        best.take(t, slots_[slot].scene_index, slot, double(axis), outward);
        took = true;
      }
    } else {
      took = test_analytic(ray, inverse_direction, slot, best);
    }
    if constexpr (ShapeObserver::kWatches) observer.tested(slots_[slot].scene_index, took, best.t, best_before);
  }
}

inline __attribute__((always_inline)) void PackedPrimitives::make_packet(const Ray* rays,
                                                                         const double origin[3][kMaxPacket],
                                                                         const double direction[3][kMaxPacket],
                                                                         const double inverse_direction[3][kMaxPacket],
                                                                         RayPacket& packet) {
  packet.rays = rays;
  std::memcpy(packet.origin, origin, sizeof packet.origin);
  std::memcpy(packet.direction, direction, sizeof packet.direction);
  std::memcpy(packet.inverse_direction, inverse_direction, sizeof packet.inverse_direction);
  for (int r = 0; r < kMaxPacket; ++r) {
    const double d[3] = {direction[0][r], direction[1][r], direction[2][r]};
    squared_length(d, packet.direction_squared[r]);
  }
  // Bit for bit: -0 and 0 give the same numbers but are kept apart, and a NaN never matches.
  std::uint64_t bits[3][kMaxPacket];
  std::memcpy(bits, origin, sizeof bits);
  std::uint64_t differ = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int r = 0; r < kMaxPacket; ++r) differ |= bits[axis][r] ^ bits[axis][0];
  packet.one_origin = differ == 0;
}

// Ray r's numbers of one kind (origin, direction or 1 / d), each axis's in every lane.
inline __attribute__((always_inline)) void broadcast_ray(const double by_axis[3][PackedPrimitives::kMaxPacket], int r,
                                                         Lanes lanes[3]) {
  for (int axis = 0; axis < 3; ++axis) lanes[axis] = Lanes{} + by_axis[axis][r];
}

// Ray r's 1 / d, as the analytic shapes' tests take it.
inline __attribute__((always_inline)) Vec3 inverse_direction_of(const PackedPrimitives::RayPacket& packet, int r) {
  return Vec3(packet.inverse_direction[0][r], packet.inverse_direction[1][r], packet.inverse_direction[2][r]);
}

// Each block of four triangles is read once and tested against every active ray of the packet
// while it is in registers: the list is limited by how fast the triangles stream from memory,
// not by the arithmetic. When the rays share their origin (a frame's primary rays), the terms of
// the origin are computed once per block for all of them: the same operations on the same
// numbers, so the same bits, in little more than half the arithmetic.
template <bool kMixed>
inline __attribute__((always_inline)) void PackedPrimitives::test_block_for_packet(
    const RayPacket& packet, const Lanes (*directions)[3], unsigned active, const LoadedBlock& loaded,
    std::uint32_t block, std::uint32_t lanes, ClosestSoFar* best) const {
  NoShapeObserver no_shape_observer;
  TriangleOriginTerms<Lanes> shared;
  if (packet.one_origin) {
    Lanes origin[3];
    broadcast_ray(packet.origin, 0, origin);
    triangle_origin_terms(origin, loaded.a, loaded.e1, loaded.e2, shared);
  }
  for (unsigned rays = active; rays != 0; rays &= rays - 1) {
    const int r = __builtin_ctz(rays);
    Lanes origin[3];
    broadcast_ray(packet.origin, r, origin);
    TriangleNumerators<Lanes> n;
    if (packet.one_origin) {
      triangle_direction_terms(directions[r], loaded.e1, loaded.e2, shared, n);
    } else {
      triangle_numerators(origin, directions[r], loaded.a, loaded.e1, loaded.e2, n);
    }
    test_block<kMixed>(loaded, block, lanes, n, origin, directions[r], packet.direction_squared[r], packet.rays[r],
                       inverse_direction_of(packet, r), best[r], no_shape_observer);
  }
}

inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_of_packet(
    const RayPacket& packet, unsigned active, std::uint32_t first, std::uint32_t count, ClosestSoFar* best) const {
  const std::uint32_t end = first + count;
  // Each active ray's direction in every lane, once for the range: every block reads it (the
  // linear list's range is the whole scene), and a broadcast from memory folds into an
  // arithmetic operand only on AVX-512.
  Lanes directions[kMaxPacket][3];
  for (unsigned rays = active; rays != 0; rays &= rays - 1)
    broadcast_ray(packet.direction, __builtin_ctz(rays), directions[__builtin_ctz(rays)]);
  for (std::uint32_t block = first; block < end; block += kLanes) {
    const LoadedBlock loaded = load_block(block);
    const std::uint32_t lanes = std::min<std::uint32_t>(kLanes, end - block);
    if (loaded.analytic == 0) {
      test_block_for_packet<false>(packet, directions, active, loaded, block, lanes, best);
    } else if ((~loaded.analytic & ((1u << lanes) - 1)) != 0) {
      test_block_for_packet<true>(packet, directions, active, loaded, block, lanes, best);
    } else {
      const TriangleNumerators<Lanes> none{};  // no triangle here: test_block reads none
      NoShapeObserver no_shape_observer;
      for (unsigned rays = active; rays != 0; rays &= rays - 1) {
        const int r = __builtin_ctz(rays);
        Lanes origin[3];
        broadcast_ray(packet.origin, r, origin);
        test_block<true>(loaded, block, lanes, none, origin, directions[r], packet.direction_squared[r], packet.rays[r],
                         inverse_direction_of(packet, r), best[r], no_shape_observer);
      }
    }
  }
}

inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_inline(const Ray* rays,
                                                                                     const Vec3* inverse_directions,
                                                                                     int ray_count, std::uint32_t first,
                                                                                     std::uint32_t count,
                                                                                     ClosestSoFar* best) const {
  double origin[3][kMaxPacket], direction[3][kMaxPacket], inverse[3][kMaxPacket];
  for (int r = 0; r < kMaxPacket; ++r) {
    const int ray = r < ray_count ? r : 0;  // every lane one of the rays'
    for (int axis = 0; axis < 3; ++axis) {
      origin[axis][r] = rays[ray].origin[axis];
      direction[axis][r] = rays[ray].direction[axis];
      inverse[axis][r] = inverse_directions[ray][axis];
    }
  }
  RayPacket packet;
  make_packet(rays, origin, direction, inverse, packet);
  closest_in_range_of_packet(packet, (1u << ray_count) - 1, first, count, best);
}

template <typename ShapeObserver>
inline __attribute__((always_inline)) void PackedPrimitives::closest_in_range_of_ray(
    const Ray& ray, const Vec3& inverse_direction, const Lanes origin[3], const Lanes direction[3], std::uint32_t first,
    std::uint32_t count, ClosestSoFar& best, ShapeObserver& observer) const {
  const std::uint32_t end = first + count;
  const double d[3] = {ray.direction.x(), ray.direction.y(), ray.direction.z()};
  double direction_squared = 0;
  squared_length(d, direction_squared);
  for (std::uint32_t block = first; block < end; block += kLanes) {
    const LoadedBlock loaded = load_block(block);
    const std::uint32_t lanes = std::min<std::uint32_t>(kLanes, end - block);
    TriangleNumerators<Lanes> n{};
    if (loaded.analytic == 0) {
      triangle_numerators(origin, direction, loaded.a, loaded.e1, loaded.e2, n);
      test_block<false>(loaded, block, lanes, n, origin, direction, direction_squared, ray, inverse_direction, best,
                        observer);
      continue;
    }
    if ((~loaded.analytic & ((1u << lanes) - 1)) != 0)
      triangle_numerators(origin, direction, loaded.a, loaded.e1, loaded.e2, n);
    test_block<true>(loaded, block, lanes, n, origin, direction, direction_squared, ray, inverse_direction, best,
                     observer);
  }
}

}  // namespace raycast
