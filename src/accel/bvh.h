// Our own bounding volume hierarchy: a binned surface-area-heuristic build (pbrt-v4's and
// madmann91/bvh's builders are the models), gathered into nodes of eight children whose boxes
// one SIMD pass tests together (bvh_wide.h), and a nearest-child-first traversal with a fixed
// stack. Leaves hold up to kMaxLeaf shapes, packed in leaf order and tested like the linear list.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/accelerator.h"
#include "accel/bvh_wide.h"
#include "accel/packed_primitives.h"

namespace raycast {

class Bvh final : public Accelerator {
 public:
  static constexpr int kMaxLeaf = 8;  // shapes in a leaf at most (unless they cannot be told apart)

  explicit Bvh(const std::vector<std::unique_ptr<Shape>>& shapes);

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;
  ClosestShape closest_shape(const Ray& ray, const Interval& interval) const override;
  // Packets of up to eight rays traced together (traverse_packet in bvh.cpp), each answer the
  // one-ray query's. A packet's hit records are made two packets later, once what they read has
  // been fetched while the next packets were traced: given more than two packets' rays, the
  // memory waits of the records overlap the traversals.
  void closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                    std::optional<SceneHit>* out) const override;
  void closest_shapes(const Ray* rays, std::size_t count, const Interval& interval, ClosestShape* out) const override;
  bool counts_tests() const override { return true; }
  std::optional<SceneHit> closest_hit_counted(const Ray& ray, const Interval& interval,
                                              TraversalCounts& counts) const override;
  std::optional<SceneHit> closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const override;

  int box_levels() const override;  // the root's box, then each level of wide nodes' children
  std::vector<Box3> boxes_at_level(int level) const override;
  std::vector<Box3> leaf_boxes() const override;

  const WideNodes& nodes() const { return nodes_; }
  const PackedPrimitives& primitives() const { return primitives_; }  // the shapes in leaf order

  // The query's traversals are built by hand for each SIMD level (bvh.cpp), and the queries run
  // the best this CPU has. For the tests, which run every build the CPU can: whether build runs
  // here, and each ray's answer from that build's one-ray and packet traversals.
  enum class Build { kPlain, kAvx2, kAvx512 };
  static bool build_runs_here(Build build);
  void closest_shapes_built_for(Build build, const Ray* rays, std::size_t count, ClosestShape* one_by_one,
                                ClosestShape* in_packets) const;

 private:
  Bvh(const std::vector<std::unique_ptr<Shape>>& shapes, BvhBuild&& build);

  // The traversal, built for each SIMD level (core/simd_clones.h); the walk only for plain x86-64.
  void find_closest(const Ray& ray, ClosestSoFar& best) const;
  void find_closest_counted(const Ray& ray, ClosestSoFar& best, TraversalCounts& counts) const;
  void find_closest_walked(const Ray& ray, ClosestSoFar& best, RayWalk& walk) const;
  void find_closest_packet(const Ray* rays, int count, ClosestSoFar* best) const;  // count 1 to 8
  // The packet of rays[start, start + up to 8) into best, each from interval; its ray count.
  int trace_packet(const Ray* rays, std::size_t count, std::size_t start, const Interval& interval,
                   ClosestSoFar* best) const;

  WideNodes nodes_;              // nodes_[0] is the root (none for an empty scene)
  Box3 root_box_;                // the union of the root's child boxes, world space: tested first
  PackedPrimitives primitives_;  // the shapes in leaf order
};

}  // namespace raycast
