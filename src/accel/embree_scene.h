// A scene's shapes in Intel Embree 3, the way Embree's own users integrate it: triangles, and
// boxes as the 12 triangles of their faces (Embree has no box primitive), in one triangle
// geometry; spheres and cylinders as user geometry whose callbacks run our own intersection code
// on any packet width. Shared by --accel embree and the benchmark's yardstick, so that both
// measure the same Embree scene.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "shapes/shape.h"

namespace raycast {

struct EmbreeSceneOptions {
  RTCBuildQuality quality = RTC_BUILD_QUALITY_MEDIUM;  // Embree's default
  // rtcNewDevice's configuration: null for Embree's defaults (a build on every core).
  const char* device_config = nullptr;
};

class EmbreeScene {
 public:
  // Throws std::runtime_error when Embree cannot make its device.
  EmbreeScene(const std::vector<std::unique_ptr<Shape>>& shapes, const EmbreeSceneOptions& options = {});
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene scene() const { return scene_; }
  RTCDevice device() const { return device_; }
  // The scene index of the shape an Embree hit names (a box's face names its box).
  std::uint32_t scene_index(unsigned geom_id, unsigned prim_id) const {
    return geom_id == triangle_geometry_ ? triangle_owner_[prim_id] : user_.scene_index[prim_id];
  }
  bool is_triangle_geometry(unsigned geom_id) const { return geom_id == triangle_geometry_; }
  double build_ms() const { return build_ms_; }          // rtcCommitScene's wall time
  double build_cpu_ms() const { return build_cpu_ms_; }  // and the CPU time of all the process's threads in it

  // What the user-geometry callbacks read: the shapes, and the scene index per user primitive.
  struct UserShapes {
    const std::vector<std::unique_ptr<Shape>>* shapes = nullptr;
    std::vector<std::uint32_t> scene_index;
  };

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  unsigned triangle_geometry_ = RTC_INVALID_GEOMETRY_ID;
  std::vector<std::uint32_t> triangle_owner_;  // scene index per Embree triangle
  UserShapes user_;
  double build_ms_ = 0;
  double build_cpu_ms_ = 0;
};

// One ray for rtcIntersect1 as Embree wants it filled in: no hit yet, every mask bit, time 0.
inline RTCRayHit embree_ray(float origin_x, float origin_y, float origin_z, const float direction[3], float t_near,
                            float t_far) {
  RTCRayHit rayhit;
  rayhit.ray.org_x = origin_x;
  rayhit.ray.org_y = origin_y;
  rayhit.ray.org_z = origin_z;
  rayhit.ray.dir_x = direction[0];
  rayhit.ray.dir_y = direction[1];
  rayhit.ray.dir_z = direction[2];
  rayhit.ray.tnear = t_near;
  rayhit.ray.tfar = t_far;
  rayhit.ray.time = 0;
  rayhit.ray.mask = ~0u;
  rayhit.ray.id = 0;
  rayhit.ray.flags = 0;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rayhit;
}

// Lane `lane` of a packet for rtcIntersect8 or 16, filled in as embree_ray fills one ray.
template <typename RayHitN>
inline void set_embree_lane(RayHitN& rayhit, int lane, float origin_x, float origin_y, float origin_z,
                            const float direction[3], float t_near, float t_far) {
  rayhit.ray.org_x[lane] = origin_x;
  rayhit.ray.org_y[lane] = origin_y;
  rayhit.ray.org_z[lane] = origin_z;
  rayhit.ray.dir_x[lane] = direction[0];
  rayhit.ray.dir_y[lane] = direction[1];
  rayhit.ray.dir_z[lane] = direction[2];
  rayhit.ray.tnear[lane] = t_near;
  rayhit.ray.tfar[lane] = t_far;
  rayhit.ray.time[lane] = 0;
  rayhit.ray.mask[lane] = ~0u;
  rayhit.ray.id[lane] = 0;
  rayhit.ray.flags[lane] = 0;
  rayhit.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
}

// The intersect context for a frame's primary rays, which Embree may trace as coherent.
inline RTCIntersectContext coherent_context() {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  return context;
}

}  // namespace raycast
