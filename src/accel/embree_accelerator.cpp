#include "accel/embree_accelerator.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "shapes/triangle.h"

namespace raycast {
namespace {

// Our context for one query: Embree's own first (it hands its address to the callbacks), then
// the double-precision ray and the best hit of our own shapes, which Embree's float tfar alone
// would round.
struct QueryContext {
  RTCIntersectContext embree;
  const Ray* ray;
  double t_min;
  double best_t;             // the nearest hit of a user-geometry shape so far
  std::uint32_t best_index;  // its scene index
};

struct UserShapes {
  const std::vector<std::unique_ptr<Shape>>* shapes;
  std::vector<std::uint32_t> scene_index;  // per user primitive
};

void user_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* user = static_cast<const UserShapes*>(args->geometryUserPtr);
  const Eigen::AlignedBox3f box = bounding_box((*user->shapes)[user->scene_index[args->primID]].get());
  *args->bounds_o =
      RTCBounds{box.min().x(), box.min().y(), box.min().z(), 0, box.max().x(), box.max().y(), box.max().z(), 0};
}

// rtcIntersect1 calls this with one ray; the shape's own code decides, in double.
void user_intersect(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;
  const auto* user = static_cast<const UserShapes*>(args->geometryUserPtr);
  auto* query = reinterpret_cast<QueryContext*>(args->context);
  auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const std::uint32_t index = user->scene_index[args->primID];
  const Interval interval{query->t_min, std::min(query->best_t, double(rayhit->ray.tfar))};
  const std::optional<Hit> hit = (*user->shapes)[index]->intersect(*query->ray, interval);
  if (!hit) return;
  query->best_t = hit->t;
  query->best_index = index;
  rayhit->ray.tfar = float(hit->t);
  rayhit->hit.geomID = args->geomID;
  rayhit->hit.primID = args->primID;
  rayhit->hit.Ng_x = float(hit->normal.x());
  rayhit->hit.Ng_y = float(hit->normal.y());
  rayhit->hit.Ng_z = float(hit->normal.z());
}

}  // namespace

struct EmbreeAccelerator::Impl {
  const std::vector<std::unique_ptr<Shape>>& shapes;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  unsigned triangle_geometry = RTC_INVALID_GEOMETRY_ID;
  std::vector<std::uint32_t> triangle_index;  // scene index per Embree triangle
  UserShapes user;

  explicit Impl(const std::vector<std::unique_ptr<Shape>>& all) : shapes(all) { user.shapes = &all; }
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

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

EmbreeAccelerator::EmbreeAccelerator(const std::vector<std::unique_ptr<Shape>>& shapes)
    : impl_(std::make_unique<Impl>(shapes)) {
  Impl& e = *impl_;
  e.device = rtcNewDevice(kDeviceConfig);
  if (!e.device)
    throw std::runtime_error("embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  e.scene = rtcNewScene(e.device);

  std::vector<const Triangle*> triangles;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (const auto* triangle = exactly<Triangle>(shapes[i].get())) {
      if (triangle->degenerate()) continue;  // never hit, as Triangle::intersect
      triangles.push_back(triangle);
      e.triangle_index.push_back(std::uint32_t(i));
    } else {
      e.user.scene_index.push_back(std::uint32_t(i));
    }
  }
  if (!triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), 3 * triangles.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), triangles.size()));
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const Vec3& a = triangles[t]->vertex_a();
      const Vec3 corners[3] = {a, a + triangles[t]->edge_ab(), a + triangles[t]->edge_ac()};
      for (int c = 0; c < 3; ++c) {
        for (int axis = 0; axis < 3; ++axis) vertices[(3 * t + c) * 3 + axis] = float(corners[c][axis]);
        indices[3 * t + c] = unsigned(3 * t + c);
      }
    }
    rtcCommitGeometry(geometry);
    e.triangle_geometry = rtcAttachGeometry(e.scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  if (!e.user.scene_index.empty()) {
    RTCGeometry geometry = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, unsigned(e.user.scene_index.size()));
    rtcSetGeometryUserData(geometry, &e.user);
    rtcSetGeometryBoundsFunction(geometry, user_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, user_intersect);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(e.scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(e.scene);
}

EmbreeAccelerator::~EmbreeAccelerator() = default;

std::optional<SceneHit> EmbreeAccelerator::closest_hit(const Ray& ray, const Interval& interval) const {
  const Impl& e = *impl_;
  QueryContext query;
  rtcInitIntersectContext(&query.embree);
  query.ray = &ray;
  query.t_min = interval.min;
  query.best_t = interval.max;
  query.best_index = 0;
  RTCRayHit rayhit;
  rayhit.ray.org_x = float(ray.origin.x());
  rayhit.ray.org_y = float(ray.origin.y());
  rayhit.ray.org_z = float(ray.origin.z());
  rayhit.ray.dir_x = float(ray.direction.x());
  rayhit.ray.dir_y = float(ray.direction.y());
  rayhit.ray.dir_z = float(ray.direction.z());
  rayhit.ray.tnear = float(interval.min);
  rayhit.ray.tfar = std::isinf(interval.max) ? std::numeric_limits<float>::infinity() : float(interval.max);
  rayhit.ray.time = 0;
  rayhit.ray.mask = ~0u;
  rayhit.ray.id = 0;
  rayhit.ray.flags = 0;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(e.scene, &query.embree, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  const bool triangle = rayhit.hit.geomID == e.triangle_geometry;
  const std::uint32_t index = triangle ? e.triangle_index[rayhit.hit.primID] : query.best_index;
  // The hit record from the shape's own code near Embree's t (normal, point); should the
  // double test disagree at a float-rounded edge, Embree's own t and normal stand.
  const double t = triangle ? double(rayhit.ray.tfar) : query.best_t;
  const double reach = std::abs(t) * 1e-5 + 1e-7;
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
