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
  std::copy(from.shape.begin() + begin, from.shape.begin() + end, to.shape.begin() + begin);
  std::copy(from.shape_group.begin() + begin, from.shape_group.begin() + end, to.shape_group.begin() + begin);
  if (!from.cost.empty() && to.cost.size() == from.cost.size())
    std::copy(from.cost.begin() + begin, from.cost.begin() + end, to.cost.begin() + begin);
}

}  // namespace

RenderJob::RenderJob(int threads) : threads_(threads), thread_([this] { serve(); }) {}

RenderJob::~RenderJob() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    pending_.reset();
    cancel_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::uint64_t RenderJob::start(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width,
                               int height, int preview_step, bool cost, const PassLabel& label) {
  std::uint64_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = ++next_id_;
    pending_ = Request{&scene, camera, &accelerator, width, height, std::max(1, preview_step), cost, label, id};
    finished_.reset();
    cancel_ = true;  // the running pass gives way
    busy_ = true;
  }
  wake_.notify_all();
  return id;
}

void RenderJob::request_cancel() {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.reset();
  cancel_ = true;
  busy_ = active_;
  if (!active_) last_ended_ = next_id_;  // every pass asked for has ended or will never begin
}

void RenderJob::cancel() {
  request_cancel();
  std::unique_lock<std::mutex> lock(mutex_);
  rested_.wait(lock, [this] { return !active_; });
}

double RenderJob::elapsed_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_.elapsed_ms() / 1000.0;
}

void RenderJob::serve() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || pending_; });
    if (stopping_) return;
    const Request request = *pending_;
    pending_.reset();
    cancel_ = false;
    active_ = true;
    lock.unlock();
    const std::size_t pixels = std::size_t(request.width) * request.height;
    bool new_size = false, new_cost = false;
    {
      std::lock_guard<std::mutex> frame_lock(frame_mutex_);
      new_size = shown_.width != request.width || shown_.height != request.height;
      new_cost = request.cost && !new_size && shown_.cost.size() != pixels;
    }
    // New buffers are made without the lock: zeroing a large frame takes long enough to hold up
    // the window, which takes the lock to show the picture.
    Frame fresh;
    if (new_size) fresh.resize(request.width, request.height, request.cost);
    std::vector<RayCost> cost;
    if (new_cost) cost.assign(pixels, {});
    begin_shown_frame(request, new_size ? &fresh : nullptr, new_cost ? &cost : nullptr);
    run(request);
    fresh = Frame();  // the old buffers, given back without the lock
    cost = {};
    lock.lock();
    active_ = false;
    busy_ = pending_.has_value();
    // Every id before the waiting pass's has ended or was replaced before it began.
    last_ended_ = pending_ ? pending_->id - 1 : next_id_;
    rested_.notify_all();
  }
}

void RenderJob::begin_shown_frame(const Request& request, Frame* fresh, std::vector<RayCost>* cost) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    started_ = Stopwatch();
  }
  rows_done_ = 0;
  rows_total_ = (request.height + request.preview_step - 1) / request.preview_step;
  std::lock_guard<std::mutex> frame_lock(frame_mutex_);
  // A pass at the same size draws over the last one, so the picture never flashes black.
  if (fresh) std::swap(shown_, *fresh);
  // A normal pass leaves no cost behind that would belong to another view.
  if (!request.cost)
    std::vector<RayCost>().swap(shown_.cost);
  else if (cost)
    std::swap(shown_.cost, *cost);
  shown_.cost_counted = request.cost && request.accelerator->counts_tests();
}

