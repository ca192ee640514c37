#include "viewer/viewer_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <utility>

#include "core/atomic_file.h"
#include "core/image_memory.h"
#include "core/numbered_folder.h"
#include "core/output_folder.h"
#include "core/time_left.h"
#include "render/frame_files.h"
#include "render/orbit.h"
#include "scene/camera_line.h"
#include "scene/scene_file.h"
#include "viewer/camera_turn.h"
#include "viewer/key_table.h"
#include "viewer/overlay_text.h"

namespace raycast {

ViewerSession::ViewerSession(Scene scene_, const ViewerSettings& settings_)
    : scene(std::make_unique<Scene>(std::move(scene_))),
      settings(settings_),
      scene_loader(load_scene),
      job(settings_.threads),
      memory_reader([] { return available_memory(); }) {
  scene_name = std::filesystem::path(scene->path).filename().string();
  state.accel = settings.accel;
  state.camera = state.home_camera = settings.camera.value_or(scene->camera);
  window_width = render_width = settings.width;
  window_height = render_height = settings.height;
  warnings_to_show = settings.warning_count;
}

bool busy(const ViewerSession& v) { return v.job.running() || v.timing.running() || v.scene_job.running(); }

void request_render(ViewerSession& v, int step) {
  v.render_wanted = true;
  v.wanted_step = step;
}

std::optional<ImageSize> window_resized(ViewerSession& v, int width, int height, Clock::time_point now) {
  width = std::max(1, width);
  height = std::max(1, height);
  v.window_too_big = v.max_texture_side > 0 && std::max(width, height) > v.max_texture_side;
  if (v.window_too_big) {
    const RenderSize fitted =
        fitted_render_size(ImageSize{width, height}, v.max_texture_side, std::numeric_limits<std::uint64_t>::max(), 1);
    v.shrunk_to = fitted.size;
    v.window_size_note = "window shrunk to " + std::to_string(fitted.size.width) + "x" +
                         std::to_string(fitted.size.height) + " from " + std::to_string(width) + "x" +
                         std::to_string(height) + ": GL draws at most " + std::to_string(v.max_texture_side) +
                         " pixels a side";
    std::printf("resize: %s\n", v.window_size_note.c_str());
    return fitted.size;
  }
  if (width != v.shrunk_to.width || height != v.shrunk_to.height) v.window_size_note.clear();
  v.window_width = width;
  v.window_height = height;
  v.resize_pending = v.window_width != v.render_width || v.window_height != v.render_height;
  v.last_resize = now;
  return std::nullopt;
}

RenderSize render_size_for_window(const ViewerSession& v) {
  const std::optional<MemoryAvailable> available = v.memory_reader ? v.memory_reader() : std::nullopt;
  if (!available)
    return fitted_render_size(ImageSize{v.window_width, v.window_height}, v.max_texture_side,
                              std::numeric_limits<std::uint64_t>::max(), kWindowBytesPerPixel);
  std::uint64_t budget = available->bytes;
  if (v.buffers_held) budget += image_bytes(ImageSize{v.render_width, v.render_height}, kWindowBytesPerPixel);
  // The window's own buffers grow with the window, whatever the render's size.
  const std::uint64_t drawable = image_bytes(ImageSize{v.window_width, v.window_height}, kDrawableBytesPerPixel);
  budget = budget > drawable ? budget - drawable : 0;
  return fitted_render_size(ImageSize{v.window_width, v.window_height}, v.max_texture_side, budget,
                            kWindowBytesPerPixel);
}

void camera_moved(ViewerSession& v) {
  const bool fast = v.last_full && v.last_full->stats.render_ms <= kFullFrameBudgetMs;
  request_render(v, fast ? 1 : kPreviewStep);
  v.refine_pending = !fast;
  v.last_move = Clock::now();
}

double frames_per_second(const ViewerSession& v) {
  return v.last_full && v.last_full->stats.render_ms > 0 ? 1000.0 / v.last_full->stats.render_ms : 0.0;
}

std::optional<RenderStats> shown_render_stats(const ViewerSession& v) {
  if (!v.last_full || v.last_full->label.accel != v.state.accel) return std::nullopt;
  return v.last_full->stats;
}

namespace {

// The pass `p` waits for is cut short: it says so, once, and writes the next full frame.
void pending_write_moves_on(ViewerSession& v, const std::string& why) {
  if (!v.write_pending) return;
  if (!v.pending_write_moved_on)
    std::printf("p: the frame p was pressed for did not end (%s); writing the next full frame instead\n", why.c_str());
  v.pending_write_moved_on = true;
  v.message = "p: writing the next full frame";
}

// A pass that has ended but was not taken in yet is taken in now, before a new pass drops it:
// its frame may be the one `p` waits for.
void take_in_ended_pass(ViewerSession& v) {
  if (v.job.running()) return;
  if (const std::optional<PassResult> ended = v.job.take_finished()) pass_finished(v, *ended);
}

}  // namespace

void start_render(ViewerSession& v) {
  if (v.timing.running()) {
    // Said once: while the cancelled timing finishes its pass, a moving camera starts more renders.
    if (!v.timing.cancel_requested()) std::printf("timing cancelled: a new render started\n");
    v.timing.request_cancel();
    v.resume_after_timing = false;
  }
  const auto built = v.accelerators.find(v.state.accel);
  if (built == v.accelerators.end()) {  // render_wanted stays: the pass starts once it is built
    // Not while a finished build waits to be taken in: starting another would drop it, and a
    // window whose timer always came between a build's end and its taking-in rebuilt forever.
    if (v.scene_job.idle()) v.scene_job.start_build(v.scene->shapes, v.state.accel);
    return;
  }
  take_in_ended_pass(v);
  v.render_wanted = false;
  if (v.window_width != v.fitted_width || v.window_height != v.fitted_height) {  // memory is read once a size
    const RenderSize fitted = render_size_for_window(v);
    if (!fitted.note.empty() && fitted.note != v.render_size_note) std::printf("resize: %s\n", fitted.note.c_str());
    v.render_size_note = fitted.note;
    v.render_width = fitted.size.width;
    v.render_height = fitted.size.height;
    v.fitted_width = v.window_width;
    v.fitted_height = v.window_height;
  }
  v.buffers_held = true;
  v.pass_step = v.wanted_step;
  v.frame_complete = false;
  if (v.job.running()) pending_write_moves_on(v, "a new render replaced it");
  v.job.start(*v.scene, v.state.camera, *built->second.structure, v.render_width, v.render_height, v.pass_step,
              v.state.mode == ImageMode::kCost, PassLabel{v.state.accel, built->second.build_ms});
}

namespace {

// Writes the last full pass's frame, labelled with what made it: the accelerator chosen since
// may differ, and may not even be built yet.
void write_images_now(ViewerSession& v) {
  const PassResult& pass = *v.last_full;
  v.pending_write_moved_on = false;
  try {
    const RenderRecord record = render_record(*v.scene, pass.camera, pass.label.accel, pass.label.build_ms, pass.stats);
    const std::string dir = claim_numbered_folder(v.settings.write_dir);
    OutputFolder folder(dir, /*folder_is_new=*/true);  // a failed write takes the claimed folder back
    add_frame_files(folder, v.job.frame(), v.settings.depth_range, record);
    folder.commit();
    std::printf("p: wrote %zu files (%dx%d, %s) into %s\n", folder.names().size(), pass.width, pass.height,
                accel_name(pass.label.accel).c_str(), std::filesystem::absolute(dir).string().c_str());
    v.message = "wrote " + dir + "/";
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    v.message = "write failed (see terminal)";
  }
}

}  // namespace

void write_images_when_ready(ViewerSession& v) {
  if (v.frame_complete && !v.render_wanted && !v.refine_pending && v.last_full) return write_images_now(v);
  v.write_pending = true;
  if (!v.job.running() && !v.render_wanted) request_render(v, 1);
  std::printf("p: the render is not finished; writing when it is\n");
}

void reload(ViewerSession& v) {
  if (v.scene_job.running()) {
    if (!v.reload_again)
      std::printf("r: %s; reading the file again when it ends\n",
                  v.scene_job.reloading() ? "a reload is running" : "an accelerator is being built");
    v.reload_again = true;
    return;
  }
  v.reload_again = false;
  v.scene_job.start_reload(v.scene->path, v.state.accel, v.scene_loader);
}

namespace {

// After a reload: the view the user moved to stays, unless the file's camera line changed (its
// author meant a new view); --camera's view always stays.
void keep_or_take_camera(ViewerSession& v) {
  const Camera home = v.settings.camera.value_or(v.scene->camera);
  const bool moved = !same_camera(v.state.camera, v.state.home_camera);
  if (!same_camera(home, v.state.home_camera)) {
    v.state.camera = v.state.home_camera = home;
    std::printf("r: the file's camera line changed: showing its view%s\n",
                moved ? " (the moved view is gone; l prints a view to keep it)" : "");
  } else if (moved) {
    std::printf("r: %s: keeping the moved view (Backspace returns to it)\n",
                v.settings.camera ? "--camera gave the view" : "the file's camera line is unchanged");
  }
}

void take_in_new_scene(ViewerSession& v, PreparedScene& prepared) {
  const bool strict_failure = v.settings.strict && !prepared.warnings.empty() && prepared.error.empty();
  std::fputs(warning_lines(prepared.warnings, v.settings.strict).c_str(), stderr);
  if (strict_failure) prepared.error = warnings_summary(v.scene->path, prepared.warnings.size()) + " (--strict)";
  if (!prepared.error.empty()) {
    std::fprintf(stderr, "raycast: reload failed, keeping the old scene: %s\n", prepared.error.c_str());
    v.message = "reload failed (see terminal)";
    return;
  }
  take_in_ended_pass(v);
  if (v.job.running()) pending_write_moves_on(v, "the scene was reloaded");
  v.job.cancel();  // the job and the accelerators point into the old scene
  v.timing.cancel();
  v.accelerators.clear();
  v.boxes_of = nullptr;  // a new structure may come to lie where the old one was
  v.scene = std::move(prepared.scene);
  v.accelerators.emplace(prepared.kind, std::move(prepared.built));
  keep_or_take_camera(v);
  v.message = "reloaded";
  v.warnings_to_show = prepared.warnings.size();
  if (!prepared.warnings.empty())
    std::fprintf(stderr, "raycast: %s\n", warnings_summary(v.scene->path, prepared.warnings.size()).c_str());
  std::printf("r: reloaded %s (%zu shapes) in %.2f s\n", v.scene->path.c_str(), v.scene->shapes.size(),
              prepared.seconds);
  request_render(v, 1);
}

}  // namespace

void scene_job_finished(ViewerSession& v, PreparedScene prepared) {
  if (prepared.reload) {
    take_in_new_scene(v, prepared);
  } else if (!prepared.error.empty()) {
    std::fprintf(stderr, "raycast: building %s failed: %s\n", accel_name(prepared.kind).c_str(),
                 prepared.error.c_str());
    v.message = "building " + accel_name(prepared.kind) + " failed (see terminal)";
    v.render_wanted = false;  // else the next tick would try again at once
  } else {
    v.accelerators.emplace(prepared.kind, std::move(prepared.built));
  }
  if (v.reload_again) reload(v);
}

void mode_changed(ViewerSession& v) {
  if (v.state.mode == ImageMode::kCost && !v.job.shows_cost() && !v.render_wanted) request_render(v, 1);
}

namespace {

// Whether the accelerator in use counts its tests (one not built yet is taken to: it says once built).
bool accel_counts(const ViewerSession& v) {
  const auto built = v.accelerators.find(v.state.accel);
  return built == v.accelerators.end() || built->second.structure->counts_tests();
}

}  // namespace

CostView shown_cost_view(const ViewerSession& v) { return accel_counts(v) ? v.state.cost_view : CostView::kTime; }

std::vector<std::string> cost_lines(const ViewerSession& v) {
  if (v.state.mode != ImageMode::kCost) return {};
  const bool current = v.last_full && v.last_full->label.accel == v.state.accel && v.last_full->cost;
  return cost_overlay_lines(accel_name(v.state.accel), accel_counts(v), shown_cost_view(v),
                            current ? v.last_full->cost : std::nullopt);
}

const LineSet* boxes_to_draw(ViewerSession& v, std::string& line) {
  line.clear();
  if (!v.state.show_boxes) return nullptr;
  const auto built = v.accelerators.find(v.state.accel);
  if (built == v.accelerators.end()) return nullptr;
  const Accelerator* structure = built->second.structure.get();
  if (structure != v.boxes_of || v.state.box_level != v.boxes.level) {
    v.boxes = shown_boxes(*structure, v.state.box_level);
    v.state.box_level = v.boxes.level;  // . past the leaves stays at the leaves
    v.box_line_set = box_lines(v.boxes.boxes);
    v.boxes_of = structure;
  }
  line = boxes_line(accel_name(v.state.accel), v.boxes);
  project_lines(v.box_line_set, v.state.camera, v.window_width, v.window_height);
  return &v.box_line_set;
}

std::string view_text(const ViewerSession& v) { return view_text(v.state.camera, v.render_width, v.render_height); }

std::optional<Vec3> point_under(const ViewerSession& v, int x, int y) {
  const auto built = v.accelerators.find(v.state.accel);
  if (built == v.accelerators.end() || x < 0 || y < 0 || x >= v.window_width || y >= v.window_height)
    return std::nullopt;
  const Ray ray = v.state.camera.primary_ray(x, v.window_height - 1 - y, v.window_width, v.window_height);
  const std::optional<SceneHit> hit = built->second.structure->closest_hit(ray, Interval{});
  if (!hit) return std::nullopt;
  return ray.at(hit->hit.t);
}

void start_orbit(ViewerSession& v, int x, int y) {
  v.orbit_centre = point_under(v, x, y).value_or(scene_centre(*v.scene));
  v.orbiting = true;
  v.drag_x = x;
  v.drag_y = y;
}

void orbit_to(ViewerSession& v, int x, int y) {
  // As the left drag turns: right swings the eye so that the scene turns right, up looks up.
  v.state.camera =
      orbited_camera(v.state.camera, v.orbit_centre, -(x - v.drag_x) * kTurnPerPixel, -(y - v.drag_y) * kTurnPerPixel);
  v.drag_x = x;
  v.drag_y = y;
  camera_moved(v);
}

void wheel(ViewerSession& v, int x, int y, int notches) {
  if (notches == 0) return;
  const Vec3 centre = point_under(v, x, y).value_or(scene_centre(*v.scene));
  v.state.camera.eye = centre + std::pow(kWheelFactor, notches) * (v.state.camera.eye - centre);
  camera_moved(v);
}

void start_timing(ViewerSession& v) {
  if (v.job.running()) {
    v.job.cancel();
    v.resume_after_timing = true;
  }
  const int threads = v.settings.threads > 0 ? v.settings.threads : 1;  // as --time: single-threaded
  std::printf("t: timing %s, %d passes each, %dx%d, %d thread%s; building and estimating first...\n",
              accel_names(", ").c_str(), kTimingPasses, v.render_width, v.render_height, threads,
              threads == 1 ? "" : "s");
  std::fflush(stdout);
  v.timing.start(*v.scene, v.render_width, v.render_height, kTimingPasses, threads, [](const TimingEstimate& estimate) {
    // On the timing's thread, before its first pass: one printf, which no other line splits.
    std::printf("t: %s\n", estimate_line(estimate).c_str());
    std::fflush(stdout);
  });
}

// A finished pass: remember it, print its time, and write images that `p` asked for.
void pass_finished(ViewerSession& v, const PassResult& pass) {
  if (pass.stats.cancelled) {
    v.message = "render cancelled";
    return;
  }
  if (pass.preview_step != 1) return;
  v.last_full = pass;
  v.frame_complete = true;
  v.message.clear();
  if (!v.settings.quiet || v.print_next_time)
    std::printf("%s%s: %dx%d in %.1f ms on %d thread%s (%.3g Mrays/s)\n", v.print_next_time ? "b: " : "",
                accel_name(pass.label.accel).c_str(), pass.width, pass.height, pass.stats.render_ms, pass.stats.threads,
                pass.stats.threads == 1 ? "" : "s", rays_per_second(pass.stats) / 1e6);
  v.print_next_time = false;
  if (v.write_pending) {
    v.write_pending = false;
    write_images_now(v);
  }
}

void timing_finished(ViewerSession& v, const TimingResult& result) {
  const int done = result.passes_done();
  if (result.cancelled && done == 0) {
    std::printf("t: timing cancelled before its first pass ended\n");
    v.message = "timing cancelled before its first pass ended";
  } else if (result.cancelled) {
    // What finished is still worth seeing: a long timing may be cancelled after the slow passes.
    std::fputs(timing_table(result).c_str(), stdout);
    v.message =
        "timing cancelled after " + std::to_string(done) + (done == 1 ? " pass" : " passes") + " (table in terminal)";
  } else {
    std::fputs(timing_table(result).c_str(), stdout);
    if (result.estimate)
      std::printf("t: took %s (expected about %s)\n", duration_text(result.elapsed_ms / 1000).c_str(),
                  duration_text(result.estimate->total_ms() / 1000).c_str());
    v.message = timing_summary(result);
  }
  std::fflush(stdout);
  if (v.resume_after_timing) request_render(v, 1);
  v.resume_after_timing = false;
}

namespace {

// "timing 40% (pass 2 kdbvh), 25 s left, about 42 s in all, Esc cancels".
std::string timing_status(const TimingJob& timing) {
  const double fraction = timing.fraction();
  char text[128];
  std::snprintf(text, sizeof text, "timing %d%% (%s)", int(100 * fraction + 1e-9), timing.stage().c_str());
  std::string status = text;
  const std::string left = time_left_text(fraction, timing.elapsed_s());
  if (!left.empty()) status += ", " + left;
  if (const std::optional<TimingEstimate> estimate = timing.estimate())
    status += ", about " + duration_text(estimate->total_ms() / 1000) + " in all";
  return status + ", Esc cancels";
}

}  // namespace

std::string status_text(const ViewerSession& v) {
  if (v.timing.running()) return timing_status(v.timing);
  char text[160];
  std::string status;
  // The job may end between any two of these calls, so each answer is checked on its own: a
  // building() read after the job ended is empty (dereferencing it unchecked read a wild kind,
  // which AddressSanitizer caught in the window test).
  if (v.scene_job.reloading()) {
    std::snprintf(text, sizeof text, "reloading %s\xe2\x80\xa6 %.0f s", v.scene_name.c_str(), v.scene_job.elapsed_s());
    status = text;
  } else if (const std::optional<AccelKind> building = v.scene_job.building()) {
    std::snprintf(text, sizeof text, "building %s\xe2\x80\xa6 %.1f s", accel_name(*building).c_str(),
                  v.scene_job.elapsed_s());
    status = text;
  }
  if (v.job.running()) {
    const double fraction = double(v.job.rows_done()) / std::max(1, v.job.rows_total());
    status += (status.empty() ? "" : ", ") +
              progress_text(v.pass_step == 1 ? "rendering" : "preview", fraction, v.job.elapsed_s());
  }
  return status.empty() ? v.message : status;
}

std::string warnings_notice(const ViewerSession& v) {
  if (v.warnings_to_show == 0) return "";
  return warning_count_text(v.warnings_to_show) + " (see terminal); any key hides this";
}

std::string title_text(const ViewerSession& v) {
  std::string title = "raycast \xe2\x80\x94 " + v.scene_name + " \xe2\x80\x94 " + image_mode_name(v.state.mode) +
                      " \xe2\x80\x94 " + accel_name(v.state.accel) + " \xe2\x80\x94 ";
  char tail[64];
  if (v.job.running() || v.render_wanted || !v.last_full)
    std::snprintf(tail, sizeof tail, "rendering %d%%", 100 * v.job.rows_done() / std::max(1, v.job.rows_total()));
  else
    std::snprintf(tail, sizeof tail, "%.0f ms, %.0f fps", v.last_full->stats.render_ms, frames_per_second(v));
  return title + tail;
}

}  // namespace raycast
