// The controller: its input methods and its clock. What the schedule's wishes start and how the
// jobs' results are taken in is in viewer_jobs.cpp, what the keys start in viewer_actions.cpp,
// what a frame shows in viewer_view.cpp.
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
#include "viewer/move_step.h"
#include "viewer/overlay_layout.h"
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
  state_.move_step = scene_move_step(*scene_);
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
  const bool save_pending = watch_ && !schedule_.quitting() && watch_->settles_at().has_value();  // a reload follows
  return !busy() && taken_in && !save_pending && !schedule_.picture_pending() &&
         schedule_.write() == WriteRequest::kNone && !schedule_.reload_queued() && !jobs_.write_queued;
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

void Viewer::key(KeyCode key) {
  guarded("handling a key", [&] {
    if (schedule_.quitting()) return;
    if (results_.warnings_to_show > 0) {  // the first key after a load acknowledges its warnings
      results_.warnings_to_show = 0;
      results_.redraw = true;
    }
    // --keys are pressed before anything has run: Esc quits there, as it does in an idle window.
    act(handle_key(state_, key, busy() && !settings_.headless), key);
    advance();  // a pass the key asked for starts now rather than at the next tick
    walk_inspected_pixel();
    results_.redraw = true;
  });
}

// The one place a key's action is carried out, for the window and for --headless --keys.
void Viewer::act(ViewerAction action, KeyCode key) {
  const bool headless = settings_.headless;
  switch (action) {
    case ViewerAction::kNone:
      if (headless) std::fprintf(stderr, "raycast: --keys: '%s' is not a key; ignored\n", key_name(key).c_str());
      return;
    case ViewerAction::kRedraw:
      // Once, when the list appears: the terminal has room for all of it, and its pages are the overlay's.
      if (key_topic(key) == KeyTopic::kHelp && !headless && state_.help && state_.help_page == 0)
        for (const std::string& line : key_help_lines()) std::printf("  %s\n", line.c_str());
      mode_changed();
      results_.image_stale = true;
      return;
    case ViewerAction::kRender:
      results_.print_next_time = !headless;
      // b walks the inspected pixel again with the new structure: worth its table.
      results_.print_walk = state_.inspecting && inspector_.pixel().has_value();
      schedule_.want_pass(1);
      return;
    case ViewerAction::kInspect: clamp_inspect_step(); return;
    case ViewerAction::kMoveRender: camera_moved(); return;
    case ViewerAction::kTime:
    case ViewerAction::kTimeAll:
      if (headless)
        std::fprintf(stderr, "raycast: --keys: '%s' (timing) is ignored headlessly; use --time\n",
                     key_name(key).c_str());
      else
        start_timing(action == ViewerAction::kTimeAll);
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
      // While inspecting, a press is a click until it moves beyond kClickRadius.
      const bool clicked = !down && input_.click_pending && within_click(x, y);
      input_.click_pending = down && state_.inspecting;
      input_.press_x = x;
      input_.press_y = y;
      input_.dragging = down;
      input_.drag_x = x;
      input_.drag_y = y;
      if (clicked) click(x, y);
    }
    // A drag that ends is where the camera comes to rest: a preview is refined kMoveSettle later.
    schedule_.mouse_pressed_or_released(now_);
  });
}

void Viewer::motion(int x, int y) {
  guarded("handling a mouse drag", [&] {
    if (schedule_.quitting()) return;
    if (input_.orbiting) {
      orbit_to(x, y);
    } else if (input_.dragging) {
      if (input_.click_pending && within_click(x, y)) return;  // still a click: the view stays
      input_.click_pending = false;                            // a drag, turning from where the press began
      turn_to(x, y);
    } else {
      return;
    }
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
    // The strip under the picture is the window's too: the picture is what is left above it.
    const bool strip = state_.mode == ImageMode::kCost && state_.overlay;
    height = std::max(1, height - (strip ? cost_strip_height(width) : 0));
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
    walk_inspected_pixel();              // in the pass that just ended, or with the structure just built
    if (busy()) results_.redraw = true;  // progress in the overlay
  });
}

}  // namespace raycast
