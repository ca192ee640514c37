// The window's slow preparations on a background thread, so that its event loop never waits
// for them: reading the scene file again (`r`: the file, its meshes, then the accelerator in
// use) and building an accelerator not built yet (the first frame, `b`). No GL here; the
// tests drive it directly.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "accel/accel_kinds.h"
#include "core/stopwatch.h"
#include "scene/scene.h"

namespace raycast {

// What a finished job hands over.
struct PreparedScene {
  bool reload = false;                // a reload (else a build for the viewer's scene)
  std::unique_ptr<Scene> scene;       // a reload's new scene; null for a build, or a reload that failed
  std::vector<std::string> warnings;  // the reader's, for a reload
  std::string error;                  // non-empty: the job failed (a reload's first FILE:LINE: ...)
  std::size_t error_count = 0;        // a reload's scene errors in all, the first one included
  std::string error_lines;            // those errors as the terminal shows them (scene_error.h), one a line
  AccelKind kind = AccelKind::kLinear;
  BuiltAccelerator built;  // over the new scene's shapes (a reload) or the given ones (a build)
  double seconds = 0;      // the whole job
};

// What reads a scene file: load_scene, or in tests one that waits for a signal.
using SceneLoader = std::function<Scene(const std::string& path, std::vector<std::string>& warnings)>;

class SceneJob {
 public:
  SceneJob() = default;
  ~SceneJob();  // waits for the running job
  SceneJob(const SceneJob&) = delete;
  SceneJob& operator=(const SceneJob&) = delete;

  // Reads the scene at path with load and builds kind over it. Only when nothing is running.
  void start_reload(const std::string& path, AccelKind kind, SceneLoader load);
  // Builds kind over shapes, which must stay alive and unchanged until the job has ended.
  void start_build(const std::vector<std::unique_ptr<Shape>>& shapes, AccelKind kind);

  bool running() const { return running_.load(); }
  // Nothing runs and no result waits to be taken: only then may a new job start, since starting
  // one drops the result of the last.
  bool idle() const;
  bool reloading() const { return running() && reloading_; }  // (reloading_ is set before running_)
  std::optional<AccelKind> building() const;                  // the kind being built, while running
  double elapsed_s() const;                                   // of the running (or last) job
  // Waits up to seconds for the running job to end; true if none runs any more.
  bool wait_for(double seconds);

  // The result of the job that ended since the last call, once.
  std::optional<PreparedScene> take_finished();

 private:
  void run(std::function<PreparedScene()> work, bool reloading, AccelKind kind);

  std::thread thread_;
  std::atomic<bool> running_{false};
  bool reloading_ = false;  // what the running job does; written only while none runs
  AccelKind kind_ = AccelKind::kLinear;
  Stopwatch started_;
  mutable std::mutex mutex_;  // guards finished_ and started_
  std::optional<PreparedScene> finished_;
};

}  // namespace raycast
