#include "core/output_folder.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"

namespace raycast {
namespace fs = std::filesystem;
namespace {

std::string system_reason() { return std::strerror(errno); }

// Temporary folders are named ".DIR.raycast-PID-N" beside DIR: hidden, and telling whose they
// are, so that a later writer removes only those whose process is gone.
std::string temporary_prefix(const fs::path& target) { return "." + target.filename().string() + ".raycast-"; }

bool process_alive(long pid) { return ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

std::vector<fs::path> entries_of(const fs::path& folder) {
  std::vector<fs::path> entries;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    entries.push_back(it->path());
  return entries;
}

bool is_folder(const fs::path& path) {
  std::error_code error;
  return fs::symlink_status(path, error).type() == fs::file_type::directory;
}

bool exists_here(const fs::path& path) {
  std::error_code error;
  return fs::exists(fs::symlink_status(path, error));
}

// Removes a temporary folder that holds no set anyone still needs, losing nothing of the
// user's: its files are raycast's, or hard links to files the output folder holds too; a
// sub-folder carried over from the output folder and not yet swapped in goes back there.
// What cannot go back (the name is taken meanwhile) stays, and so does the folder.
void dispose_of(const fs::path& folder, const fs::path& target) {
  std::error_code error;
  for (const fs::path& entry : entries_of(folder)) {
    const fs::path home = target / entry.filename();
    if (!is_folder(entry))
      fs::remove(entry, error);
    else if (is_folder(target) && !exists_here(home))
      fs::rename(entry, home, error);
  }
  fs::remove(folder, error);  // only if empty
}

// The temporary folders that writers killed before they finished left beside target. The
// set a two-rename swap had taken out of the way (".old") goes back if target is missing.
void remove_stale_temporaries(const fs::path& target) {
  const std::string prefix = temporary_prefix(target);
  for (const fs::path& entry : entries_of(target.parent_path())) {
    const std::string name = entry.filename().string();
    if (name.rfind(prefix, 0) != 0 || !is_folder(entry)) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid <= 0 || process_alive(pid)) continue;  // another writer's, still at work
    std::error_code error;
    const bool is_taken_out_old_set = name.size() > 4 && name.compare(name.size() - 4, 4, ".old") == 0;
    if (is_taken_out_old_set && !exists_here(target)) {
      fs::rename(entry, target, error);
      if (!error) continue;
    }
    dispose_of(entry, target);
  }
}

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// An absolute path without a trailing separator, its symbolic links resolved where it exists
// (swapping a link would replace the link, not the folder it names).
fs::path resolved_target(const std::string& dir) {
  std::error_code error;
  fs::path target = fs::absolute(dir, error).lexically_normal();
  while (target.has_relative_path() && !target.has_filename()) target = target.parent_path();
  if (exists_here(target)) {
    fs::path real = fs::canonical(target, error);
    if (error) throw FileError(dir + ": cannot use it as the output folder: " + error.message());
    target = real;
  }
  return target;
}

bool holds(const fs::path& folder, const fs::path& path) {
  return std::mismatch(folder.begin(), folder.end(), path.begin(), path.end()).first == folder.end();
}

// An old raycast wrote each file through "NAME.XXXXXX" (mkstemp); a kill left such parts.
bool is_partial_file_of(const std::string& entry, const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(), [&](const std::string& name) {
    return entry.size() == name.size() + 7 && entry.compare(0, name.size(), name) == 0 && entry[name.size()] == '.';
  });
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir) : dir_(dir) {
  if (dir.empty()) throw FileError("the output folder has no name");
  const fs::path target = resolved_target(dir);
  std::error_code error;
  const fs::path here = fs::canonical(fs::current_path(error), error);
  if (!error && holds(target, here))
    throw FileError(dir + ": cannot be the output folder: it holds the folder raycast runs in, and a render "
                          "replaces its output folder as a whole; name a folder of its own, such as out");
  if (exists_here(target) && !is_folder(target)) throw FileError(dir + ": exists and is not a folder");
  fs::create_directories(target.parent_path(), error);
  if (error) throw FileError(dir + ": cannot create the output folder: " + error.message());
  target_ = target.string();

  remove_stale_temporaries(target);
  // mkdir (not mkdtemp) so that the folder gets the user's umask like any other new folder.
  static std::atomic<unsigned> serial{0};
  const std::string prefix = (target.parent_path() / temporary_prefix(target)).string() + std::to_string(::getpid());
  for (;;) {
    temp_ = prefix + "-" + std::to_string(serial++);
    if (::mkdir(temp_.c_str(), 0777) == 0) break;
    if (errno != EEXIST) throw FileError(dir + ": cannot create the output folder: " + system_reason());
  }
  struct stat old_folder;
  if (::stat(target_.c_str(), &old_folder) == 0) ::chmod(temp_.c_str(), old_folder.st_mode & 07777);
}

OutputFolder::~OutputFolder() {
  if (!disposed_) dispose_of(temp_, target_);
}

void OutputFolder::write(const std::string& name, const std::string& bytes) {
  const std::string shown = (fs::path(dir_) / name).string();
  const int fd = ::open((fs::path(temp_) / name).c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw FileError(shown + ": cannot write: " + system_reason());
  const int error = write_all_and_sync(fd, bytes);
  if (::close(fd) != 0 && error == 0) throw FileError(shown + ": cannot write: " + system_reason());
  if (error != 0) throw FileError(shown + ": cannot write: " + std::strerror(error));
  names_.push_back(name);
}

void OutputFolder::commit() {
  carry_over_other_entries();
  sync_folder(temp_);  // the new set's names are on the disk before it is published
  swap_in();
  sync_folder(fs::path(target_).parent_path());
  dispose_of(temp_, target_);  // the old set, now
  disposed_ = true;
}

// Files as hard links (the same file, no copy; the old set keeps its link until it is removed),
// folders moved (they cannot be linked; a failure or a kill before the swap moves them back).
void OutputFolder::carry_over_other_entries() {
  for (const fs::path& entry : entries_of(target_)) {
    const std::string name = entry.filename().string();
    if (std::find(names_.begin(), names_.end(), name) != names_.end() || is_partial_file_of(name, names_)) continue;
    const fs::path into = fs::path(temp_) / name;
    const bool moved = is_folder(entry) ? ::rename(entry.c_str(), into.c_str()) == 0
                                        : ::linkat(AT_FDCWD, entry.c_str(), AT_FDCWD, into.c_str(), 0) == 0;
    if (!moved)
      throw FileError((fs::path(dir_) / name).string() +
                      ": cannot carry it over into the new output folder: " + system_reason());
  }
}

void OutputFolder::swap_in() {
  const auto fail = [&](int error) {
    throw FileError(dir_ + ": cannot replace the output folder: " + std::strerror(error));
  };
  if (!exists_here(target_)) {
    if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0) return;
    if (errno == EEXIST) return swap_in();  // another writer made it meanwhile: exchange with that
    if ((errno != EINVAL && errno != ENOSYS) || ::rename(temp_.c_str(), target_.c_str()) != 0) fail(errno);
    return;
  }
  if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS) fail(errno);
  // A file system without the exchange (NFS, say): two renames, with a moment between them in
  // which the folder is missing; a kill in it leaves the old set under ".old", which the next
  // writer puts back.
  const std::string old_set = temp_ + ".old";
  if (::rename(target_.c_str(), old_set.c_str()) != 0) fail(errno);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    ::rename(old_set.c_str(), target_.c_str());
    fail(error);
  }
  temp_ = old_set;
}

}  // namespace raycast
