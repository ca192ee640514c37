// The scene's shapes in the form the hot loops read: triangles as structure-of-arrays doubles
// (first vertex and two edges), tested four at a time by one Möller–Trumbore kernel, and the
// few analytic shapes in small arrays by kind. No virtual call, optional or allocation per test.
// The linear list packs the shapes in scene order; the BVH packs them in the order of its leaves.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/accelerator.h"

namespace raycast {

// The closest hit found so far along one ray, by the accelerators' rule: smallest t, and on
// an exact tie the shape that comes first in the scene.
struct ClosestSoFar {
  double t_min = kRayEpsilon;  // hits must lie beyond this (the query's interval.min)
  double t = 0;                // the best t so far; the query's interval.max until found
  std::uint32_t index = 0;     // scene index of the best shape (when found)
  bool found = false;

  ClosestSoFar() = default;
  explicit ClosestSoFar(const Interval& interval) : t_min(interval.min), t(interval.max) {}
  bool improved_by(double candidate_t, std::uint32_t candidate_index) const {
    return candidate_t < t || (found && candidate_t == t && candidate_index < index);
  }
  void take(double candidate_t, std::uint32_t candidate_index) {
    t = candidate_t;
    index = candidate_index;
    found = true;
  }
};

class PackedPrimitives {
 public:
  // Packs shapes[order[0]], shapes[order[1]], ... into slots 0, 1, ...
  PackedPrimitives(const std::vector<std::unique_ptr<Shape>>& shapes, const std::vector<std::uint32_t>& order);

  std::size_t size() const { return scene_index_.size(); }

  static constexpr int kMaxPacket = 8;  // rays one call may test together

  // Tests slots [first, first + count) against each of rays[0 .. ray_count) (at most kMaxPacket)
  // and improves its best[r]. inverse_directions[r] is 1 / rays[r].direction per axis.
  void closest_in_range(const Ray* rays, const Vec3* inverse_directions, int ray_count, std::uint32_t first,
                        std::uint32_t count, ClosestSoFar* best) const;

  // The full hit record of best (found) from its shape: t is bit for bit best.t, since the
  // shape runs the same intersection code.
  std::optional<SceneHit> resolve(const Ray& ray, const ClosestSoFar& best) const;

 private:
  enum class Kind : std::uint8_t { kTriangle = 0, kSphere, kBox, kCylinder, kNothing };

  void test_analytic(const Ray& ray, const Vec3& inverse_direction, std::uint32_t slot, ClosestSoFar& best) const;

  const std::vector<std::unique_ptr<Shape>>& shapes_;  // the scene's shapes, for resolve()
  // Triangle data by component, one entry per slot plus padding to whole blocks of four: ax ay az,
  // e1x e1y e1z, e2x e2y e2z. Slots that hold no usable triangle hold NaN, which never hits.
  std::vector<double> triangle_[9];
  std::vector<std::uint32_t> scene_index_;  // per slot
  std::vector<Kind> kind_;                  // per slot (and padding: kNothing)
  std::vector<std::uint32_t> analytic_;     // per slot: position in that kind's array below
  struct SphereData {
    Vec3 center;
    double radius;
  };
  struct BoxData {
    Vec3 min, max;
  };
  struct CylinderData {
    Vec3 base, axis;
    double radius;
  };
  std::vector<SphereData> spheres_;
  std::vector<BoxData> boxes_;
  std::vector<CylinderData> cylinders_;
};

}  // namespace raycast
