#include "viewer/write_job.h"

#include <chrono>
#include <utility>

#include "core/numbered_folder.h"
#include "core/output_folder.h"

namespace raycast {

WriteJob::~WriteJob() {
  if (thread_.joinable()) thread_.join();
}

void WriteJob::start(Frame frame, const RenderRecord& record, const DepthRange& depth_range, const std::string& base) {
  if (thread_.joinable()) thread_.join();  // ended: running() was false
  running_ = true;
  thread_ = std::thread([this, frame = std::move(frame), record, depth_range, base] {
    WriteResult result;
    result.width = frame.width;
    result.height = frame.height;
    result.accel = record.accel;
    try {
      const std::string dir = claim_numbered_folder(base);
      result.dir = dir;
      OutputFolder folder(dir, /*folder_is_new=*/true);  // a failed write takes the claimed folder back
      add_frame_files(folder, frame, depth_range, record);
      folder.commit();
      result.files = folder.names().size();
    } catch (const std::exception& error) {  // FileError, or no memory for the files' bytes
      result.error = error.what();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = std::move(result);
    }
    running_ = false;
  });
}

bool WriteJob::wait_for(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return !running();
}

bool WriteJob::idle() const {
  if (running()) return false;  // (finished_ is set before running_ is cleared)
  std::lock_guard<std::mutex> lock(mutex_);
  return !finished_.has_value();
}

std::optional<WriteResult> WriteJob::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<WriteResult> result;
  result.swap(finished_);
  return result;
}

}  // namespace raycast
