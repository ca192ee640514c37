// The controller's schedule carried out: the pass (or its build) it wants started, and what the
// jobs finished taken in: passes, builds, reloads, timings and writes.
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
#include "viewer/move_step.h"
#include "viewer/overlay_text.h"
#include "viewer/viewer.h"

namespace raycast {

namespace {

// The first error in full, where the user looks: often the only one, and the one to fix first.
std::string failed_reload_message(const PreparedScene& prepared) {
  const std::size_t more = prepared.error_count > 1 ? prepared.error_count - 1 : 0;
  if (more == 0) return "reload failed: " + prepared.error;
  return "reload failed: " + prepared.error + " (and " + std::to_string(more) +
         (more == 1 ? " more error" : " more errors") + " in the terminal)";
}

}  // namespace

void Viewer::advance() {
  if (schedule_.pass_due()) start_pass();
}

void Viewer::start_pass() {
  if (jobs_.timing.running()) {
    // Said once: while the cancelled timing finishes its pass, a moving camera starts more passes.
    if (!jobs_.timing.cancel_requested()) std::printf("timing cancelled: a new render started\n");
    jobs_.timing.request_cancel();
  }
  const auto built = accelerators_.find(state_.accel);
  if (built == accelerators_.end()) {
    // Not while a finished job waits to be taken in: starting another would drop its result.
    if (jobs_.scene.idle()) {
      jobs_.scene.start_build(scene_->shapes, state_.accel);
      schedule_.build_started();
    }
    return;
  }
  take_in_ended_pass();
  if (!schedule_.pass_due()) return;  // the ended pass was the one `p` waited for, and wrote
  fit_render_size();
  results_.buffers_held = true;
  results_.frame_complete = false;
  results_.image_stale = true;
  if (jobs_.render.running()) cut_short("a new render replaced it");
  const int step = schedule_.wanted_step();
  jobs_.last_pass =
      jobs_.render.start(*scene_, state_.camera, *built->second.structure, input_.render_width, input_.render_height,
                         step, state_.mode == ImageMode::kCost || schedule_.write() != WriteRequest::kNone,
                         PassLabel{state_.accel, built->second.build_ms});
  schedule_.pass_started(step);
}

void Viewer::fit_render_size() {
  if (input_.window_width == input_.fitted_width && input_.window_height == input_.fitted_height) return;
  const RenderSize fitted = render_size_for_window();  // memory is read once a size
  if (!fitted.note.empty() && fitted.note != input_.render_size_note) std::printf("resize: %s\n", fitted.note.c_str());
  input_.render_size_note = fitted.note;
  input_.render_width = fitted.size.width;
  input_.render_height = fitted.size.height;
  input_.fitted_width = input_.window_width;
  input_.fitted_height = input_.window_height;
}

RenderSize Viewer::render_size_for_window() const {
  const ImageSize window{input_.window_width, input_.window_height};
  const int scale = settings_.scale;  // the window's pixels per image pixel, rounded to the nearest
  const ImageSize wanted{std::max(1, (window.width + scale / 2) / scale),
                         std::max(1, (window.height + scale / 2) / scale)};
  const std::optional<MemoryAvailable> available = hooks_.memory();
  if (!available)
    return fitted_render_size(wanted, max_texture_side_, std::numeric_limits<std::uint64_t>::max(),
                              kWindowBytesPerPixel);
  std::uint64_t budget = available->bytes;
  // The frames the job holds now count as free: the new ones replace them.
  if (results_.buffers_held)
    budget += image_bytes(ImageSize{input_.render_width, input_.render_height}, kWindowBytesPerPixel);
  // The window's own buffers grow with the window, whatever the render's size.
  const std::uint64_t drawable = image_bytes(window, kDrawableBytesPerPixel);
  budget = budget > drawable ? budget - drawable : 0;
  return fitted_render_size(wanted, max_texture_side_, budget, kWindowBytesPerPixel);
}

// A pass that has ended but was not taken in yet is taken in now, before a new pass drops it:
// its frame may be the one `p` waits for.
void Viewer::take_in_ended_pass() {
  if (jobs_.render.running()) return;
  if (const std::optional<PassResult> ended = jobs_.render.take_finished()) pass_finished(*ended);
}

void Viewer::cut_short(const std::string& why) {
  if (schedule_.write() == WriteRequest::kWaiting)
    std::printf("p: the frame p was pressed for did not end (%s); writing the next full frame instead\n", why.c_str());
  schedule_.pass_cut_short();
  if (schedule_.write() != WriteRequest::kNone) results_.message = "p: writing the next full frame";
}

void Viewer::poll_jobs() {
  if (jobs_.render.take_dirty()) results_.image_stale = results_.redraw = true;
  if (const std::optional<PassResult> pass = jobs_.render.take_finished()) pass_finished(*pass);
  if (const std::optional<TimingResult> result = jobs_.timing.take_finished()) timing_finished(*result);
  if (std::optional<PreparedScene> prepared = jobs_.scene.take_finished()) scene_job_finished(std::move(*prepared));
  if (const std::optional<WriteResult> written = jobs_.write.take_finished()) write_finished(*written);
  release_retired();
}

void Viewer::release_retired() {
  for (auto retired = jobs_.retired.begin(); retired != jobs_.retired.end();) {
    if (retired->timing_reads && !jobs_.timing.running()) {
      jobs_.timing.cancel();  // joins its thread, which has ended: a new timing cannot start before
      retired->timing_reads = false;
    }
    if (!retired->timing_reads && jobs_.render.last_ended() >= retired->last_pass)
      retired = jobs_.retired.erase(retired);
    else
      ++retired;
  }
}

void Viewer::pass_finished(const PassResult& pass) {
  results_.redraw = results_.image_stale = true;
  const bool write = schedule_.pass_ended(pass.preview_step, pass.stats.cancelled);
  if (pass.stats.cancelled) {
    // Esc's; a pass a reload or the timing stopped is followed by what replaced it.
    if (schedule_.stage() == Stage::kResting) results_.message = "render cancelled";
    return;
  }
  if (pass.preview_step != 1) return;
  results_.last_full = pass;
  if (!pass.cost) results_.last_plain = pass;
  results_.frame_complete = true;
  results_.message.clear();
  // A cost pass's time is said as one: it measures every ray, and is not what a render takes.
  if (!settings_.quiet || results_.print_next_time)
    std::printf("%s%s%s: %dx%d in %.1f ms on %d thread%s (%.3g Mrays/s)\n", results_.print_next_time ? "b: " : "",
                pass.cost ? "cost pass, " : "", accel_name(pass.label.accel).c_str(), pass.width, pass.height,
                pass.stats.render_ms, pass.stats.threads, pass.stats.threads == 1 ? "" : "s",
                rays_per_second(pass.stats) / 1e6);
  results_.print_next_time = false;
  if (write) write_now();
}

void Viewer::scene_job_finished(PreparedScene prepared) {
  if (prepared.reload) {
    take_in_new_scene(prepared);
  } else if (!prepared.error.empty()) {
    std::fprintf(stderr, "raycast: building %s failed: %s\n", accel_name(prepared.kind).c_str(),
                 prepared.error.c_str());
    results_.message = "building " + accel_name(prepared.kind) + " failed (see terminal)";
    schedule_.build_ended(false);
  } else {
    accelerators_.emplace(prepared.kind, std::move(prepared.built));
    schedule_.build_ended(true);
  }
  results_.redraw = true;
  if (schedule_.reload_queued()) reload();
}

// After a reload: the view the user moved to stays, unless the file's camera line changed (its
// author meant a new view); --camera's view always stays.
void Viewer::keep_or_take_camera() {
  const Camera home = settings_.camera.value_or(scene_->camera);
  const bool moved = !same_camera(state_.camera, state_.home_camera);
  if (!same_camera(home, state_.home_camera)) {
    state_.camera = state_.home_camera = home;
    std::printf("r: the file's camera line changed: showing its view%s\n",
                moved ? " (the moved view is gone; l prints a view to keep it)" : "");
  } else if (moved) {
    std::printf("r: %s: keeping the moved view (Backspace returns to it)\n",
                settings_.camera ? "--camera gave the view" : "the file's camera line is unchanged");
  }
}

void Viewer::take_in_new_scene(PreparedScene& prepared) {
  const bool strict_failure = settings_.strict && !prepared.warnings.empty() && prepared.error.empty();
  std::fputs(warning_lines(prepared.warnings, settings_.strict).c_str(), stderr);
  if (strict_failure) prepared.error = warnings_summary(scene_->path, prepared.warnings.size()) + " (--strict)";
  if (!prepared.error.empty()) {
    if (prepared.error_lines.empty())
      std::fprintf(stderr, "raycast: reload failed, keeping the old scene: %s\n", prepared.error.c_str());
    else
      std::fprintf(stderr, "%sraycast: reload failed, keeping the old scene\n", prepared.error_lines.c_str());
    results_.message = failed_reload_message(prepared);
    watch_scene_files();  // takes up a folder that went away and came back
    return;
  }
  take_in_ended_pass();
  if (jobs_.render.running()) cut_short("the scene was reloaded");
  // The pass and the timing read the old scene and its structures: they stop soon, and those
  // stay until they have (a timing cannot stop half-way through a build).
  jobs_.render.request_cancel();
  jobs_.timing.request_cancel();
  // A scene of another size starts again from its own step; the same size keeps + and -'s.
  const double old_step = scene_move_step(*scene_), new_step = scene_move_step(*prepared.scene);
  if (new_step != old_step) {
    state_.move_step = new_step;
    std::printf("r: the scene's size changed: w a s d e c move %g a step\n", new_step);
  }
  jobs_.retired.push_back(
      Jobs::Retired{std::move(scene_), std::move(accelerators_), jobs_.last_pass, jobs_.timing.running()});
  accelerators_.clear();
  results_.boxes_of = nullptr;  // a new structure may come to lie where the old one was
  inspector_replaced_scene();
  scene_ = std::move(prepared.scene);
  accelerators_.emplace(prepared.kind, std::move(prepared.built));
  keep_or_take_camera();
  watch_scene_files();  // the new scene's meshes
  results_.message = "reloaded";
  results_.warnings_to_show = prepared.warnings.size();
  if (!prepared.warnings.empty())
    std::fprintf(stderr, "raycast: %s\n", warnings_summary(scene_->path, prepared.warnings.size()).c_str());
  std::printf("r: reloaded %s (%zu shapes) in %.2f s\n", scene_->path.c_str(), scene_->shapes.size(), prepared.seconds);
  schedule_.scene_replaced();
}

}  // namespace raycast
