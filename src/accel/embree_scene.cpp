#include "accel/embree_scene.h"

#include <stdexcept>
#include <string>

#include "core/cpu_clock.h"
#include "core/stopwatch.h"
#include "shapes/box.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

void user_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* user = static_cast<const EmbreeScene::UserShapes*>(args->geometryUserPtr);
  const Eigen::AlignedBox3f box = bounding_box((*user->shapes)[user->scene_index[args->primID]].get());
  *args->bounds_o =
      RTCBounds{box.min().x(), box.min().y(), box.min().z(), 0, box.max().x(), box.max().y(), box.max().z(), 0};
}

// Any packet width (rtcIntersect1, 8 or 16): each valid lane's ray as Embree holds it, in float,
// tested by the shape's own code between the lane's tnear and its current tfar.
void user_intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* user = static_cast<const EmbreeScene::UserShapes*>(args->geometryUserPtr);
  const Shape& shape = *(*user->shapes)[user->scene_index[args->primID]];
  const unsigned n = args->N;
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const Ray ray{Vec3(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i)),
                  Vec3(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i))};
    const std::optional<Hit> hit = shape.intersect(ray, Interval{RTCRayN_tnear(rays, n, i), RTCRayN_tfar(rays, n, i)});
    if (!hit) continue;
    RTCRayN_tfar(rays, n, i) = float(hit->t);
    RTCHitN_Ng_x(hits, n, i) = float(hit->normal.x());
    RTCHitN_Ng_y(hits, n, i) = float(hit->normal.y());
    RTCHitN_Ng_z(hits, n, i) = float(hit->normal.z());
    RTCHitN_u(hits, n, i) = 0;
    RTCHitN_v(hits, n, i) = 0;
    RTCHitN_primID(hits, n, i) = args->primID;
    RTCHitN_geomID(hits, n, i) = args->geomID;
    RTCHitN_instID(hits, n, i, 0) = args->context->instID[0];
  }
}

// Embree's triangle buffers, written in place (a copy in doubles first would cost more than
// Embree's own memory for a large mesh): three corners of their own and an owner per triangle.
struct TriangleWriter {
  float* vertices;
  unsigned* indices;
  std::vector<std::uint32_t>& owner;  // scene index per Embree triangle
  void add(const Vec3& a, const Vec3& b, const Vec3& c, std::uint32_t index) {
    const std::size_t first = 3 * owner.size();
    const Vec3* corners[3] = {&a, &b, &c};
    for (std::size_t k = 0; k < 3; ++k) {
      for (int axis = 0; axis < 3; ++axis) vertices[3 * (first + k) + std::size_t(axis)] = float((*corners[k])[axis]);
      indices[first + k] = unsigned(first + k);
    }
    owner.push_back(index);
  }
};

constexpr std::size_t kBoxTriangles = 12;

// A box's six faces, two triangles each: on each axis, the face at its minimum and at its maximum.
void add_box_faces(const Box& box, std::uint32_t index, TriangleWriter& out) {
  const Vec3 corner[2] = {box.min(), box.max()};
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Vec3 quad[4];
      for (int k = 0; k < 4; ++k) {
        quad[k][axis] = corner[side][axis];
        quad[k][u] = corner[k == 1 || k == 2][u];
        quad[k][v] = corner[k >= 2][v];
      }
      out.add(quad[0], quad[1], quad[2], index);
      out.add(quad[0], quad[2], quad[3], index);
    }
  }
}

}  // namespace

EmbreeScene::EmbreeScene(const std::vector<std::unique_ptr<Shape>>& shapes, const EmbreeSceneOptions& options) {
  device_ = rtcNewDevice(options.device_config);
  if (!device_)
    throw std::runtime_error("embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, options.quality);
  user_.shapes = &shapes;

  // Which shapes are Embree triangles (a box, twelve), and how many: the buffers' sizes.
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (const auto* triangle = exactly<Triangle>(shapes[i].get()))
      triangles += triangle->degenerate() ? 0 : 1;  // never hit, as Triangle::intersect
    else if (exactly<Box>(shapes[i].get()))
      triangles += kBoxTriangles;
    else
      user_.scene_index.push_back(std::uint32_t(i));
  }
  if (triangles > 0) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geometry, options.quality);
    triangle_owner_.reserve(triangles);
    TriangleWriter out{static_cast<float*>(rtcSetNewGeometryBuffer(
                           geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * triangles)),
                       static_cast<unsigned*>(rtcSetNewGeometryBuffer(
                           geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles)),
                       triangle_owner_};
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const auto index = std::uint32_t(i);
      if (const auto* triangle = exactly<Triangle>(shapes[i].get())) {
        if (triangle->degenerate()) continue;
        const Vec3& a = triangle->vertex_a();
        out.add(a, a + triangle->edge_ab(), a + triangle->edge_ac(), index);
      } else if (const auto* box = exactly<Box>(shapes[i].get())) {
        add_box_faces(*box, index, out);
      }
    }
    rtcCommitGeometry(geometry);
    triangle_geometry_ = rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
  }
  if (!user_.scene_index.empty()) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryBuildQuality(geometry, options.quality);
    rtcSetGeometryUserPrimitiveCount(geometry, unsigned(user_.scene_index.size()));
    rtcSetGeometryUserData(geometry, &user_);
    rtcSetGeometryBoundsFunction(geometry, user_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, user_intersect);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
  }
  const double cpu_start = process_cpu_ms();
  const Stopwatch build;
  rtcCommitScene(scene_);
  build_ms_ = build.elapsed_ms();
  build_cpu_ms_ = process_cpu_ms() - cpu_start;
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

}  // namespace raycast
