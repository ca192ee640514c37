// Writing a set of files that belong together (one render's images and render.json) so that
// their folder holds either the whole old set or the whole new one, never a mix, even after a
// full disk or a kill: the new set is written into a fresh hidden folder beside the output
// folder, flushed to the disk, and then the two folders swap places in one atomic step
// (renameat2 RENAME_EXCHANGE). What else the output folder holds (a user's notes, sub-folders)
// is carried over into the new set first: files as hard links, folders moved, so nothing is
// copied and nothing is lost.
#pragma once

#include <string>
#include <vector>

namespace raycast {

class OutputFolder {
 public:
  // Prepares to replace the folder dir (created with its parents if missing): removes the
  // temporary folders that writers killed earlier left beside it, and makes a fresh one.
  // Refuses (FileError) a dir that is not a folder, or that holds the current folder.
  explicit OutputFolder(const std::string& dir);
  // Without commit(), the temporary folder is removed and dir is left exactly as it was.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Writes one file of the new set, flushed to the disk. Throws FileError naming dir/name.
  void write(const std::string& name, const std::string& bytes);

  // Carries over what else dir holds, swaps the new set in and removes the old one. Throws
  // FileError; then dir holds the old set as it was.
  void commit();

  const std::string& dir() const { return dir_; }                  // as the caller named it
  const std::vector<std::string>& names() const { return names_; }  // written, in order

 private:
  void carry_over_other_entries();
  void swap_in();

  std::string dir_;       // the output folder, as named
  std::string target_;    // the output folder, absolute, symbolic links resolved
  std::string temp_;      // the new set until the swap, then the old set until it is removed
  std::vector<std::string> names_;  // files written into temp_
  bool disposed_ = false;           // temp_ is gone (or left, holding what could not go back)
};

}  // namespace raycast
