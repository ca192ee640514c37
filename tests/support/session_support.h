// What the window's controller tests share: a small scene in a scratch folder, settings for a
// quick window, a stepped clock that the tests advance tick by tick (only the background jobs
// run in real time), a scene reader that waits for the test, and stdout captured.
#pragma once

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "scene/scene_file.h"
#include "temp_dir.h"
#include "test_scenes.h"
#include "test_values.h"
#include "viewer/viewer.h"

namespace raycast {
namespace session_support {
namespace fs = std::filesystem;

constexpr auto kTickStep = std::chrono::milliseconds(2);  // of the stepped clock, per tick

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
  settings.watch = false;  // these tests reload with r; the watch has tests of its own
  settings.write_dir = write_dir.string();
  return settings;
}

// What the window's timer does: ticks, each step later on the stepped clock now, until done()
// holds after a tick. False if it did not within kJobDeadline of real time. Uses no Catch
// macro, so that a thread of its own may call it.
template <typename Done>
bool ticked_until(Viewer& v, Clock::time_point& now, Done done, Clock::duration step = kTickStep) {
  const auto deadline = std::chrono::steady_clock::now() + kJobDeadline;
  for (;;) {
    now += step;
    v.tick(now);
    if (done()) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the jobs' time
  }
}

// ticked_until, failing the test rather than hanging when the job never ends.
template <typename Done>
void tick_until(Viewer& v, Clock::time_point& now, Done done, Clock::duration step = kTickStep) {
  if (!ticked_until(v, now, done, step)) FAIL("the viewer did not get there; its status: " << v.status());
}

// Ticks until nothing runs, is wanted or waits to be taken in: a moved camera's previews are
// refined on the way, since the stepped clock passes kMoveSettle.
inline void tick_until_idle(Viewer& v, Clock::time_point& now) {
  tick_until(v, now, [&] { return v.idle(); });
}

// What fn prints on stdout, through a file in dir. stdout is given back even when fn fails a
// check (Catch2 throws), so that the report is seen.
template <typename Fn>
std::string printed_by(const fs::path& dir, Fn fn) {
  const fs::path captured = dir / "printed.txt";
  {
    struct Redirected {
      int saved = -1, file = -1;
      explicit Redirected(const fs::path& path) {
        std::fflush(stdout);
        saved = ::dup(STDOUT_FILENO);
        file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(file, STDOUT_FILENO);
      }
      ~Redirected() {
        std::fflush(stdout);
        ::dup2(saved, STDOUT_FILENO);
        ::close(saved);
        ::close(file);
      }
    } redirected(captured);
    fn();
  }
  return file_text(captured);
}

// Writes kSmallScene into dir/small.scn, closed when this returns, and gives its path.
inline fs::path small_scene_in(const fs::path& dir) {
  std::ofstream(dir / "small.scn") << kSmallScene;
  return dir / "small.scn";
}

// Removes its folder when it goes: declared before a viewer, after the viewer has stopped.
struct RemovedAtEnd {
  fs::path path;
  ~RemovedAtEnd() { fs::remove_all(path); }
};

// kSmallScene in a fresh temporary folder, a viewer on it that writes into folder/out, and
// its stepped clock, which starts where the viewer's does: the set-up most tests here share.
// The folder goes when the test ends, passed or not.
struct SmallViewer {
  explicit SmallViewer(const std::string& name, const std::function<void(ViewerSettings&)>& adjust = {},
                       ViewerHooks hooks = {})
      : folder{fresh_temp_dir("raycast_viewer", name)},
        v(load_file(small_scene_in(folder.path)), settings(adjust), std::move(hooks)) {}
  ViewerSettings settings(const std::function<void(ViewerSettings&)>& adjust) const {
    ViewerSettings settings = small_settings(folder.path / "out");
    if (adjust) adjust(settings);
    return settings;
  }
  RemovedAtEnd folder;
  Viewer v;
  Clock::time_point now{};
};

// The grid of spheres (many_spheres_scene) with the linear list, 64 x kSlowFrameHeight: a full
// pass is far over kFullFrameBudgetMs and lasts long enough to be running still
// when the next key comes. Another accelerator may be given to start with.
struct SlowViewer {
  explicit SlowViewer(const std::string& name, AccelKind accel = AccelKind::kLinear)
      : folder{fresh_temp_dir("raycast_viewer", name)}, v(load(), settings(accel)) {}
  Scene load() const {
    std::ofstream(folder.path / "many.scn") << many_spheres_scene();
    return load_file(folder.path / "many.scn");
  }
  ViewerSettings settings(AccelKind accel) const {
    ViewerSettings settings = small_settings(folder.path / "out");
    settings.width = 64;
    settings.height = kSlowFrameHeight;
    settings.accel = accel;
    return settings;
  }
  RemovedAtEnd folder;
  Viewer v;
  Clock::time_point now{};
};

// A scene reader (ViewerHooks::load) that waits until the test lets each read go, so that a
// reload is certainly still running while the test presses keys; it counts the reads.
class ReadGate {
 public:
  SceneLoader loader() {
    return [this](const std::string& file, std::vector<std::string>& warnings) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return open_ || allowed_ > done_; });
        ++done_;
      }
      return load_scene(file, warnings);
    };
  }
  void allow_one() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++allowed_;
    changed_.notify_all();
  }
  void open() {  // every read from now on goes at once
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    changed_.notify_all();
  }
  int reads() {
    std::lock_guard<std::mutex> lock(mutex_);
    return done_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int allowed_ = 0, done_ = 0;
  bool open_ = false;
};

// Opens the gate when it goes: declared after the viewer, so that a test that fails while a
// read waits does not leave the viewer's destructor waiting for it.
struct OpenedAtEnd {
  ReadGate& gate;
  ~OpenedAtEnd() { gate.open(); }
};

}  // namespace session_support
}  // namespace raycast
