#include "accel/embree_accelerator.h"

#include <cmath>
#include <limits>

#include "accel/embree_scene.h"

namespace raycast {
namespace {

#ifdef RAYCAST_TSAN
// ThreadSanitizer cannot see how TBB hands memory from one of its threads to another (neither
// library is built with it), and reports Embree's own hand-overs as races of whatever code of
// ours is on the stack: under it, Embree works on the calling thread alone.
constexpr const char* kDeviceConfig = "threads=1";
#else
constexpr const char* kDeviceConfig = nullptr;  // Embree's defaults: every core
#endif

}  // namespace

struct EmbreeAccelerator::Impl {
  const std::vector<std::unique_ptr<Shape>>& shapes;
  EmbreeScene embree;
  Impl(const std::vector<std::unique_ptr<Shape>>& all, const EmbreeSceneOptions& options)
      : shapes(all), embree(all, options) {}
};

EmbreeAccelerator::EmbreeAccelerator(const std::vector<std::unique_ptr<Shape>>& shapes)
    : impl_(std::make_unique<Impl>(shapes, EmbreeSceneOptions{RTC_BUILD_QUALITY_MEDIUM, kDeviceConfig})) {}

EmbreeAccelerator::~EmbreeAccelerator() = default;

namespace {

float far_end(const Interval& interval) {
  return std::isinf(interval.max) ? std::numeric_limits<float>::infinity() : float(interval.max);
}

// The hit record of Embree's hit (t, the shape, its geometric normal) from the shape's own code
// near Embree's float t, on the exact ray; should the double test disagree at a float-rounded
// edge, Embree's own t and normal stand. Embree's t carries the float rounding of the ray's
// origin and of the vertices, some 1e-7 of their size each, and more at grazing angles: the
// search reaches a hundred times that.
SceneHit settled(const std::vector<std::unique_ptr<Shape>>& shapes, const Ray& ray, const Interval& interval,
                 float embree_t, std::uint32_t index, const Vec3& embree_normal) {
  const double t = double(embree_t);
  const double reach = 1e-5 * (std::abs(t) + ray.origin.cwiseAbs().maxCoeff() + 1);
  if (std::optional<Hit> hit = shapes[index]->intersect(ray, Interval{std::max(interval.min, t - reach), t + reach}))
    return SceneHit{*hit, index};
  Hit hit;
  hit.t = t;
  hit.point = ray.at(t);
  hit.normal = embree_normal.normalized();
  hit.shape = shapes[index].get();
  return SceneHit{hit, index};
}

}  // namespace

std::optional<SceneHit> EmbreeAccelerator::closest_hit(const Ray& ray, const Interval& interval) const {
  const Impl& e = *impl_;
  RTCIntersectContext context = coherent_context();
  const float direction[3] = {float(ray.direction.x()), float(ray.direction.y()), float(ray.direction.z())};
  RTCRayHit rayhit = embree_ray(float(ray.origin.x()), float(ray.origin.y()), float(ray.origin.z()), direction,
                                float(interval.min), far_end(interval));
  rtcIntersect1(e.embree.scene(), &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return settled(e.shapes, ray, interval, rayhit.ray.tfar, e.embree.scene_index(rayhit.hit.geomID, rayhit.hit.primID),
                 Vec3(rayhit.hit.Ng_x, rayhit.hit.Ng_y, rayhit.hit.Ng_z));
}

void EmbreeAccelerator::closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                                     std::optional<SceneHit>* out) const {
  constexpr int kPacket = 8;
  const Impl& e = *impl_;
  RTCIntersectContext context = coherent_context();
  for (std::size_t start = 0; start < count; start += kPacket) {
    alignas(32) RTCRayHit8 rayhit;
    alignas(32) int valid[kPacket];
    for (int lane = 0; lane < kPacket; ++lane) {
      const bool used = start + std::size_t(lane) < count;
      valid[lane] = used ? -1 : 0;
      const Ray& ray = rays[used ? start + std::size_t(lane) : start];
      const float direction[3] = {float(ray.direction.x()), float(ray.direction.y()), float(ray.direction.z())};
      set_embree_lane(rayhit, lane, float(ray.origin.x()), float(ray.origin.y()), float(ray.origin.z()), direction,
                      float(interval.min), far_end(interval));
    }
    rtcIntersect8(valid, e.embree.scene(), &context, &rayhit);
    for (int lane = 0; lane < kPacket && start + std::size_t(lane) < count; ++lane) {
      std::optional<SceneHit>& answer = out[start + std::size_t(lane)];
      if (rayhit.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) {
        answer.reset();
        continue;
      }
      answer = settled(e.shapes, rays[start + std::size_t(lane)], interval, rayhit.ray.tfar[lane],
                       e.embree.scene_index(rayhit.hit.geomID[lane], rayhit.hit.primID[lane]),
                       Vec3(rayhit.hit.Ng_x[lane], rayhit.hit.Ng_y[lane], rayhit.hit.Ng_z[lane]));
    }
  }
}

}  // namespace raycast
