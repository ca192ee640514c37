// What the controller's keys and drags start: camera moves, the cost mode, p's write, r's
// reload, t's timing, Esc, quitting, and the orbit and turn of the mouse.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <thread>
#include <utility>
#include "core/image_memory.h"
#include "core/time_left.h"
#include "render/orbit.h"
#include "scene/camera_line.h"
#include "scene/scene_file.h"
#include "viewer/camera_turn.h"
#include "viewer/key_table.h"
#include "viewer/overlay_text.h"
#include "viewer/viewer.h"

namespace raycast {

void Viewer::camera_moved() {
  // --keys move the camera before any frame exists, and only the last view is drawn: full passes.
  const bool fast =
      settings_.headless || (results_.last_full && results_.last_full->stats.render_ms <= kFullFrameBudgetMs);
  schedule_.camera_moved(fast, now_);
}

// The cost image needs a cost pass, if the shown frame is not one.
void Viewer::mode_changed() {
  if (state_.mode == ImageMode::kCost && !jobs_.render.shows_cost()) schedule_.want_pass(1);
}

void Viewer::write_when_ready() {
  if (jobs_.write.running()) {
    if (!jobs_.write_queued) std::printf("p: the last p's files are being written; this p follows them\n");
    jobs_.write_queued = true;
    return;
  }
  // p writes what --write writes, the cost files too: a frame of a plain pass is measured again
  // by a cost pass first (start_pass makes the pass p waits for one).
  const bool complete = results_.frame_complete && results_.last_full.has_value();
  if (schedule_.write_requested(complete && results_.last_full->cost.has_value())) return write_now();
  if (complete)
    std::printf("p: measuring every ray first, for cost.png and cost.pfm (as --write does)\n");
  else
    std::printf("p: the render is not finished; writing when it is\n");
}

// Writes the last full pass's frame, labelled with what made it: the accelerator chosen since
// may differ, and may not even be built yet.
void Viewer::write_now() {
  if (jobs_.write.running()) {
    jobs_.write_queued = true;
    return;
  }
  const PassResult& pass = *results_.last_full;
  // As --write: render_ms is the plain pass's, when one rendered the same view, and the cost
  // pass's time and summary are apart.
  const std::optional<PassResult>& plain = results_.last_plain;
  const bool plain_of_view = plain && pass.cost && plain->label.accel == pass.label.accel &&
                             same_camera(plain->camera, pass.camera) && plain->width == pass.width &&
                             plain->height == pass.height;
  RenderRecord record = render_record(*scene_, pass.camera, pass.label.accel, pass.label.build_ms,
                                      plain_of_view ? plain->stats : pass.stats);
  Frame frame = jobs_.render.take_frame();
  if (pass.cost) {
    record.cost = pass.cost;
    record.cost_counted = frame.cost_counted;
    record.cost_pass_ms = pass.stats.render_ms;
  }
  jobs_.write.start(std::move(frame), record, settings_.depth_range, settings_.write_dir);
  results_.message = "p: writing\xe2\x80\xa6";
}

void Viewer::write_finished(const WriteResult& result) {
  results_.redraw = true;
  if (!result.error.empty()) {
    std::fprintf(stderr, "raycast: %s\n", result.error.c_str());
    results_.message = "write failed (see terminal)";
  } else {
    std::printf("p: wrote %zu files (%dx%d, %s) into %s\n", result.files, result.width, result.height,
                accel_name(result.accel).c_str(), std::filesystem::absolute(result.dir).string().c_str());
    results_.message = "wrote " + result.dir + "/";
  }
  if (std::exchange(jobs_.write_queued, false)) write_when_ready();
}

void Viewer::reload() {
  // Not while a job runs or its result waits to be taken in: starting one would drop that.
  const bool already_queued = schedule_.reload_queued();
  if (!schedule_.reload_requested(!jobs_.scene.idle())) {
    if (!already_queued)
      std::printf("r: %s; reading the file again when it ends\n", jobs_.scene.building() && !jobs_.scene.reloading()
                                                                      ? "an accelerator is being built"
                                                                      : "a reload is running");
    return;
  }
  schedule_.reload_started();
  jobs_.scene.start_reload(scene_->path, state_.accel, hooks_.load);
}

ImageSize Viewer::timing_size() const {
  // Not the window's: a zoomed window would make the course's table of another size, and the
  // linear list's passes many times as long.
  if (settings_.size_given) return {settings_.width, settings_.height};
  return {scene_->width, scene_->height};
}

void Viewer::start_timing(bool every_structure) {
  if (jobs_.timing.running()) {  // a cancelled timing still finishing its pass
    std::printf("t: the last timing is still stopping; press t again in a moment\n");
    return;
  }
  jobs_.render.request_cancel();  // it stops soon; the timing need not wait for it
  schedule_.timing_started();
  const ImageSize size = timing_size();
  TimingOptions options;
  options.passes = kTimingPasses;
  options.threads = settings_.threads > 0 ? settings_.threads : 1;  // as --time: single-threaded
  std::printf("t: timing %s, %d passes each, %dx%d, %d thread%s; building and estimating first...\n",
              accel_names(", ").c_str(), kTimingPasses, size.width, size.height, options.threads,
              options.threads == 1 ? "" : "s");
  std::fflush(stdout);
  if (!every_structure) {
    const double limit_s = settings_.linear_skip_s;
    options.skip = [limit_s](const AccelEstimate& accel, const TimingEstimate& estimate) {
      return skip_slow_linear(accel, estimate, limit_s);
    };
  }
  options.estimated = [](const TimingEstimate& estimate) {
    // On the timing's thread, before its first pass: one printf, which no other line splits.
    std::string lines = "t: " + estimate_line(estimate) + "\n";
    for (const AccelEstimate& accel : estimate.accels)
      if (accel.skipped) lines += "t: " + skipped_text(accel, estimate) + "\n";
    std::fputs(lines.c_str(), stdout);
    std::fflush(stdout);
  };
  jobs_.timing.start(*scene_, size.width, size.height, std::move(options));
}

void Viewer::timing_finished(const TimingResult& result) {
  const int done = result.passes_done();
  if (!result.measured_anything()) {
    std::printf("t: timing cancelled while %s: nothing was measured yet\n", result.stopped_in.c_str());
    results_.message = "timing cancelled: nothing was measured yet";
  } else if (result.cancelled) {
    // What was measured is still worth seeing: the builds, the estimate's samples, and the passes
    // that finished (a long timing may be cancelled after the slow ones).
    std::fputs(timing_table(result).c_str(), stdout);
    results_.message = "timing cancelled after " + std::to_string(done) + (done == 1 ? " pass" : " passes") +
                       " (partial table in terminal)";
  } else {
    std::fputs(timing_table(result).c_str(), stdout);
    if (result.estimate)
      std::printf("t: took %s (expected about %s)\n", duration_text(result.elapsed_ms / 1000).c_str(),
                  duration_text(result.estimate->total_ms() / 1000).c_str());
    results_.message = timing_summary(result) + (result.estimate ? skipped_notes(*result.estimate) : "");
  }
  std::fflush(stdout);
  results_.redraw = true;
  schedule_.timing_ended();
}

void Viewer::cancel() {
  jobs_.render.request_cancel();
  jobs_.timing.request_cancel();
  schedule_.cancelled();
  jobs_.write_queued = false;
  std::printf("Esc: cancelled\n");
}

void Viewer::quit() {
  schedule_.quit();
  jobs_.render.request_cancel();
  jobs_.timing.request_cancel();  // stop() waits for both
}

void Viewer::start_orbit(int x, int y) {
  input_.orbit_centre = point_under(x, y).value_or(scene_centre(*scene_));
  input_.orbiting = true;
  input_.drag_x = x;
  input_.drag_y = y;
}

void Viewer::turn_to(int x, int y) {
  // Dragging right turns the view right (a negative yaw about z); dragging up looks up.
  const double rate = turn_per_pixel(state_.camera.ry, input_.window_height);
  state_.camera.orientation =
      turned_orientation(state_.camera.orientation, -(x - input_.drag_x) * rate, -(y - input_.drag_y) * rate);
  input_.drag_x = x;
  input_.drag_y = y;
  camera_moved();
}

void Viewer::orbit_to(int x, int y) {
  // As the left drag turns: right swings the eye so that the scene turns right, up looks up.
  state_.camera = orbited_camera(state_.camera, input_.orbit_centre, -(x - input_.drag_x) * kOrbitPerPixel,
                                 -(y - input_.drag_y) * kOrbitPerPixel);
  input_.drag_x = x;
  input_.drag_y = y;
  camera_moved();
}

std::optional<Vec3> Viewer::point_under(int x, int y) const {
  const auto built = accelerators_.find(state_.accel);
  if (built == accelerators_.end() || x < 0 || y < 0 || x >= input_.window_width || y >= input_.window_height)
    return std::nullopt;
  // The image pixel under the window pixel: the picture is stretched over the whole window.
  const int width = input_.render_width, height = input_.render_height;
  const ImagePixel pixel = image_pixel_under(x, y, {input_.window_width, input_.window_height}, {width, height});
  const Ray ray = state_.camera.primary_ray(pixel.x, height - 1 - pixel.y, width, height);
  const std::optional<SceneHit> hit = built->second.structure->closest_hit(ray, Interval{});
  if (!hit) return std::nullopt;
  return ray.at(hit->hit.t);
}

}  // namespace raycast
