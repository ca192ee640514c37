#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

#include "core/cycle_counter.h"
#include "core/stopwatch.h"
#include "render/worker_pool.h"

namespace raycast {
namespace {

// Pixels of a row traced by one Accelerator::closest_hits call: four of the BVH's packets, so that
// it makes a packet's hit records while what they read has been fetched behind the next
// packets' traversals. The cancel flag is read between spans.
constexpr int kSpanPixels = 32;
static_assert(ImageRays::kRowRays % kSpanPixels == 0, "a row's made rays hold whole spans");

// A hit shape's colour and id group, by the scene file line that made it. The line is looked up
// once for a run of hits on its shapes (a mesh's triangles), and its colour read from its first
// shape: one line has one material, and the per-shape table would be a cache miss per pixel on a
// large mesh.
class ShapeLooks {
 public:
  explicit ShapeLooks(const Scene& scene) : scene_(scene) {}

  void look_up(std::size_t shape_index, Vec3f& diffuse, std::int32_t& group) {
    if (!source_ || shape_index - source_->first_shape >= source_->shape_count) {
      source_ = scene_.source_of(shape_index);
      if (source_) source_diffuse_ = scene_.material_of(source_->first_shape).display_color();
    }
    if (source_) {
      diffuse = source_diffuse_;
      group = std::int32_t(source_->first_shape);
    } else {
      diffuse = scene_.material_of(shape_index).display_color();
      group = std::int32_t(shape_index);
    }
  }

 private:
  const Scene& scene_;
  const ShapeSource* source_ = nullptr;  // the line of the last shape looked up, if any
  Vec3f source_diffuse_ = Vec3f::Zero();
};

// Stores one pixel's values at index i: a full-resolution pass's store, the renderer's most
// frequent, written without store_block's loops.
inline void store_pixel(ShapeLooks& looks, const std::optional<SceneHit>& closest, std::size_t i, Frame& frame) {
  if (closest) {
    looks.look_up(closest->shape_index, frame.diffuse[i], frame.shape_group[i]);
    frame.normal[i] = closest->hit.normal.cast<float>();
    frame.depth[i] = float(closest->hit.t);
    frame.hit[i] = 1;
    frame.shape[i] = std::int32_t(closest->shape_index);
  } else {
    frame.diffuse[i] = Vec3f::Zero();
    frame.shape_group[i] = -1;
    frame.normal[i] = Vec3f::Zero();
    frame.depth[i] = 0.0f;
    frame.hit[i] = 0;
    frame.shape[i] = -1;
  }
}

// Stores one pixel's values into the step x step block whose lower-left corner is (x, y) (a
// 1 x 1 block for a full-resolution pass): worked out once, into the corner, and copied from there.
void store_block(ShapeLooks& looks, const std::optional<SceneHit>& closest, int x, int y, int step, Frame& frame) {
  const std::size_t corner = frame.index(x, y);
  store_pixel(looks, closest, corner, frame);
  const int x_end = std::min(x + step, frame.width);
  const int y_end = std::min(y + step, frame.height);
  for (int by = y; by < y_end; ++by) {
    for (int bx = x; bx < x_end; ++bx) {
      const std::size_t i = frame.index(bx, by);
      if (i == corner) continue;
      frame.diffuse[i] = frame.diffuse[corner];
      frame.depth[i] = frame.depth[corner];
      frame.normal[i] = frame.normal[corner];
      frame.hit[i] = frame.hit[corner];
      frame.shape[i] = frame.shape[corner];
      frame.shape_group[i] = frame.shape_group[corner];
    }
  }
}

// The rays of a run of a row's blocks, made together: ImageRays::row_rays makes 64 rays in a
// tenth less time each than 8 (one call, not eight), while they are traced a span at a time.
class MadeRays {
 public:
  MadeRays(const ImageRays& camera, int step) : camera_(camera), step_(step) {}

  // The rays of the blocks of row y from column x on (at most kSpanPixels of them, all in the
  // row), made with the rest of their run when they are not yet.
  const Ray* from(int x, int y, int count) {
    if (y != y_ || x < first_x_ || x + (count - 1) * step_ >= first_x_ + made_ * step_) {
      made_ = std::min(ImageRays::kRowRays, (camera_.width - x + step_ - 1) / step_);
      camera_.row_rays(x, y, step_, made_, rays_);
      first_x_ = x;
      y_ = y;
    }
    return rays_ + (x - first_x_) / step_;
  }

