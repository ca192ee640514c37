#include "viewer/file_watch.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include <limits.h>
#include <sys/inotify.h>
#include <unistd.h>

namespace raycast {

namespace {

namespace fs = std::filesystem;

// What a save can look like in the file's folder: written in place (IN_MODIFY while it is
// written, so that a slow writer keeps postponing the reload, and IN_CLOSE_WRITE at the end);
// a temporary renamed over it (IN_MOVED_TO); deleted and created again (IN_DELETE, IN_CREATE);
// renamed away, as vim does to keep a backup, before the new file is written (IN_MOVED_FROM);
// `touch` or a chmod (IN_ATTRIB), which make and its users take to mean "read it again". What a
// reader does (IN_OPEN, IN_ACCESS, IN_CLOSE_NOWRITE) is left out: the reload itself must not
// count as a change.
constexpr std::uint32_t kSaveEvents =
    IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_ATTRIB;

// Room for at least one event with the longest name; the kernel never splits an event.
constexpr std::size_t kEventBufferBytes = 4096;
static_assert(kEventBufferBytes >= sizeof(inotify_event) + NAME_MAX + 1);

// An absolute path with `..` and the symbolic links of its existing part resolved; only `..`
// when its status cannot be read (a folder without permission on the way).
fs::path resolved(const fs::path& absolute) {
  std::error_code error;
  fs::path result = fs::weakly_canonical(absolute, error);
  return error ? absolute.lexically_normal() : result;
}

std::string reason(int error_number) {
  // ENOSPC is not about disk space here, and its usual text would send the user looking there.
  if (error_number == ENOSPC) return "the limit on inotify watches is reached (sysctl fs.inotify.max_user_watches)";
  return std::strerror(error_number);
}

}  // namespace

FileWatch::FileWatch(std::chrono::milliseconds settle) : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)), settle_(settle) {
  if (fd_ < 0) unavailable_ = "cannot watch files: inotify_init1: " + reason(errno);
}

FileWatch::~FileWatch() {
  if (fd_ >= 0) ::close(fd_);
}

void FileWatch::watch(const std::vector<std::string>& files) {
  missing_.clear();
  if (fd_ < 0) return;

  // The names to look for in each folder: a file where it is, and for a symbolic link, also
  // where it leads, since an edit through the link changes the file at the other end.
  std::map<fs::path, std::set<std::string>> wanted;
  for (const std::string& file : files) {
    std::error_code error;
    const fs::path absolute = fs::absolute(file, error);
    if (error) {
      missing_.push_back("cannot watch '" + file + "': " + error.message());
      continue;
    }
    const fs::path path = resolved(absolute.parent_path()) / absolute.filename();
    const fs::path target = resolved(path);
    wanted[path.parent_path()].insert(path.filename().string());
    wanted[target.parent_path()].insert(target.filename().string());
  }

  // A folder already watched gets its old watch descriptor back, and keeps the events queued for
  // it (a save made while the scene was being read again). Two paths to one folder (a bind
  // mount) get one descriptor too, hence the merge.
  std::map<int, Folder> next;
  for (const auto& [folder, names] : wanted) {
    const int wd = inotify_add_watch(fd_, folder.c_str(), kSaveEvents | IN_ONLYDIR);
    if (wd < 0) {
      missing_.push_back("cannot watch the folder '" + folder.string() + "': " + reason(errno));
      continue;
    }
    Folder& watched = next[wd];
    if (watched.path.empty()) watched.path = folder.string();
    watched.names.insert(names.begin(), names.end());
  }
  // Only now are the folders no longer wanted let go, so that none of the kept ones is removed
  // and added again under a new descriptor in between.
  for (const auto& [wd, folder] : folders_) {
    if (next.count(wd) == 0) inotify_rm_watch(fd_, wd);
  }
  folders_ = std::move(next);
}

bool FileWatch::changed(Clock::time_point now) {
  if (fd_ >= 0) {
    alignas(inotify_event) char buffer[kEventBufferBytes];
    for (;;) {
      const ssize_t got = ::read(fd_, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;  // EAGAIN: nothing more is queued
      for (ssize_t at = 0; at < got;) {
        inotify_event event;
        std::memcpy(&event, buffer + at, sizeof event);
        const char* name = buffer + at + sizeof event;
        at += ssize_t(sizeof event + event.len);
        if (concerns_watched_file(event, name)) last_change_ = now;
      }
    }
  }
  if (!last_change_ || now - *last_change_ < settle_) return false;
  last_change_.reset();
  return true;
}

std::optional<FileWatch::Clock::time_point> FileWatch::settles_at() const {
  if (!last_change_) return std::nullopt;
  return *last_change_ + settle_;
}

std::string FileWatch::error() const {
  std::string text = unavailable_;
  for (const std::string& folder : missing_) text += (text.empty() ? "" : "; ") + folder;
  return text;
}

bool FileWatch::concerns_watched_file(const inotify_event& event, const char* name) {
  if (event.mask & IN_Q_OVERFLOW) return true;
  const auto folder = folders_.find(event.wd);
  if (folder == folders_.end()) return false;  // a folder watch() has let go of
  if (event.mask & IN_IGNORED) {
    // The folder was removed, or its file system unmounted: its files went with it.
    missing_.push_back("stopped watching the folder '" + folder->second.path + "': it is gone");
    folders_.erase(folder);
    return true;
  }
  // Events about the folder itself carry no name.
  return event.len > 0 && folder->second.names.count(std::string(name, strnlen(name, event.len))) > 0;
}

}  // namespace raycast
