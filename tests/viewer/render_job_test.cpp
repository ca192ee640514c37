// The window's background render job: same pixels as a direct render, and
// cancellation that actually stops the work.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "accel/accel_kinds.h"
#include "scene/scene_file.h"
#include "test_scenes.h"
#include "viewer/render_job.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

template <typename Job>
void wait_until_idle(const Job& job) {
  while (job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

void require_same_frame(const Frame& a, const Frame& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  REQUIRE(a.diffuse == b.diffuse);
  REQUIRE(a.depth == b.depth);
  REQUIRE(a.normal == b.normal);
  REQUIRE(a.hit == b.hit);
}

}  // namespace

TEST_CASE("Render job: a finished job shows the same pixels as a direct render", "[viewer][job]") {
  const Scene scene = load_text("small", kSmallScene);
  const auto kdbvh = make_accelerator(AccelKind::kKdBvh, scene.shapes);
  Frame direct;
  const RenderStats direct_stats = render(scene, scene.camera, *kdbvh, 64, 48, direct, RenderOptions{});

  RenderJob job(2);
  job.start(scene, scene.camera, *kdbvh, 64, 48);
  wait_until_idle(job);
  const std::optional<PassResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE_FALSE(result->stats.cancelled);
  REQUIRE(result->stats.rays == 64 * 48);
  REQUIRE(result->stats.threads == 2);
  REQUIRE(result->width == 64);
  REQUIRE(result->preview_step == 1);
  REQUIRE(job.rows_done() == 48);
  REQUIRE(job.rows_total() == 48);
  REQUIRE_FALSE(job.take_finished());  // reported once
  REQUIRE(job.take_dirty());
  REQUIRE_FALSE(job.take_dirty());

  require_same_frame(job.frame(), direct);
  // The sanity of the scene itself: the direct render hit something.
  REQUIRE(direct_stats.rays == 64 * 48);
  REQUIRE(std::count(direct.hit.begin(), direct.hit.end(), 1) > 0);
  // Every mode's snapshot comes from the same pass: switching modes needs no new render.
  const DepthRange range{8, 12};
  for (const ImageMode mode : kImageModes) {
    const ByteImage image = job.snapshot(mode, range);
    REQUIRE(image.width == 64);
    REQUIRE(image.height == 48);
    REQUIRE(image.channels == 3);
    REQUIRE(image.values == to_rgb8(direct, mode, range));
  }
}

TEST_CASE("Render job: a preview pass fills blocks as the renderer's preview does", "[viewer][job]") {
  const Scene scene = load_text("preview", kSmallScene);
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  Frame direct;
  RenderOptions options;
  options.preview_step = 4;
  render(scene, scene.camera, *linear, 64, 48, direct, options);

  RenderJob job(2);
  job.start(scene, scene.camera, *linear, 64, 48, 4);
  wait_until_idle(job);
  const std::optional<PassResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE(result->preview_step == 4);
  REQUIRE(result->stats.rays == 16 * 12);  // one ray per 4 x 4 block
  REQUIRE(job.rows_total() == 12);
  require_same_frame(job.frame(), direct);
}

TEST_CASE("Render job: cancel stops a long linear render before it completes", "[viewer][job][cancel]") {
  const Scene scene = load_text("many", many_spheres_scene());
  REQUIRE(scene.shapes.size() == std::size_t(kManySpheres));
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);

  RenderJob job(2);
  job.start(scene, scene.camera, *linear, kManyWidth, kManyHeight);
  REQUIRE(job.running());
  // Cancel in the middle of the pass, not before its first row: only then does the check below
  // show that rows stopped arriving.
  while (job.rows_done() == 0 && job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(job.rows_done() > 0);
  job.cancel();  // returns once the pass's thread has been joined
  REQUIRE_FALSE(job.running());
  const std::optional<PassResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE(result->stats.cancelled);
  REQUIRE(job.rows_done() < job.rows_total());
  REQUIRE(result->stats.rays < (long long)kManyWidth * kManyHeight);
}

TEST_CASE("Render job: a cancelled pass hands over only rows it really traced", "[viewer][job][cancel]") {
  // kdbvh and linear agree on every pixel (the accelerator tests), so after a full kdbvh pass
  // a cancelled linear pass over the same view may replace rows only by identical ones; a row
  // the cancellation cut short (its last rays answered "no hit") would show as a difference.
  const Scene scene = load_text("handover", many_spheres_scene());
  const auto kdbvh = make_accelerator(AccelKind::kKdBvh, scene.shapes);
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  RenderJob job(2);
  job.start(scene, scene.camera, *kdbvh, kManyWidth, kManyHeight);
  wait_until_idle(job);
  REQUIRE_FALSE(job.take_finished()->stats.cancelled);
  const Frame full = job.frame();
  REQUIRE(std::count(full.hit.begin(), full.hit.end(), 1) > 1000);

  job.start(scene, scene.camera, *linear, kManyWidth, kManyHeight);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  job.cancel();
  REQUIRE(job.take_finished()->stats.cancelled);
  require_same_frame(job.frame(), full);
}

TEST_CASE("Render job: starting a new pass cancels the old one, which is never reported", "[viewer][job][cancel]") {
  const Scene many = load_text("many2", many_spheres_scene());
  const Scene small = load_text("small2", kSmallScene);
  const auto slow = make_accelerator(AccelKind::kLinear, many.shapes);
  const auto fast = make_accelerator(AccelKind::kKdBvh, small.shapes);

  RenderJob job(2);
  job.start(many, many.camera, *slow, kManyWidth, kManyHeight);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  job.start(small, small.camera, *fast, 64, 48);
  wait_until_idle(job);

  const std::optional<PassResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE_FALSE(result->stats.cancelled);
  REQUIRE(result->width == 64);
  REQUIRE(result->height == 48);
  REQUIRE_FALSE(job.take_finished());  // the cut-short pass left nothing behind

  Frame direct;
  render(small, small.camera, *fast, 64, 48, direct, RenderOptions{});
  require_same_frame(job.frame(), direct);
}

TEST_CASE("Render job: mid-pass, the shown frame holds every row reported done", "[viewer][job]") {
  // A linear pass over many spheres at a new size: the shown frame starts black, and every row
  // the job counts as done must show its final pixels when the frame is looked at.
  const Scene scene = load_text("midpass", many_spheres_scene());
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  Frame direct;
  render(scene, scene.camera, *linear, kManyWidth, kManyHeight, direct, RenderOptions{});
  const auto row_of = [](const Frame& frame, int y) {
    const auto first = frame.depth.begin() + std::ptrdiff_t(frame.index(0, y));
    return std::vector<float>(first, first + frame.width);
  };
  int empty_rows = 0;
  for (int y = 0; y < kManyHeight; ++y) {
    const std::vector<float> row = row_of(direct, y);
    empty_rows += std::all_of(row.begin(), row.end(), [](float depth) { return depth == 0.0f; });
  }
  REQUIRE(empty_rows < kManyHeight / 4);

  RenderJob job(2);
  job.start(scene, scene.camera, *linear, kManyWidth, kManyHeight);
  int done = 0;
  while (job.running() && (done = job.rows_done()) < kManyHeight / 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const Frame shown = job.frame();
  const bool ended = !job.running();
  job.cancel();
  // Rows not yet done are black; done ones are the direct render's, hit or not.
  int final_rows = 0;
  for (int y = 0; y < kManyHeight; ++y) {
    const std::vector<float> row = row_of(shown, y), want = row_of(direct, y);
    const bool black = std::all_of(row.begin(), row.end(), [](float depth) { return depth == 0.0f; });
    REQUIRE((row == want || black));
    final_rows += row == want && !black;
  }
  INFO("rows done when looked at: " << done << (ended ? " (the pass had ended)" : ""));
  REQUIRE(final_rows >= done - empty_rows);
  REQUIRE(done - empty_rows > kManyHeight / 4);
}

TEST_CASE("Render job: wait_finished sleeps until the pass ends, or gives nothing", "[viewer][job]") {
  const Scene scene = load_text("waited", many_spheres_scene());
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  RenderJob job(2);
  REQUIRE_FALSE(job.wait_finished(std::chrono::milliseconds(5)));  // no pass: nothing comes

  job.start(scene, scene.camera, *linear, kManyWidth, kManyHeight);
  std::optional<PassResult> result;
  for (int wait = 0; wait < 600 && !result; ++wait) result = job.wait_finished(std::chrono::milliseconds(100));
  REQUIRE(result);
  REQUIRE_FALSE(result->stats.cancelled);
  REQUIRE(job.rows_done() == job.rows_total());  // it came when the pass had ended, not before
  REQUIRE_FALSE(job.take_finished());            // handed over once
  Frame direct;
  render(scene, scene.camera, *linear, kManyWidth, kManyHeight, direct, RenderOptions{});
  require_same_frame(job.frame(), direct);
}
