// The controller's input and schedule: what each event does, and how the jobs are started and
// taken in. What a frame shows is in viewer_view.cpp.
#include "viewer/viewer.h"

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

namespace raycast {

Viewer::Viewer(Scene scene, const ViewerSettings& settings, ViewerHooks hooks)
    : scene_(std::make_unique<Scene>(std::move(scene))),
      settings_(settings),
      hooks_(std::move(hooks)),
      jobs_(settings.threads) {
  if (!hooks_.load) hooks_.load = load_scene;
  if (!hooks_.memory) hooks_.memory = [] { return available_memory(); };
  scene_name_ = std::filesystem::path(scene_->path).filename().string();
  state_.accel = settings_.accel;
  state_.overlay = settings_.overlay;
  state_.camera = state_.home_camera = settings_.camera.value_or(scene_->camera);
  settings_.scale = std::max(1, settings_.scale);
  input_.render_width = settings_.width;
  input_.render_height = settings_.height;
  input_.window_width = settings_.width * settings_.scale;
  input_.window_height = settings_.height * settings_.scale;
  results_.warnings_to_show = settings_.warning_count;
  if (settings_.watch && !settings_.headless) {
    watch_ = std::make_unique<FileWatch>();
    watch_scene_files();
  }
}

void Viewer::watch_scene_files() {
  if (!watch_) return;
  std::vector<std::string> files = scene_->mesh_files;
  files.insert(files.begin(), scene_->path);
  const std::string before = watch_->error();
  watch_->watch(files);
  // Said when it changes: a folder that cannot be watched is not worth a line at every reload.
  if (const std::string error = watch_->error(); !error.empty() && error != before)
    std::fprintf(stderr, "raycast: %s; r reads the scene file again\n", error.c_str());
}

Viewer::~Viewer() { stop(0); }

void Viewer::guarded(const char* what, const std::function<void()>& fn) {
  std::string error;
  try {
    fn();
    return;
  } catch (const std::exception& caught) {
    error = caught.what();
  } catch (...) {
    error = "an unknown exception";
  }
  // Whatever was under way is dropped; the last frame stays and the window goes on. The same
  // error again (a tick that fails every time) is said once.
  try {
    if (error != results_.last_error)
      std::fprintf(stderr, "raycast: internal error while %s: %s; keeping the last frame\n", what, error.c_str());
    results_.last_error = error;
    ++results_.internal_errors;
    results_.message = "internal error (see terminal)";
    results_.redraw = true;
    schedule_.cancelled();
  } catch (...) {  // not even the report could be made (no memory): nothing more to do
  }
}

bool Viewer::busy() const {
  return jobs_.render.running() || jobs_.timing.running() || jobs_.scene.running() || jobs_.write.running();
}

bool Viewer::idle() const {
  // A job that has ended is not done with until a tick has taken its result in (the table, the
  // message, a reload's scene); once quitting, none is taken in any more.
  const bool taken_in =
      schedule_.quitting() || (jobs_.render.idle() && jobs_.timing.idle() && jobs_.scene.idle() && jobs_.write.idle());
  return !busy() && taken_in && !schedule_.picture_pending() && schedule_.write() == WriteRequest::kNone &&
         !schedule_.reload_queued() && !jobs_.write_queued;
}

int Viewer::poll_ms() const { return busy() || schedule_.picture_pending() ? kBusyPollMs : kIdlePollMs; }

bool Viewer::take_redraw() { return std::exchange(results_.redraw, false); }

const BuiltAccelerator* Viewer::built(AccelKind kind) const {
  const auto found = accelerators_.find(kind);
  return found == accelerators_.end() ? nullptr : &found->second;
}

std::string Viewer::unfinished_work() const {
  if (jobs_.scene.reloading()) return "the scene is read again";
  if (jobs_.scene.running()) return "an accelerator is built";
  if (jobs_.write.running()) return "p's files are written (the next raycast writing there removes their temporaries)";
  if (jobs_.timing.running()) return "the timing finishes its pass";
  return "nothing";
}

bool Viewer::stop(double wait_s) {
  schedule_.quit();
  jobs_.render.cancel();
  jobs_.timing.request_cancel();
  const auto ended = [&] { return !jobs_.timing.running() && !jobs_.scene.running() && !jobs_.write.running(); };
  // A write is worth a longer wait than a reload: it holds the user's images.
  jobs_.write.wait_for(std::max(wait_s, kWriteWaitS));
  const Stopwatch waited;
  while (!ended() && waited.elapsed_ms() < wait_s * 1000) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (!ended()) return false;
  jobs_.timing.cancel();  // joins the thread that has ended
  return true;
}

// ---- input ----

void Viewer::key(unsigned char key) {
  guarded("handling a key", [&] {
    if (schedule_.quitting()) return;
    if (results_.warnings_to_show > 0) {  // the first key after a load acknowledges its warnings
      results_.warnings_to_show = 0;
      results_.redraw = true;
    }
    // --keys are pressed before anything has run: Esc quits there, as it does in an idle window.
    act(handle_key(state_, key, busy() && !settings_.headless), key);
    advance();  // a pass the key asked for starts now rather than at the next tick
    results_.redraw = true;
  });
}

// The one place a key's action is carried out, for the window and for --headless --keys.
void Viewer::act(ViewerAction action, unsigned char key) {
  const bool headless = settings_.headless;
  switch (action) {
    case ViewerAction::kNone:
      if (headless) std::fprintf(stderr, "raycast: --keys: '%s' is not a key; ignored\n", key_name(key).c_str());
      return;
    case ViewerAction::kRedraw:
      if (key_topic(key) == KeyTopic::kHelp && !headless)
        for (const std::string& line : key_help_lines()) std::printf("  %s\n", line.c_str());
      mode_changed();
      results_.image_stale = true;
      return;
    case ViewerAction::kRender:
      results_.print_next_time = !headless;
      schedule_.want_pass(1);
      return;
    case ViewerAction::kMoveRender: camera_moved(); return;
    case ViewerAction::kTime:
      if (headless)
        std::fprintf(stderr, "raycast: --keys: '%s' (timing) is ignored headlessly; use --time\n",
                     key_name(key).c_str());
      else
        start_timing();
      return;
    case ViewerAction::kWrite:
      if (headless)
        std::fprintf(stderr, "raycast: --keys: '%s' (write): --headless writes the images anyway\n",
                     key_name(key).c_str());
      else
        write_when_ready();
      return;
    case ViewerAction::kReload:
      if (headless)
        std::fprintf(stderr, "raycast: --keys: '%s' (reload): the scene was just read; ignored\n",
                     key_name(key).c_str());
      else
        reload();
      return;
    case ViewerAction::kPrintCamera:
      std::fputs(view_text(state_.camera, input_.render_width, input_.render_height).c_str(), stdout);
      std::fflush(stdout);
      return;
    case ViewerAction::kCancel: cancel(); return;
    case ViewerAction::kQuit:
      quit_asked_ = true;
      if (!headless) quit();  // --keys: the keys after it are not applied, the run goes on
      return;
  }
}

void Viewer::button(MouseButton button, bool down, int x, int y) {
  guarded("handling a mouse button", [&] {
    if (schedule_.quitting()) return;
    if (button == MouseButton::kRight) {
      if (down && !input_.dragging)
        start_orbit(x, y);
      else
        input_.orbiting = false;
    } else if (button == MouseButton::kLeft && !input_.orbiting) {
      input_.dragging = down;
      input_.drag_x = x;
      input_.drag_y = y;
    }
    // A drag that ends is where the camera comes to rest: a preview is refined kMoveSettle later.
    schedule_.mouse_pressed_or_released(now_);
  });
}

void Viewer::motion(int x, int y) {
  guarded("handling a mouse drag", [&] {
    if (schedule_.quitting()) return;
    if (input_.orbiting)
      orbit_to(x, y);
    else if (input_.dragging)
      turn_to(x, y);
    else
      return;
    advance();
  });
}

void Viewer::wheel(int notches, int x, int y) {
  guarded("handling the wheel", [&] {
    if (schedule_.quitting() || notches == 0) return;
    const Vec3 centre = point_under(x, y).value_or(scene_centre(*scene_));
    state_.camera.eye = centre + std::pow(kWheelFactor, notches) * (state_.camera.eye - centre);
    camera_moved();
    advance();
  });
}

std::optional<ImageSize> Viewer::resize(int width, int height) {
  std::optional<ImageSize> shrink;
  guarded("handling a resize", [&] {
    results_.redraw = true;
    width = std::max(1, width);
    height = std::max(1, height);
    input_.window_too_big = max_texture_side_ > 0 && std::max(width, height) > max_texture_side_;
    if (input_.window_too_big) {
      const RenderSize fitted =
          fitted_render_size(ImageSize{width, height}, max_texture_side_, std::numeric_limits<std::uint64_t>::max(), 1);
      input_.shrunk_to = fitted.size;
      input_.window_size_note = "window shrunk to " + std::to_string(fitted.size.width) + "x" +
                                std::to_string(fitted.size.height) + " from " + std::to_string(width) + "x" +
                                std::to_string(height) + ": GL draws at most " + std::to_string(max_texture_side_) +
                                " pixels a side";
      std::printf("resize: %s\n", input_.window_size_note.c_str());
      shrink = fitted.size;
      return;
    }
    if (width != input_.shrunk_to.width || height != input_.shrunk_to.height) input_.window_size_note.clear();
    if (width == input_.window_width && height == input_.window_height) return;
    input_.window_width = width;
    input_.window_height = height;
    schedule_.resized(now_);
  });
  return shrink;
}

void Viewer::close(const std::string& why) {
  guarded("closing", [&] {
    if (schedule_.quitting()) return;
    std::printf("%s: quitting\n", why.c_str());
    quit();
  });
}

void Viewer::tick(Clock::time_point now) {
  guarded("updating the window", [&] {
    now_ = now;
    if (schedule_.quitting()) return;
    schedule_.tick(now, input_.dragging || input_.orbiting);
    if (watch_ && watch_->changed(now)) {
      std::printf("%s was saved: reading it again\n", scene_name_.c_str());
      reload();
    }
    poll_jobs();
    advance();
    if (busy()) results_.redraw = true;  // progress in the overlay
  });
}

// ---- the schedule carried out ----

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
                         step, state_.mode == ImageMode::kCost, PassLabel{state_.accel, built->second.build_ms});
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
  results_.frame_complete = true;
  results_.message.clear();
  if (!settings_.quiet || results_.print_next_time)
    std::printf("%s%s: %dx%d in %.1f ms on %d thread%s (%.3g Mrays/s)\n", results_.print_next_time ? "b: " : "",
                accel_name(pass.label.accel).c_str(), pass.width, pass.height, pass.stats.render_ms, pass.stats.threads,
                pass.stats.threads == 1 ? "" : "s", rays_per_second(pass.stats) / 1e6);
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
    std::fprintf(stderr, "raycast: reload failed, keeping the old scene: %s\n", prepared.error.c_str());
    results_.message = "reload failed (see terminal)";
    watch_scene_files();  // takes up a folder that went away and came back
    return;
  }
  take_in_ended_pass();
  if (jobs_.render.running()) cut_short("the scene was reloaded");
  // The pass and the timing read the old scene and its structures: they stop soon, and those
  // stay until they have (a timing cannot stop half-way through a build).
  jobs_.render.request_cancel();
  jobs_.timing.request_cancel();
  jobs_.retired.push_back(
      Jobs::Retired{std::move(scene_), std::move(accelerators_), jobs_.last_pass, jobs_.timing.running()});
  accelerators_.clear();
  results_.boxes_of = nullptr;  // a new structure may come to lie where the old one was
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

