// What the window's session tests share: a small scene in a scratch folder, settings for a
// quick window, and the steps the window's timer takes, run until nothing is left to do.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "scene/scene_file.h"
#include "temp_dir.h"
#include "test_scenes.h"
#include "viewer/viewer_session.h"

namespace raycast {
namespace session_support {
namespace fs = std::filesystem;

inline std::string file_text(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline Scene load_file(const fs::path& path) {
  std::vector<std::string> warnings;
  return load_scene(path.string(), warnings);
}

inline ViewerSettings small_settings(const fs::path& write_dir) {
  ViewerSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.accel = AccelKind::kKdBvh;
  settings.threads = 2;
  settings.quiet = true;
  settings.write_dir = write_dir.string();
  return settings;
}

// What the window's timer does, until nothing runs and nothing is wanted any more.
inline void run_until_idle(ViewerSession& v) {
  for (;;) {
    if (v.render_wanted) start_render(v);
    while (busy(v)) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (const std::optional<PassResult> pass = v.job.take_finished()) pass_finished(v, *pass);
    if (const std::optional<TimingResult> result = v.timing.take_finished()) timing_finished(v, *result);
    if (std::optional<PreparedScene> prepared = v.scene_job.take_finished())
      scene_job_finished(v, std::move(*prepared));
    if (!v.render_wanted && !busy(v)) return;
  }
}

// run_until_idle, then what the window's timer does once a moved camera rests: a slow frame
// (over kFullFrameBudgetMs, as a sanitizer build's may be) moves in previews, refined at rest.
inline void run_until_rested(ViewerSession& v) {
  run_until_idle(v);
  if (!v.refine_pending) return;
  v.refine_pending = false;
  request_render(v, 1);
  run_until_idle(v);
}

// Waits for the scene job and takes its result in, as the window's timer would.
inline void finish_scene_job(ViewerSession& v) {
  while (v.scene_job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::optional<PreparedScene> prepared = v.scene_job.take_finished();
  REQUIRE(prepared);
  scene_job_finished(v, std::move(*prepared));
}

// Starts a full pass: the first one builds its accelerator in the background before it starts.
inline void start_pass(ViewerSession& v) {
  request_render(v, 1);
  start_render(v);
  if (v.job.running()) return;
  finish_scene_job(v);
  start_render(v);
  REQUIRE(v.job.running());
}

// What fn prints on stdout, through a file in dir.
template <typename Fn>
std::string printed_by(const fs::path& dir, Fn fn) {
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  const fs::path captured = dir / "printed.txt";
  const int file = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(file, STDOUT_FILENO);
  fn();
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  ::close(file);
  std::ifstream in(captured);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Writes kSmallScene into dir/small.scn, closed when this returns, and gives its path.
inline fs::path small_scene_in(const fs::path& dir) {
  std::ofstream(dir / "small.scn") << kSmallScene;
  return dir / "small.scn";
}

// Removes its folder when it goes: declared before a session, after the session has stopped.
struct RemovedAtEnd {
  fs::path path;
  ~RemovedAtEnd() { fs::remove_all(path); }
};

// kSmallScene in a fresh temporary folder, and a session on it that writes into folder/out:
// the set-up most tests here share. The folder goes when the test ends, passed or not.
struct SmallSession {
  explicit SmallSession(const std::string& name)
      : folder{fresh_temp_dir("raycast_session", name)},
        v(load_file(small_scene_in(folder.path)), small_settings(folder.path / "out")) {}
  RemovedAtEnd folder;
  ViewerSession v;
};

}  // namespace session_support
}  // namespace raycast
