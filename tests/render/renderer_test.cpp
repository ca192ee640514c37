// render(): a sphere seen head-on against its analytic image (which pixels hit, the depth of
// each, the normal at the centre), the trees against the linear list, previews against the
// full frame, and the pass's bookkeeping: rays, rows handed over, cancel, thread counts.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

#include "accel/accel_kinds.h"
#include "render/renderer.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// A unit sphere at the origin, seen from (0, 0, 5) looking down -z with ry 0.5, in an odd-sized
// image so that the centre pixel's ray runs exactly along the axis.
constexpr int kWidth = 21, kHeight = 15;
constexpr double kEyeZ = 5, kRy = 0.5;

Scene head_on_sphere() {
  return load_text("renderer_sphere", "screen 21 15\ncamera 0 0 5 0.5\nbrdf 0.2 0.4 0.6 0 0 0 1\nsphere 0 0 0 1\n");
}

// The ray through pixel (x, y) leaves o = (0, 0, 5) along d = (a, b, -1) / sqrt(1 + s), with
// a = dx rx, b = dy ry and s = a^2 + b^2. |o + t d|^2 = 1 is t^2 - 2 t 5 / sqrt(1 + s) + 24 = 0,
// which has a root when 25 / (1 + s) > 24, that is s < 1/24; the hit is the nearer root, and
// the unit sphere's normal there is the hit point itself.
struct Analytic {
  bool hit = false;
  double t = 0;
  double s = 0;                // a^2 + b^2
  Vec3 normal = Vec3::Zero();  // at the hit
};

Analytic analytic_pixel(int x, int y) {
  const double rx = kRy * kWidth / kHeight;
  const double a = (2.0 * (x + 0.5) / kWidth - 1) * rx, b = (2.0 * (y + 0.5) / kHeight - 1) * kRy;
  Analytic pixel;
  pixel.s = a * a + b * b;
  pixel.hit = pixel.s < 1.0 / 24;
  if (pixel.hit) {
    // t^2 - 2 t (5 / sqrt(1 + s)) + 24 = 0, the nearer root.
    const double half_b = kEyeZ / std::sqrt(1 + pixel.s);
    pixel.t = half_b - std::sqrt(half_b * half_b - (kEyeZ * kEyeZ - 1));
    pixel.normal = Vec3(0, 0, kEyeZ) + pixel.t * Vec3(a, b, -1) / std::sqrt(1 + pixel.s);
  }
  return pixel;
}

Frame rendered(const Scene& scene, AccelKind kind, int width, int height, const RenderOptions& options = {}) {
  const auto accelerator = make_accelerator(kind, scene.shapes);
  Frame frame;
  render(scene, scene.camera, *accelerator, width, height, frame, options);
  return frame;
}

}  // namespace

TEST_CASE("Renderer: a sphere seen head-on hits exactly the pixels whose ray passes within its radius",
          "[render][renderer]") {
  const Scene scene = head_on_sphere();
  const Frame frame = rendered(scene, AccelKind::kLinear, kWidth, kHeight);
  REQUIRE(frame.width == kWidth);
  REQUIRE(frame.height == kHeight);
  int hits = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Analytic expected = analytic_pixel(x, y);
      if (std::abs(expected.s - 1.0 / 24) < 1e-9) continue;  // a grazing ray: either answer is right
      INFO("pixel " << x << ", " << y);
      const std::size_t i = frame.index(x, y);
      REQUIRE(bool(frame.hit[i]) == expected.hit);
      hits += expected.hit;
      if (expected.hit) {
        CHECK(frame.depth[i] == Approx(expected.t).epsilon(1e-6));
        CHECK(frame.diffuse[i].isApprox(Vec3f(0.2f, 0.4f, 0.6f)));
        CHECK(frame.normal[i].cast<double>().isApprox(expected.normal, 1e-5));
      } else {
        CHECK(frame.depth[i] == 0);
        CHECK(frame.normal[i] == Vec3f::Zero());
        CHECK(frame.diffuse[i] == Vec3f::Zero());
      }
    }
  CHECK(hits > 20);  // the disc covers a good part of the image, and some background is left
  CHECK(hits < kWidth * kHeight / 2);
}

TEST_CASE("Renderer: the centre pixel sees the sphere's near pole at t = 4, its normal facing the camera",
          "[render][renderer]") {
  const Scene scene = head_on_sphere();
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const Frame frame = rendered(scene, info.kind, kWidth, kHeight);
    const std::size_t centre = frame.index(kWidth / 2, kHeight / 2);
    REQUIRE(frame.hit[centre]);
    CHECK(frame.depth[centre] == Approx(4.0).epsilon(1e-6));  // the eye at z = 5, the pole at z = 1
    CHECK(frame.normal[centre].x() == Approx(0).margin(1e-6));
    CHECK(frame.normal[centre].y() == Approx(0).margin(1e-6));
    CHECK(frame.normal[centre].z() == Approx(1).epsilon(1e-6));
    // The corners look past the sphere.
    for (const auto& [x, y] : {std::pair{0, 0}, {kWidth - 1, 0}, {0, kHeight - 1}, {kWidth - 1, kHeight - 1}})
      CHECK_FALSE(frame.hit[frame.index(x, y)]);
  }
}