// ---- what the keys start ----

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
  if (schedule_.write_requested(results_.frame_complete && results_.last_full.has_value())) return write_now();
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
  const RenderRecord record = render_record(*scene_, pass.camera, pass.label.accel, pass.label.build_ms, pass.stats);
  jobs_.write.start(jobs_.render.take_frame(), record, settings_.depth_range, settings_.write_dir);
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

void Viewer::start_timing() {
  if (jobs_.timing.running()) {  // a cancelled timing still finishing its pass
    std::printf("t: the last timing is still stopping; press t again in a moment\n");
    return;
  }
  jobs_.render.request_cancel();  // it stops soon; the timing need not wait for it
  schedule_.timing_started();
  const int threads = settings_.threads > 0 ? settings_.threads : 1;  // as --time: single-threaded
  std::printf("t: timing %s, %d passes each, %dx%d, %d thread%s; building and estimating first...\n",
              accel_names(", ").c_str(), kTimingPasses, input_.render_width, input_.render_height, threads,
              threads == 1 ? "" : "s");
  std::fflush(stdout);
  jobs_.timing.start(*scene_, input_.render_width, input_.render_height, kTimingPasses, threads,
                     [](const TimingEstimate& estimate) {
                       // On the timing's thread, before its first pass: one printf, which no other line splits.
                       std::printf("t: %s\n", estimate_line(estimate).c_str());
                       std::fflush(stdout);
                     });
}

