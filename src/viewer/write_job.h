// `p`'s files, written on a thread of their own: encoding and flushing a large frame's PNG and
// PFM files takes longer than a window may stop for. One write at a time; no GL here.
#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "render/frame.h"
#include "render/frame_files.h"

namespace raycast {

struct WriteResult {
  std::string dir;        // the numbered folder written (empty if none was claimed)
  std::size_t files = 0;  // how many files it holds
  int width = 0, height = 0;
  AccelKind accel = AccelKind::kLinear;
  std::string error;  // non-empty: the write failed (FileError's text), and left no folder
};

class WriteJob {
 public:
  WriteJob() = default;
  ~WriteJob();  // waits for the running write: a half-written set would be taken back anyway
  WriteJob(const WriteJob&) = delete;
  WriteJob& operator=(const WriteJob&) = delete;

  // Writes frame's files (add_frame_files) into a new numbered folder inside base. Only when
  // nothing runs and no result waits.
  void start(Frame frame, const RenderRecord& record, const DepthRange& depth_range, const std::string& base);
  bool running() const { return running_.load(); }
  bool idle() const;                           // nothing runs and no result waits to be taken
  bool wait_for(double seconds);               // true if no write runs any more
  std::optional<WriteResult> take_finished();  // the write that ended since the last call, once

 private:
  std::thread thread_;
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;  // guards finished_
  std::optional<WriteResult> finished_;
};

}  // namespace raycast
