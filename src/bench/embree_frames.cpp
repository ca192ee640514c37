#include "bench/embree_frames.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace raycast {
namespace {

// The camera's axes in float: a primary ray as a user of Embree makes one, without doubles.
struct FloatImageRays {
  float eye[3], right[3], up[3], forward[3];
  float step_x, step_y;  // 2 / width, 2 / height
  explicit FloatImageRays(const ImageRays& rays) : step_x(2.0f / float(rays.width)), step_y(2.0f / float(rays.height)) {
    for (int axis = 0; axis < 3; ++axis) {
      eye[axis] = float(rays.eye[axis]);
      right[axis] = float(rays.right[axis]);
      up[axis] = float(rays.up[axis]);
      forward[axis] = float(rays.forward[axis]);
    }
  }
  // The unit direction through the centre of pixel (x, y), y = 0 the bottom row.
  void direction(int x, int y, float d[3]) const {
    const float dx = (float(x) + 0.5f) * step_x - 1.0f, dy = (float(y) + 0.5f) * step_y - 1.0f;
    for (int axis = 0; axis < 3; ++axis) d[axis] = dx * right[axis] + dy * up[axis] + forward[axis];
    const float scale = 1.0f / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int axis = 0; axis < 3; ++axis) d[axis] *= scale;
  }
};

constexpr float kInfinity = std::numeric_limits<float>::infinity();

void single_frame(const EmbreeScene& scene, const FloatImageRays& camera, int width, int height,
                  std::vector<EmbreeRawHit>& out) {
  RTCIntersectContext context = coherent_context();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float d[3];
      camera.direction(x, y, d);
      RTCRayHit rayhit = embree_ray(camera.eye[0], camera.eye[1], camera.eye[2], d, float(kRayEpsilon), kInfinity);
      rtcIntersect1(scene.scene(), &context, &rayhit);
      out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = {rayhit.ray.tfar, rayhit.hit.geomID,
                                                                   rayhit.hit.primID};
    }
}

void intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit8* rayhit) {
  rtcIntersect8(valid, scene, context, rayhit);
}
void intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit16* rayhit) {
  rtcIntersect16(valid, scene, context, rayhit);
}

// Tiles of 4 x (N / 4) pixels, row by row; a tile's lanes row by row, those outside the image
// invalid.
template <int N, typename RayHitN>
void packet_frame(const EmbreeScene& scene, const FloatImageRays& camera, int width, int height,
                  std::vector<EmbreeRawHit>& out) {
  constexpr int kTileWidth = 4, kTileHeight = N / 4;
  RTCIntersectContext context = coherent_context();
  for (int tile_y = 0; tile_y < height; tile_y += kTileHeight)
    for (int tile_x = 0; tile_x < width; tile_x += kTileWidth) {
      alignas(64) RayHitN rayhit;
      alignas(64) int valid[N];
      for (int lane = 0; lane < N; ++lane) {
        const int x = tile_x + lane % kTileWidth, y = tile_y + lane / kTileWidth;
        valid[lane] = x < width && y < height ? -1 : 0;
        float d[3];
        camera.direction(x, y, d);
        set_embree_lane(rayhit, lane, camera.eye[0], camera.eye[1], camera.eye[2], d, float(kRayEpsilon), kInfinity);
      }
      intersect(valid, scene.scene(), &context, &rayhit);
      for (int lane = 0; lane < N; ++lane) {
        const int x = tile_x + lane % kTileWidth, y = tile_y + lane / kTileWidth;
        if (valid[lane])
          out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = {rayhit.ray.tfar[lane], rayhit.hit.geomID[lane],
                                                                       rayhit.hit.primID[lane]};
      }
    }
}

}  // namespace

void embree_frame(const EmbreeScene& scene, const ImageRays& rays, int packet, std::vector<EmbreeRawHit>& out) {
  out.resize(std::size_t(rays.width) * std::size_t(rays.height));
  const FloatImageRays camera(rays);
  switch (packet) {
    case 1: return single_frame(scene, camera, rays.width, rays.height, out);
    case 8: return packet_frame<8, RTCRayHit8>(scene, camera, rays.width, rays.height, out);
    case 16: return packet_frame<16, RTCRayHit16>(scene, camera, rays.width, rays.height, out);
    default: throw std::invalid_argument("embree_frame: packets of 1, 8 or 16 rays, not " + std::to_string(packet));
  }
}

bool embree_native_ray16(const EmbreeScene& scene) {
  return rtcGetDeviceProperty(scene.device(), RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
}

}  // namespace raycast
