// Writing a set of files that belong together (one render's images and render.json) into a
// folder in place, so that the folder holds the whole old set or the whole new one, never a
// mix, whatever happens: a full disk, a kill at any moment, several writers at once. The folder
// itself is never replaced, moved or re-made (it keeps its inode, owner, mode, extended
// attributes and mount), and a file raycast did not write is never moved, linked, written over
// or removed, whatever its name. The switch (folder_journal.h): every file goes to a temporary
// name in the folder (writer_lease.h) and is flushed to the disk; then, under the folder's lock
// (folder_lock.h), an intent journal names the renames and the previous set's files; the files
// are renamed into place, render.json last; the previous set's files that the new one lacks are
// removed; the journal is removed. A kill anywhere in it is rolled forward by the next raycast
// that writes the folder.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/folder_journal.h"

namespace raycast {

class WriterLease;

// The files of a folder a set replaces: only those whose names begin with only_prefix.
struct SetScope {
  std::string only_prefix;
};

class OutputFolder {
 public:
  // Opens the folder dir for a new set (creating it, with its parents, if missing), finishes a
  // killed writer's switch and removes the temporary files killed writers left. A folder that
  // is new (created here, or claimed by the caller: folder_is_new) is removed again if no set is
  // committed into it. Refuses (FileError) a dir that is not a folder, the root folder, the
  // home folder and a folder that is or holds the current folder.
  explicit OutputFolder(const std::string& dir, bool folder_is_new = false);
  // A set that replaces only the folder's files whose names begin with scope.only_prefix (the
  // previous set's others stay, and stay raycast's), for files added beside a user's own, as
  // --check adds check-*.png and check.json to the folder of images it checks. As it can only
  // add or replace files of those names, any folder may take it (none is refused as unsuitable).
  OutputFolder(const std::string& dir, const SetScope& scope);
  // Without commit(), removes its temporary files: dir is left as it was.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes one file of the new set under a temporary name, flushed to the disk. name is a plain
  // file name (letters, digits, '.', '_', '-', not starting with '.'), once per set. Throws
  // FileError naming dir/name.
  void write(const std::string& name, const std::string& bytes);

  // Puts the new set in place of the old. Throws FileError naming the file, and then dir holds
  // the old set; when a file raycast did not write holds one of the set's names, nothing is
  // written and the error names it.
  void commit();

  const std::string& dir() const { return dir_; }                   // as the caller named it
  const std::vector<std::string>& names() const { return names_; }  // written, in order

 private:
  void remove_if_still_empty();

  void open_folder(bool folder_is_new, bool refuse_unsuitable_folders);

  std::string dir_;                     // the output folder, as named
  std::string only_prefix_;             // the set replaces only files named so; "" for all
  std::string target_;                  // the output folder, absolute, symbolic links resolved
  int dir_fd_ = -1;                     // the output folder, open: every file operation is relative to it
  bool remove_when_abandoned_ = false;  // the folder is new: without a commit it goes again
  bool committed_ = false;
  std::unique_ptr<WriterLease> lease_;          // the temporary files' claim
  std::vector<FolderJournal::Rename> written_;  // the new set: temporary name, final file
  std::vector<std::string> names_;              // written, in order
};

}  // namespace raycast
