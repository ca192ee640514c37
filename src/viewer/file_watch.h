// Tells the window when the files a scene reads (the scene file and its meshes) have been saved,
// so that it can read the scene again. Linux inotify, on each file's folder rather than on the
// file: editors save by writing in place, by renaming a temporary over the file, or by deleting
// it and creating it again, and a watch on the file itself would stay with the old file after
// the last two. Never blocks: changed(now) reads what the kernel has queued and answers at once,
// and it says yes only once the writes have settled, so that a save in several writes is one
// reload. The time comes in only as an argument, so that tests step a clock. No GL, no GLUT.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

struct inotify_event;

namespace raycast {

class FileWatch {
 public:
  using Clock = std::chrono::steady_clock;
  // How long no event for a watched file must have arrived before a change is reported: longer
  // than the gaps between an editor's writes of one save, short enough to feel immediate.
  static constexpr std::chrono::milliseconds kSettle{100};

  // When inotify cannot be had (too many open files, say), the watch watches nothing and
  // error() says why; it never throws for that.
  explicit FileWatch(std::chrono::milliseconds settle = kSettle);
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  // Watches these files instead of those watched so far; they need not exist yet. A path is
  // taken relative to the current directory, its folder with `..` and symbolic links resolved;
  // a file that is a symbolic link is watched both where it is and where it leads. A folder that
  // cannot be watched is named in error(), and the other files are still watched. Call it again
  // after each reload: it also takes up again a folder that went away and has come back. A
  // change already seen stays pending; events still queued are judged against the new files.
  void watch(const std::vector<std::string>& files);

  // Reads the pending events without blocking, each taken to have happened at now. True once a
  // watched file has changed and no event for a watched file has come for the settle time since;
  // then false until the next change. Deleted or renamed away counts as changed (the reload then
  // says the file is missing), and so does an overflow of the kernel's queue, which may have
  // dropped an event of ours.
  bool changed(Clock::time_point now);

  // When changed() will say yes if no other event comes; none while no change is pending.
  std::optional<Clock::time_point> settles_at() const;

  bool watching() const { return !folders_.empty(); }  // at least one folder is being watched
  // Why some or all of the files are not watched, on one line; empty when they all are.
  std::string error() const;

 private:
  struct Folder {
    std::string path;             // absolute, resolved
    std::set<std::string> names;  // of the watched files in it
  };

  bool concerns_watched_file(const inotify_event& event, const char* name);

  int fd_ = -1;  // the inotify instance; -1 when there is none
  std::chrono::milliseconds settle_;
  std::map<int, Folder> folders_;                 // by watch descriptor
  std::string unavailable_;                       // why there is no inotify instance; empty when there is one
  std::vector<std::string> missing_;              // folders that cannot be watched, or went away
  std::optional<Clock::time_point> last_change_;  // when an event for a watched file was last read
};

}  // namespace raycast
