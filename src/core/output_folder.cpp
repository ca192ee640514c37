#include "core/output_folder.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/folder_lock.h"
#include "core/writer_lease.h"

namespace raycast {
namespace fs = std::filesystem;
namespace {

std::string system_reason() { return std::strerror(errno); }

bool exists_here(const fs::path& path) {
  std::error_code error;
  return fs::exists(fs::symlink_status(path, error));
}

// An absolute path without a trailing separator, its symbolic links resolved where it exists.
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

fs::path canonical_or_empty(const fs::path& path) {
  std::error_code error;
  fs::path real = fs::canonical(path, error);
  return error ? fs::path() : real;
}

bool holds(const fs::path& folder, const fs::path& path) {
  return std::mismatch(folder.begin(), folder.end(), path.begin(), path.end()).first == folder.end();
}

bool is_home(const fs::path& target) {
  if (const char* home = std::getenv("HOME"); home && *home && canonical_or_empty(home) == target) return true;
  // getpwuid_r: getpwuid's static result would race with a writer on another thread.
  passwd entry;
  passwd* user = nullptr;
  std::vector<char> buffer(16384);
  return ::getpwuid_r(::getuid(), &entry, buffer.data(), buffer.size(), &user) == 0 && user && user->pw_dir &&
         canonical_or_empty(user->pw_dir) == target;
}

// Folders a render must not be written into: the images would land among a user's own files.
void refuse_unsuitable(const std::string& dir, const fs::path& target) {
  const std::string hint = "; name a folder of its own, such as out";
  if (target == target.root_path())
    throw FileError(dir + ": cannot be the output folder: it is the root folder" + hint);
  if (is_home(target)) throw FileError(dir + ": cannot be the output folder: it is the home folder" + hint);
  std::error_code error;
  const fs::path here = fs::canonical(fs::current_path(error), error);
  if (!error && holds(target, here))
    throw FileError(dir + ": cannot be the output folder: it is or holds the folder raycast runs in" + hint);
}

bool is_plain_name(const std::string& name) {
  return !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

// Writes bytes to a new file of the folder, flushed to the disk, and describes it as name.
WrittenFile write_new_file(int dir_fd, const std::string& temporary, const std::string& name, const std::string& bytes,
                           const std::string& shown) {
  const int fd = ::openat(dir_fd, temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd < 0) throw FileError(shown + ": cannot write: " + system_reason());
  const int error = write_all_and_sync(fd, bytes);
  if (error != 0) {
    ::close(fd);
    throw FileError(shown + ": cannot write: " + std::strerror(error));
  }
  const WrittenFile file = describe_written(fd, name);
  if (::close(fd) != 0) throw FileError(shown + ": cannot write: " + system_reason());
  return file;
}

// The set's files in the order they go into place: render.json, which tells a reader that a
// render is there, comes last.
std::vector<FolderJournal::Rename> in_rename_order(std::vector<FolderJournal::Rename> files) {
  std::stable_partition(files.begin(), files.end(),
                        [](const FolderJournal::Rename& file) { return file.to.name != "render.json"; });
  return files;
}

SetRecord final_files(const std::vector<FolderJournal::Rename>& files) {
  SetRecord record;
  for (const FolderJournal::Rename& file : files) record.push_back(file.to);
  return record;
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, bool folder_is_new) : dir_(dir) {
  open_folder(folder_is_new, /*refuse_unsuitable_folders=*/true);
}

OutputFolder::OutputFolder(const std::string& dir, const SetScope& scope) : dir_(dir), only_prefix_(scope.only_prefix) {
  open_folder(/*folder_is_new=*/false, /*refuse_unsuitable_folders=*/false);
}

void OutputFolder::open_folder(bool folder_is_new, bool refuse_unsuitable_folders) {
  const std::string& dir = dir_;
  if (dir.empty()) throw FileError("the output folder has no name");
  const fs::path target = resolved_target(dir);
  if (refuse_unsuitable_folders) refuse_unsuitable(dir, target);
  if (exists_here(target) && !fs::is_directory(target)) throw FileError(dir + ": exists and is not a folder");
  std::error_code error;
  fs::create_directories(target.parent_path(), error);
  if (error) throw FileError(dir + ": cannot create the output folder: " + error.message());
  // mkdir, so that a folder made here gets the user's umask like any other new folder.
  if (::mkdir(target.c_str(), 0777) == 0)
    remove_when_abandoned_ = true;
  else if (errno != EEXIST)
    throw FileError(dir + ": cannot create the output folder: " + system_reason());
  remove_when_abandoned_ = remove_when_abandoned_ || folder_is_new;
  target_ = target.string();

  dir_fd_ = ::open(target_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd_ < 0) throw FileError(dir + ": cannot open the output folder: " + system_reason());
  try {
    const FolderLock lock(dir_fd_, dir_);
    roll_forward(dir_fd_, dir_);  // a killed writer's switch; what it could not write is its loss
    remove_abandoned_temporaries(dir_fd_);
    lease_ = std::make_unique<WriterLease>(dir_fd_, dir_);
  } catch (...) {
    ::close(dir_fd_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  lease_.reset();  // its temporary files go (unless a journal names them)
  if (!committed_ && remove_when_abandoned_) remove_if_still_empty();
  ::close(dir_fd_);
}

void OutputFolder::write(const std::string& name, const std::string& bytes) {
  const std::string shown = (fs::path(dir_) / name).string();
  if (!is_plain_name(name)) throw FileError(shown + ": cannot write: not a plain file name");
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    throw FileError(shown + ": cannot write: written twice in one set");
  const std::string temporary = lease_->temporary_name(name);
  written_.push_back({temporary, write_new_file(dir_fd_, temporary, name, bytes, shown)});
  names_.push_back(name);
}

void OutputFolder::commit() {
  sync_folder(dir_fd_);  // the temporary files' names are on the disk before a journal names them
  const FolderLock lock(dir_fd_, dir_);
  roll_forward(dir_fd_, dir_);  // another writer's, killed since this one began
  const SetRecord previous = read_set_record(dir_fd_);
  for (const WrittenFile& file : final_files(written_)) {
    const auto old = std::find_if(previous.begin(), previous.end(),
                                  [&](const WrittenFile& recorded) { return recorded.name == file.name; });
    struct stat status;
    const bool taken = ::fstatat(dir_fd_, file.name.c_str(), &status, AT_SYMLINK_NOFOLLOW) == 0;
    if (taken && (old == previous.end() || !is_unchanged(dir_fd_, *old)))
      throw FileError((fs::path(dir_) / file.name).string() +
                      ": is not a file raycast wrote there (or it was changed since), so a render does not replace "
                      "it; move it away, or write into another folder");
  }

  // A set of only some names keeps the previous set's other files, still recorded as raycast's.
  SetRecord replaced, others;
  for (const WrittenFile& file : previous) {
    if (file.name.rfind(only_prefix_, 0) == 0)
      replaced.push_back(file);
    else if (is_unchanged(dir_fd_, file))
      others.push_back(file);
  }
  SetRecord record = final_files(written_);
  record.insert(record.end(), others.begin(), others.end());

  FolderJournal journal;
  journal.renames = in_rename_order(written_);
  const std::string record_shown = dir_ + "/" + kSetRecordFileName;
  const std::string record_temporary = lease_->temporary_name(".set");
  journal.renames.push_back({record_temporary, write_new_file(dir_fd_, record_temporary, kSetRecordFileName,
                                                              set_record_text(record), record_shown)});
  journal.previous = replaced;

  const std::string journal_temporary = lease_->temporary_name(".journal");
  write_new_file(dir_fd_, journal_temporary, kJournalFileName, journal_text(journal), dir_ + "/" + kJournalFileName);
  if (::renameat(dir_fd_, journal_temporary.c_str(), dir_fd_, kJournalFileName) != 0)
    throw FileError(dir_ + "/" + kJournalFileName + ": cannot write: " + system_reason());
  lease_->keep_temporaries();  // from here on the journal needs them, whoever carries it out
  sync_folder(dir_fd_);

  const std::vector<std::string> kept = roll_forward(dir_fd_, dir_);
  committed_ = true;
  if (!kept.empty())
    throw FileError((fs::path(dir_) / kept.front()).string() +
                    ": a file raycast did not write appeared there while the render was written; it is kept, and "
                    "the render's " +
                    kept.front() + " is not written");
}

// A folder made for this set, and left holding nothing of anyone's but the lock.
void OutputFolder::remove_if_still_empty() {
  try {
    FolderLock lock(dir_fd_, dir_);
    const int fd = ::dup(dir_fd_);
    DIR* folder = fd >= 0 ? ::fdopendir(fd) : nullptr;
    if (!folder) {
      if (fd >= 0) ::close(fd);
      return;
    }
    bool only_the_lock = true;
    while (const dirent* entry = ::readdir(folder)) {
      const std::string name = entry->d_name;
      if (name != "." && name != ".." && name != kLockFileName) only_the_lock = false;
    }
    ::closedir(folder);
    if (!only_the_lock) return;
    lock.remove_lock_file();
    ::rmdir(target_.c_str());  // only if still empty
  } catch (const FileError&) {
    // Leaving a new empty folder behind is a small untidiness, never a loss.
  }
}

}  // namespace raycast