void Viewer::timing_finished(const TimingResult& result) {
  const int done = result.passes_done();
  if (result.cancelled && done == 0) {
    std::printf("t: timing cancelled before its first pass ended\n");
    results_.message = "timing cancelled before its first pass ended";
  } else if (result.cancelled) {
    // What finished is still worth seeing: a long timing may be cancelled after the slow passes.
    std::fputs(timing_table(result).c_str(), stdout);
    results_.message =
        "timing cancelled after " + std::to_string(done) + (done == 1 ? " pass" : " passes") + " (table in terminal)";
  } else {
    std::fputs(timing_table(result).c_str(), stdout);
    if (result.estimate)
      std::printf("t: took %s (expected about %s)\n", duration_text(result.elapsed_ms / 1000).c_str(),
                  duration_text(result.estimate->total_ms() / 1000).c_str());
    results_.message = timing_summary(result);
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
  state_.camera.orientation = turned_orientation(state_.camera.orientation, -(x - input_.drag_x) * kTurnPerPixel,
                                                 -(y - input_.drag_y) * kTurnPerPixel);
  input_.drag_x = x;
  input_.drag_y = y;
  camera_moved();
}

void Viewer::orbit_to(int x, int y) {
  // As the left drag turns: right swings the eye so that the scene turns right, up looks up.
  state_.camera = orbited_camera(state_.camera, input_.orbit_centre, -(x - input_.drag_x) * kTurnPerPixel,
                                 -(y - input_.drag_y) * kTurnPerPixel);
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
  const int image_x = int(std::int64_t(x) * width / input_.window_width);
  const int image_y = int(std::int64_t(y) * height / input_.window_height);
  const Ray ray = state_.camera.primary_ray(image_x, height - 1 - image_y, width, height);
  const std::optional<SceneHit> hit = built->second.structure->closest_hit(ray, Interval{});
  if (!hit) return std::nullopt;
  return ray.at(hit->hit.t);
}

}  // namespace raycast
