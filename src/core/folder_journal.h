// How an output folder goes from one render's set of files to the next in place, the way a
// database switches: the new files wait under temporary names, an intent journal
// (DIR/.raycast-journal) names the renames and the previous set's files, and whoever finds the
// journal (the writer itself, or any later raycast after a kill) carries it out to the end.
// What raycast wrote is known from the set record (DIR/.raycast-set): a file counts as raycast's
// only while it is the very file recorded (inode, size and modification time), so a file the
// user made, replaced or edited is never removed or written over, whatever its name.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace raycast {

constexpr const char* kJournalFileName = ".raycast-journal";
constexpr const char* kSetRecordFileName = ".raycast-set";

struct WrittenFile {
  std::string name;           // in the output folder
  std::uint64_t inode = 0;    // identity of the file raycast wrote
  std::uint64_t size = 0;     // bytes
  std::int64_t mtime_ns = 0;  // its last modification, which a rename keeps
};
using SetRecord = std::vector<WrittenFile>;

// The file open as fd, as a WrittenFile named name.
WrittenFile describe_written(int fd, const std::string& name);

// Whether dir_fd's entry file.name is still the regular file raycast wrote.
bool is_unchanged(int dir_fd, const WrittenFile& file);

std::string set_record_text(const SetRecord& record);
// The folder's set record; empty when there is none or it cannot be read as one.
SetRecord read_set_record(int dir_fd);

struct FolderJournal {
  struct Rename {
    std::string from;  // a temporary name in the folder
    WrittenFile to;    // the file it becomes
  };
  std::vector<Rename> renames;  // in order: render.json, then the set record, last
  SetRecord previous;           // the set being replaced; what the new set lacks is removed
};

std::string journal_text(const FolderJournal& journal);
// Nothing when text is not a whole journal.
std::optional<FolderJournal> parse_journal(const std::string& text);

// Carries out the folder's journal, if it holds one, and removes it. Each step looks at the
// folder first, so it may run again after a kill at any point. Call with the folder's lock
// held. Returns the names it did not write because a file raycast did not write took one
// meanwhile (that file is kept; the new one is dropped). Throws FileError naming shown_dir
// when a journal cannot be read or carried out.
std::vector<std::string> roll_forward(int dir_fd, const std::string& shown_dir);

// fsync of a folder: its entries' creation, renames and removals are on the disk.
void sync_folder(int dir_fd);

}  // namespace raycast
