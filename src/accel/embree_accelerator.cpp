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

std::optional<SceneHit> EmbreeAccelerator::closest_hit(const Ray& ray, const Interval& interval) const {
  const Impl& e = *impl_;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // the renderer's rays are a frame's, pixel by pixel
  const float direction[3] = {float(ray.direction.x()), float(ray.direction.y()), float(ray.direction.z())};
  RTCRayHit rayhit =
      embree_ray(float(ray.origin.x()), float(ray.origin.y()), float(ray.origin.z()), direction, float(interval.min),
                 std::isinf(interval.max) ? std::numeric_limits<float>::infinity() : float(interval.max));
  rtcIntersect1(e.embree.scene(), &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  const std::uint32_t index = e.embree.scene_index(rayhit.hit.geomID, rayhit.hit.primID);
  // The hit record from the shape's own code near Embree's float t, on the exact ray; should the
  // double test disagree at a float-rounded edge, Embree's own t and normal stand. Embree's t
  // carries the float rounding of the ray's origin and of the vertices, some 1e-7 of their size
  // each, and more at grazing angles: the search reaches a hundred times that.
  const double t = double(rayhit.ray.tfar);
  const double reach = 1e-5 * (std::abs(t) + ray.origin.cwiseAbs().maxCoeff() + 1);
  if (std::optional<Hit> hit = e.shapes[index]->intersect(ray, Interval{std::max(interval.min, t - reach), t + reach}))
    return SceneHit{*hit, index};
  Hit hit;
  hit.t = t;
  hit.point = ray.at(t);
  hit.normal = Vec3(rayhit.hit.Ng_x, rayhit.hit.Ng_y, rayhit.hit.Ng_z).normalized();
  hit.shape = e.shapes[index].get();
  return SceneHit{hit, index};
}

}  // namespace raycast
