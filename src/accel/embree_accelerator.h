// Intel Embree 3 (Debian's libembree-dev) as one more accelerator: what a user would pick
// instead of writing a tree, in the same binary, timing table and benchmark, integrated as its
// users do (embree_scene.h): triangles, and boxes as 12 triangles, in float; spheres and
// cylinders as user geometry that calls our own intersection code. Embree traces in float and
// knows nothing of scene order, so it agrees with the others on the shape of (nearly) every
// pixel; each hit is then settled by its shape's own code on the exact ray, near Embree's t.
#pragma once

#include <memory>
#include <vector>

#include "accel/accelerator.h"

namespace raycast {

class EmbreeAccelerator final : public Accelerator {
 public:
  explicit EmbreeAccelerator(const std::vector<std::unique_ptr<Shape>>& shapes);
  ~EmbreeAccelerator() override;
  EmbreeAccelerator(const EmbreeAccelerator&) = delete;
  EmbreeAccelerator& operator=(const EmbreeAccelerator&) = delete;

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;
  // Eight rays at a time through rtcIntersect8, as Embree's users trace coherent rays; each hit
  // settled as closest_hit settles it.
  void closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                    std::optional<SceneHit>* out) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // Embree's device and scene, kept out of this header
};

}  // namespace raycast