TEST_CASE("Renderer: every accelerator's images are the linear list's", "[render][renderer]") {
  const Scene scene = load_text("renderer_many", many_spheres_scene());
  const Frame linear = rendered(scene, AccelKind::kLinear, 30, 40);
  for (const AccelInfo& info : accel_table()) {
    if (info.kind == AccelKind::kLinear) continue;
    INFO(info.name);
    const Frame other = rendered(scene, info.kind, 30, 40);
    if (info.exact) {
      CHECK(other.hit == linear.hit);
      CHECK(other.depth == linear.depth);
      CHECK(other.diffuse == linear.diffuse);
      CHECK(other.normal == linear.normal);
    } else {  // Embree traces in float: a grazing ray may go either way, as agreement.h allows
      int differing = 0;
      for (std::size_t i = 0; i < linear.depth.size(); ++i)
        differing +=
            other.hit[i] != linear.hit[i] || std::abs(other.depth[i] - linear.depth[i]) > 1e-4f * linear.depth[i];
      CHECK(differing <= 2);
    }
  }
}

TEST_CASE("Renderer: the picture is the same for one thread and for several", "[render][renderer][threads]") {
  const Scene scene = load_text("renderer_threads", kSmallScene);
  RenderOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const Frame a = rendered(scene, AccelKind::kKdBvh, 37, 29, one);
  const Frame b = rendered(scene, AccelKind::kKdBvh, 37, 29, three);
  CHECK(a.hit == b.hit);
  CHECK(a.depth == b.depth);
  CHECK(a.normal == b.normal);
  CHECK(a.diffuse == b.diffuse);
}

TEST_CASE("Renderer: a preview traces every step-th pixel and fills its block with that pixel's values",
          "[render][renderer][preview]") {
  const Scene scene = load_text("renderer_preview", kSmallScene);
  const auto accelerator = make_accelerator(AccelKind::kKdBvh, scene.shapes);
  Frame full, preview;
  render(scene, scene.camera, *accelerator, 30, 22, full);
  RenderOptions options;
  options.preview_step = 4;
  const RenderStats stats = render(scene, scene.camera, *accelerator, 30, 22, preview, options);
  CHECK(stats.rays == 8 * 6);  // ceil(30 / 4) x ceil(22 / 4) blocks, the last ones cut short
  CHECK_FALSE(stats.cancelled);
  for (int y = 0; y < 22; ++y)
    for (int x = 0; x < 30; ++x) {
      INFO("pixel " << x << ", " << y);
      const std::size_t traced = full.index(x - x % 4, y - y % 4);  // the block's lower-left pixel
      const std::size_t i = preview.index(x, y);
      REQUIRE(preview.hit[i] == full.hit[traced]);
      REQUIRE(preview.depth[i] == full.depth[traced]);
      REQUIRE(preview.diffuse[i] == full.diffuse[traced]);
    }
}

TEST_CASE("Renderer: a full pass counts width x height rays and hands every row over exactly once",
          "[render][renderer]") {
  const Scene scene = load_text("renderer_rows", kSmallScene);
  std::mutex mutex;
  std::vector<int> handed(23, 0);
  std::vector<std::pair<int, int>> progress;
  RenderOptions options;
  options.threads = 3;
  options.preview_step = 2;
  options.rows_ready = [&](int first_y, int rows) {
    std::lock_guard<std::mutex> lock(mutex);
    for (int y = first_y; y < first_y + rows; ++y) ++handed[std::size_t(y)];
  };
  options.progress = [&](int done, int total) { progress.emplace_back(done, total); };
  Frame frame;
  const auto accelerator = make_accelerator(AccelKind::kLinear, scene.shapes);
  const RenderStats stats = render(scene, scene.camera, *accelerator, 17, 23, frame, options);
  CHECK(handed == std::vector<int>(23, 1));  // 12 blocks of 2 rows, the last of 1
  CHECK(stats.rays == 9 * 12);
  REQUIRE_FALSE(progress.empty());
  CHECK(progress.back() == std::pair<int, int>{12, 12});  // the last report: every row of blocks done

  const RenderStats full = render(scene, scene.camera, *accelerator, 17, 23, frame);
  CHECK(full.rays == 17 * 23);
  CHECK_FALSE(full.cancelled);
  CHECK(full.threads == pass_threads(0, 23));
  CHECK(full.threads_requested == resolve_thread_count(0));
}

TEST_CASE("Renderer: a pass cancelled before it starts traces nothing and says it was cancelled",
          "[render][renderer][cancel]") {
  const Scene scene = load_text("renderer_cancel", kSmallScene);
  const std::atomic<bool> cancel{true};
  int rows_handed = 0;
  RenderOptions options;
  options.threads = 2;
  options.cancel = &cancel;
  options.rows_ready = [&](int, int) { ++rows_handed; };  // no row is ready, so no race
  Frame frame;
  const auto accelerator = make_accelerator(AccelKind::kLinear, scene.shapes);
  const RenderStats stats = render(scene, scene.camera, *accelerator, 16, 12, frame, options);
  CHECK(stats.cancelled);
  CHECK(stats.rays == 0);
  CHECK(rows_handed == 0);
  CHECK(frame.hit == std::vector<std::uint8_t>(16 * 12, 0));  // resized and zeroed all the same
}

TEST_CASE("Renderer: rays per second is rays over the pass's seconds, 0 for a pass that took no time",
          "[render][renderer]") {
  RenderStats stats;
  stats.rays = 1000;
  stats.render_ms = 250;
  CHECK(rays_per_second(stats) == 4000);
  stats.render_ms = 0;
  CHECK(rays_per_second(stats) == 0);
}