 private:
  const ImageRays& camera_;
  const int step_;
  int first_x_ = 0, y_ = -1, made_ = 0;  // the run made: made_ blocks of row y_ from first_x_
  Ray rays_[ImageRays::kRowRays];
};

// Traces the rays of a span of up to kSpanPixels blocks of row y, starting at column x, and
// stores them. hits is the worker's room for their answers (every one is written before it is
// read): made once, not once per span, since an array of empty optionals is zeroed whole.
void trace_span(ShapeLooks& looks, MadeRays& made, const Accelerator& accelerator, int x, int y, int step,
                std::optional<SceneHit>* hits, Frame& frame) {
  const int count = std::min(kSpanPixels, (frame.width - x + step - 1) / step);
  accelerator.closest_hits(made.from(x, y, count), std::size_t(count), Interval{}, hits);
  if (step == 1) {
    const std::size_t first = frame.index(x, y);
    for (int i = 0; i < count; ++i) store_pixel(looks, hits[i], first + std::size_t(i), frame);
  } else {
    for (int i = 0; i < count; ++i) store_block(looks, hits[i], x + i * step, y, step, frame);
  }
}

// The cost pass's span: each ray alone, counted, then timed (the counted query's bookkeeping
// would inflate its time).
void trace_span_measured(ShapeLooks& looks, const ImageRays& camera, const Accelerator& accelerator, int x, int y,
                         int step, Frame& frame) {
  const double cycle_ns = ns_per_cycle();
  for (int i = 0, px = x; px < frame.width && i < kSpanPixels; ++i, px += step) {
    const Ray ray = camera.ray(px, y);
    TraversalCounts counts;
    const std::optional<SceneHit> hit = accelerator.closest_hit_counted(ray, Interval{}, counts);
    const std::uint64_t start = read_cycle_counter();
    accelerator.closest_hit(ray, Interval{});  // virtual: the compiler cannot drop it
    const std::uint64_t cycles = read_cycle_counter() - start;
    store_block(looks, hit, px, y, step, frame);
    const RayCost cost{std::uint32_t(std::min<long long>(counts.box_tests, UINT32_MAX)),
                       std::uint32_t(std::min<long long>(counts.shape_tests, UINT32_MAX)),
                       float(double(cycles) * cycle_ns)};
    for (int by = y; by < std::min(y + step, frame.height); ++by)
      for (int bx = px; bx < std::min(px + step, frame.width); ++bx) frame.cost[frame.index(bx, by)] = cost;
  }
}

}  // namespace

double rays_per_second(const RenderStats& stats) {
  return stats.render_ms > 0 ? double(stats.rays) / (stats.render_ms / 1000.0) : 0.0;
}

int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

int pass_threads(int requested, int rows) { return std::min(resolve_thread_count(requested), std::max(1, rows)); }

RenderStats render(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width, int height,
                   Frame& frame, const RenderOptions& options) {
  const Stopwatch pass;
  frame.prepare_for_pass(width, height, options.cost);
  frame.cost_counted = options.cost && accelerator.counts_tests();
  const int step = std::max(1, options.preview_step);
  const int rows_total = (height + step - 1) / step;  // rows of blocks

  const ImageRays image_rays = camera.image_rays(width, height);
  std::atomic<int> next_row{0};
  std::atomic<int> rows_done{0};
  std::atomic<long long> rays{0};
  RenderStats stats;
  stats.threads = pass_threads(options.threads, rows_total);
  stats.threads_requested = resolve_thread_count(options.threads);
  const std::function<void()> worker = [&] {
    ShapeLooks looks(scene);
    MadeRays made(image_rays, step);
    std::optional<SceneHit> hits[kSpanPixels];
    long long traced = 0;
    for (int row = next_row++; row < rows_total; row = next_row++) {
      if (options.cancel && options.cancel->load()) break;
      // Cancel is checked per span of pixels too: one row of a linear-list pass can take most of a second.
      bool cancelled = false;
      for (int x = 0; x < width && !cancelled; x += step * kSpanPixels) {
        if (options.cost)
          trace_span_measured(looks, image_rays, accelerator, x, row * step, step, frame);
        else
          trace_span(looks, made, accelerator, x, row * step, step, hits, frame);
        cancelled = options.cancel && options.cancel->load(std::memory_order_relaxed);
      }
      if (cancelled) break;  // an unfinished row is neither counted nor handed out
      if (options.rows_ready) options.rows_ready(row * step, std::min(step, height - row * step));
      traced += (width + step - 1) / step;
      ++rows_done;
    }
    rays += traced;
  };
  const std::function<void()> report_progress = [&] {
    if (options.progress) options.progress(rows_done.load(), rows_total);
  };
  WorkerPool::shared().run(stats.threads, worker, report_progress, std::chrono::milliseconds(50));
  report_progress();

  stats.rays = rays.load();
  stats.cancelled = rows_done.load() < rows_total;
  stats.render_ms = pass.elapsed_ms();
  return stats;
}

}  // namespace raycast
