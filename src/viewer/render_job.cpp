#include "viewer/render_job.h"

#include <algorithm>

namespace raycast {
namespace {

// Copies rows [first_y, first_y + rows) of every buffer of from into to (same size).
void copy_rows(const Frame& from, Frame& to, int first_y, int rows) {
  const std::size_t begin = from.index(0, first_y);
  const std::size_t end = from.index(0, first_y + rows);
  std::copy(from.diffuse.begin() + begin, from.diffuse.begin() + end, to.diffuse.begin() + begin);
  std::copy(from.depth.begin() + begin, from.depth.begin() + end, to.depth.begin() + begin);
  std::copy(from.normal.begin() + begin, from.normal.begin() + end, to.normal.begin() + begin);
  std::copy(from.hit.begin() + begin, from.hit.begin() + end, to.hit.begin() + begin);
  if (!from.cost.empty() && to.cost.size() == from.cost.size())
    std::copy(from.cost.begin() + begin, from.cost.begin() + end, to.cost.begin() + begin);
}

}  // namespace

void RenderJob::start(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width, int height,
                      int preview_step, bool cost, const PassLabel& label) {
  cancel();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_.reset();
    // A pass at the same size draws over the last one, so the picture never flashes black.
    if (shown_.width != width || shown_.height != height) shown_.resize(width, height);
    // A normal pass leaves no cost behind that would belong to another view.
    if (!cost)
      shown_.cost.clear();
    else if (shown_.cost.size() != std::size_t(width) * height)
      shown_.cost.assign(std::size_t(width) * height, {});
    shown_.cost_counted = cost && accelerator.counts_tests();
  }
  const int step = std::max(1, preview_step);
  rows_done_ = 0;
  rows_total_ = (height + step - 1) / step;
  started_ = Stopwatch();
  cancel_ = false;
  working_whole_ = false;
  running_ = true;
  thread_ = std::thread([this, &scene, camera, &accelerator, width, height, step, cost, label] {
    run(scene, camera, accelerator, width, height, step, cost, label);
  });
}

void RenderJob::cancel() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

void RenderJob::run(const Scene& scene, Camera camera, const Accelerator& accelerator, int width, int height,
                    int preview_step, bool cost, PassLabel label) {
  RenderOptions options;
  options.threads = threads_;
  options.preview_step = preview_step;
  options.cost = cost;
  options.cancel = &cancel_;
  // Rows handed over are final and no worker writes them again, so reading them from
  // working_ while other workers fill other rows is safe.
  options.rows_ready = [this](int first_y, int rows) {
    if (cancel_) return;  // a cancelled pass no longer changes the picture
    {
      std::lock_guard<std::mutex> lock(mutex_);
      copy_rows(working_, shown_, first_y, rows);
    }
    ++rows_done_;
    dirty_ = true;
  };
  PassResult result;
  result.label = label;
  result.stats = render(scene, camera, accelerator, width, height, working_, options);
  result.stats.cancelled = result.stats.cancelled || cancel_;
  result.width = width;
  result.height = height;
  result.preview_step = preview_step;
  result.camera = camera;
  if (cost) result.cost = summarize_cost(working_);
  working_whole_ = !result.stats.cancelled && preview_step == 1;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = result;
  }
  running_ = false;
}

ByteImage RenderJob::snapshot(ImageMode mode, const DepthRange& depth_range, CostView view) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode == ImageMode::kCost)
    return ByteImage{shown_.width, shown_.height, 3, cost_rgb8(shown_, shown_.cost_counted ? view : CostView::kTime)};
  return ByteImage{shown_.width, shown_.height, 3, to_rgb8(shown_, mode, depth_range)};
}

bool RenderJob::shows_cost() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !shown_.cost.empty();
}

Frame RenderJob::frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return shown_;
}

Frame RenderJob::take_frame() {
  if (!running() && working_whole_.exchange(false)) {
    if (thread_.joinable()) thread_.join();  // it has ended; joined so that nothing else touches working_
    return std::move(working_);
  }
  return frame();
}

bool RenderJob::idle() const {
  if (running()) return false;  // (finished_ is set before running_ is cleared)
  std::lock_guard<std::mutex> lock(mutex_);
  return !finished_.has_value();
}

std::optional<PassResult> RenderJob::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<PassResult> result;
  result.swap(finished_);
  return result;
}

}  // namespace raycast
