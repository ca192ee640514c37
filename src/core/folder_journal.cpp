#include "core/folder_journal.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"

namespace raycast {
namespace {

constexpr const char* kJournalHeader = "raycast-journal 1";
constexpr const char* kSetRecordHeader = "raycast-set 1";

std::int64_t mtime_ns_of(const struct stat& status) {
  return std::int64_t(status.st_mtim.tv_sec) * 1000000000 + status.st_mtim.tv_nsec;
}

// The whole of a small file of the folder, or nothing when it is missing or unreadable.
std::optional<std::string> read_entry(int dir_fd, const char* name) {
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return std::nullopt;
  std::string text;
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR))
    if (n > 0) text.append(buffer, std::size_t(n));
  ::close(fd);
  if (n < 0) return std::nullopt;
  return text;
}

bool exists(int dir_fd, const std::string& name) {
  struct stat status;
  return ::fstatat(dir_fd, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) == 0;
}

std::string file_fields(const WrittenFile& file) {
  return file.name + " " + std::to_string(file.inode) + " " + std::to_string(file.size) + " " +
         std::to_string(file.mtime_ns);
}

bool read_file_fields(std::istringstream& line, WrittenFile& file) {
  return bool(line >> file.name >> file.inode >> file.size >> file.mtime_ns);
}

const WrittenFile* find_named(const SetRecord& record, const std::string& name) {
  const auto found =
      std::find_if(record.begin(), record.end(), [&](const WrittenFile& file) { return file.name == name; });
  return found == record.end() ? nullptr : &*found;
}

// Moves one new file into place. Written over only what is raycast's: the previous set's file
// as recorded, or the set record itself.
bool move_into_place(int dir_fd, const FolderJournal::Rename& rename, const SetRecord& previous) {
  const char* from = rename.from.c_str();
  const char* to = rename.to.name.c_str();
  if (!exists(dir_fd, rename.from)) return true;  // moved before a kill
  if (!exists(dir_fd, rename.to.name)) {
    if (::renameat2(dir_fd, from, dir_fd, to, RENAME_NOREPLACE) == 0) return true;
    if (errno != EINVAL && errno != ENOSYS && errno != EEXIST) return false;
    if (errno != EEXIST) return ::renameat(dir_fd, from, dir_fd, to) == 0;
  }
  const WrittenFile* old = find_named(previous, rename.to.name);
  const bool ours = rename.to.name == kSetRecordFileName || (old && is_unchanged(dir_fd, *old));
  if (ours) return ::renameat(dir_fd, from, dir_fd, to) == 0;
  ::unlinkat(dir_fd, from, 0);
  return false;
}

}  // namespace

WrittenFile describe_written(int fd, const std::string& name) {
  struct stat status;
  if (::fstat(fd, &status) != 0) throw FileError(name + ": cannot read its status: " + std::strerror(errno));
  return {name, std::uint64_t(status.st_ino), std::uint64_t(status.st_size), mtime_ns_of(status)};
}

bool is_unchanged(int dir_fd, const WrittenFile& file) {
  struct stat status;
  return ::fstatat(dir_fd, file.name.c_str(), &status, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(status.st_mode) &&
         std::uint64_t(status.st_ino) == file.inode && std::uint64_t(status.st_size) == file.size &&
         mtime_ns_of(status) == file.mtime_ns;
}

std::string set_record_text(const SetRecord& record) {
  std::string text = std::string(kSetRecordHeader) + "\n";
  for (const WrittenFile& file : record) text += file_fields(file) + "\n";
  return text;
}

SetRecord read_set_record(int dir_fd) {
  const std::optional<std::string> text = read_entry(dir_fd, kSetRecordFileName);
  if (!text) return {};
  std::istringstream lines(*text);
  std::string line;
  if (!std::getline(lines, line) || line != kSetRecordHeader) return {};
  SetRecord record;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    WrittenFile file;
    if (!read_file_fields(fields, file)) return {};
    record.push_back(file);
  }
  return record;
}

std::string journal_text(const FolderJournal& journal) {
  std::string text = std::string(kJournalHeader) + "\n";
  for (const FolderJournal::Rename& rename : journal.renames)
    text += "rename " + rename.from + " " + file_fields(rename.to) + "\n";
  for (const WrittenFile& file : journal.previous) text += "previous " + file_fields(file) + "\n";
  return text + "end\n";
}

std::optional<FolderJournal> parse_journal(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != kJournalHeader) return std::nullopt;
  FolderJournal journal;
  while (std::getline(lines, line)) {
    if (line == "end") return journal;
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "rename") {
      FolderJournal::Rename rename;
      if (!(fields >> rename.from) || !read_file_fields(fields, rename.to)) return std::nullopt;
      journal.renames.push_back(rename);
    } else if (kind == "previous") {
      WrittenFile file;
      if (!read_file_fields(fields, file)) return std::nullopt;
      journal.previous.push_back(file);
    } else {
      return std::nullopt;
    }
  }
  return std::nullopt;  // no "end": not a whole journal
}

std::vector<std::string> roll_forward(int dir_fd, const std::string& shown_dir) {
  const std::optional<std::string> text = read_entry(dir_fd, kJournalFileName);
  if (!text) return {};
  const std::optional<FolderJournal> journal = parse_journal(*text);
  if (!journal)
    throw FileError(shown_dir + "/" + kJournalFileName +
                    ": is not a journal this raycast can read, so the folder's last write cannot be finished");
  std::vector<std::string> kept;
  for (const FolderJournal::Rename& rename : journal->renames) {
    if (move_into_place(dir_fd, rename, journal->previous)) continue;
    if (exists(dir_fd, rename.from))
      throw FileError(shown_dir + "/" + rename.to.name + ": cannot write: " + std::strerror(errno));
    kept.push_back(rename.to.name);
  }
  // The previous set's files that the new set lacks, so that the folder never holds a mix.
  for (const WrittenFile& old : journal->previous) {
    const bool replaced = std::any_of(journal->renames.begin(), journal->renames.end(),
                                      [&](const FolderJournal::Rename& rename) { return rename.to.name == old.name; });
    if (!replaced && is_unchanged(dir_fd, old)) ::unlinkat(dir_fd, old.name.c_str(), 0);
  }
  sync_folder(dir_fd);
  ::unlinkat(dir_fd, kJournalFileName, 0);
  sync_folder(dir_fd);
  return kept;
}

void sync_folder(int dir_fd) { ::fsync(dir_fd); }

}  // namespace raycast
