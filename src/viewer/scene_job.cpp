#include "viewer/scene_job.h"

#include <chrono>
#include <utility>

#include "scene/scene_file.h"  // SceneError

namespace raycast {

SceneJob::~SceneJob() {
  if (thread_.joinable()) thread_.join();
}

void SceneJob::start_reload(const std::string& path, AccelKind kind, SceneLoader load) {
  run(
      [path, kind, load = std::move(load)] {
        PreparedScene prepared;
        prepared.reload = true;
        prepared.kind = kind;
        try {
          prepared.scene = std::make_unique<Scene>(load(path, prepared.warnings));
        } catch (const SceneError& error) {
          prepared.error = error.what();
          prepared.error_count = error.count();
          prepared.error_lines = raycast::error_lines(error, "raycast: ");
          return prepared;
        }
        // Built where the scene will stay: the structure refers to this very shapes vector.
        prepared.built = build_accelerator(kind, prepared.scene->shapes);
        return prepared;
      },
      /*reloading=*/true, kind);
}

void SceneJob::start_build(const std::vector<std::unique_ptr<Shape>>& shapes, AccelKind kind) {
  run(
      [&shapes, kind] {
        PreparedScene prepared;
        prepared.kind = kind;
        prepared.built = build_accelerator(kind, shapes);
        return prepared;
      },
      /*reloading=*/false, kind);
}

void SceneJob::run(std::function<PreparedScene()> work, bool reloading, AccelKind kind) {
  if (thread_.joinable()) thread_.join();  // ended already: callers start only when idle
  reloading_ = reloading;
  kind_ = kind;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    started_ = Stopwatch();
    finished_.reset();
  }
  running_ = true;
  thread_ = std::thread([this, work = std::move(work), reloading, kind] {
    PreparedScene prepared;
    try {
      prepared = work();
    } catch (const std::exception& error) {  // out of memory building, say: the window carries on
      prepared = PreparedScene{};
      prepared.reload = reloading;
      prepared.kind = kind;
      prepared.error = error.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    prepared.seconds = started_.elapsed_ms() / 1000.0;
    finished_ = std::move(prepared);
    running_ = false;
  });
}

bool SceneJob::idle() const {
  if (running()) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  return !finished_.has_value();
}

std::optional<AccelKind> SceneJob::building() const {
  if (!running()) return std::nullopt;
  return kind_;
}

double SceneJob::elapsed_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_.elapsed_ms() / 1000.0;
}

bool SceneJob::wait_for(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return !running();
}

std::optional<PreparedScene> SceneJob::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<PreparedScene> result;
  result.swap(finished_);
  return result;
}

}  // namespace raycast
