// Casts one ray per pixel and fills a Frame. Knows nothing of windows or files.
#pragma once

#include <atomic>
#include <functional>

#include "accel/accelerator.h"
#include "render/frame.h"
#include "scene/scene.h"

namespace raycast {

struct RenderOptions {
  int threads = 0;       // worker threads; 0 means one per hardware core
  int preview_step = 1;  // > 1: trace every step-th pixel of every step-th row and fill the block
  // Also measure every ray into frame.cost: its tests through closest_hit_counted (for the
  // accelerators that count), then its time through a second, uncounted closest_hit between
  // two reads of the cycle counter. A separate path per packet, so the normal pass pays nothing.
  bool cost = false;
  const std::atomic<bool>* cancel = nullptr;  // when it becomes true, workers stop after their span of pixels
  // Called on the calling thread about every 50 ms with rows finished and rows in all.
  std::function<void(int rows_done, int rows_total)> progress;
  // Called on a worker thread as soon as pixel rows [first_y, first_y + rows) of the frame are
  // final, so a viewer can copy them out while other rows are still being traced.
  std::function<void(int first_y, int rows)> rows_ready;
};

struct RenderStats {
  double render_ms = 0;       // wall-clock time of the pass
  long long rays = 0;         // primary rays traced
  int threads = 0;            // worker threads actually used (pass_threads)
  int threads_requested = 0;  // what RenderOptions::threads stood for (resolve_thread_count)
  bool cancelled = false;     // true if the pass stopped early; the frame is then incomplete
};

double rays_per_second(const RenderStats& stats);  // 0 for a pass that took no time

// Renders scene as seen by camera into frame (resized to width x height). Rows are handed to
// the threads of the shared WorkerPool one at a time, and each pixel's value depends only on its
// own ray, so the result is the same for any thread count.
RenderStats render(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width, int height,
                   Frame& frame, const RenderOptions& options = {});

// The thread count a RenderOptions::threads value stands for.
int resolve_thread_count(int requested);

// The threads a pass of rows rows (of pixels, or of a preview's blocks) runs on: as many as
// requested stands for, but no more than the rows, since a thread's smallest share is one row.
int pass_threads(int requested, int rows);

}  // namespace raycast