void RenderJob::run(const Request& request) {
  RenderOptions options;
  options.threads = threads_;
  options.preview_step = request.preview_step;
  options.cost = request.cost;
  options.cancel = &cancel_;
  // A finished row is only noted here: it is copied into the shown frame when someone looks at
  // that (flush_ready_rows), and a pass that ends uncut hands over its whole frame at once. So
  // the workers neither copy every row nor wait while the window converts the picture.
  options.rows_ready = [this](int first_y, int rows) {
    if (cancel_) return;  // a cancelled pass no longer changes the picture
    {
      std::lock_guard<std::mutex> lock(ready_mutex_);
      ready_rows_.push_back({first_y, rows});
    }
    ++rows_done_;
    dirty_ = true;
  };
  PassResult result;
  result.label = request.label;
  result.stats =
      render(*request.scene, request.camera, *request.accelerator, request.width, request.height, working_, options);
  result.stats.cancelled = result.stats.cancelled || cancel_;
  result.width = request.width;
  result.height = request.height;
  result.preview_step = request.preview_step;
  result.camera = request.camera;
  if (request.cost && !result.stats.cancelled) result.cost = summarize_cost(working_);
  {
    std::lock_guard<std::mutex> frame_lock(frame_mutex_);
    if (result.stats.cancelled) {
      flush_ready_rows();  // the rows it finished before it was cut short
    } else {
      // Every pixel is the new pass's: its buffers become the shown frame, and the shown one's
      // become the next pass's, which writes every pixel of them again.
      std::lock_guard<std::mutex> ready_lock(ready_mutex_);
      ready_rows_.clear();
      std::swap(working_, shown_);
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  // A pass that start() cut short is not reported: the one that replaced it will be.
  if (!pending_) {
    finished_ = result;
    finished_ready_.notify_all();
  }
}

void RenderJob::flush_ready_rows() const {
  {
    std::lock_guard<std::mutex> lock(ready_mutex_);
    std::swap(ready_rows_, flushing_rows_);  // both keep their capacity: no allocation per look
  }
  // Rows handed over are final and no worker writes them again, so reading them from working_
  // while other workers fill other rows is safe.
  for (const ReadyRows& ready : flushing_rows_) copy_rows(working_, shown_, ready.first_y, ready.rows);
  flushing_rows_.clear();
}

ByteImage RenderJob::snapshot(ImageMode mode, const DepthRange& depth_range, CostView view,
                              const std::optional<CostColours>& colours) const {
  std::lock_guard<std::mutex> lock(frame_mutex_);
  flush_ready_rows();
  if (mode == ImageMode::kCost) {
    const CostView shown = shown_.cost_counted ? view : CostView::kTime;
    const CostColours fixed = cost_colours(shown, CostScaleKind::kFixed, nullptr);
    return ByteImage{shown_.width, shown_.height, 3,
                     cost_rgb8(shown_, shown, colours && shown == view ? *colours : fixed)};
  }
  return ByteImage{shown_.width, shown_.height, 3, to_rgb8(shown_, mode, depth_range)};
}

std::optional<DepthSpan> RenderJob::shown_depth_span() const {
  std::lock_guard<std::mutex> lock(frame_mutex_);
  flush_ready_rows();
  return hit_depth_span(shown_);
}

bool RenderJob::shows_cost() const {
  std::lock_guard<std::mutex> lock(frame_mutex_);
  return !shown_.cost.empty();
}

Frame RenderJob::frame() const {
  std::lock_guard<std::mutex> lock(frame_mutex_);
  flush_ready_rows();
  return shown_;
}

Frame RenderJob::take_frame() {
  std::lock_guard<std::mutex> lock(mutex_);
  // While no pass runs, working_ holds only an older frame that the next pass overwrites: freed,
  // the window holds two frames at most, the shown one and the copy being written.
  if (!active_ && !pending_) working_ = Frame();
  std::lock_guard<std::mutex> frame_lock(frame_mutex_);  // always after mutex_, never before
  flush_ready_rows();
  return shown_;
}

bool RenderJob::idle() const {
  if (running()) return false;  // (finished_ is set before busy_ is cleared)
  std::lock_guard<std::mutex> lock(mutex_);
  return !finished_.has_value();
}

std::optional<PassResult> RenderJob::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<PassResult> result;
  result.swap(finished_);
  return result;
}

std::optional<PassResult> RenderJob::wait_finished(std::chrono::microseconds at_most) {
  std::unique_lock<std::mutex> lock(mutex_);
  finished_ready_.wait_for(lock, at_most, [this] { return finished_.has_value(); });
  std::optional<PassResult> result;
  result.swap(finished_);
  return result;
}

}  // namespace raycast
