// The window's `p` writes each set of images into a folder of its own, out/0001/, out/0002/...,
// so that a later press never replaces an earlier one's files.
#pragma once

#include <string>

namespace raycast {

// Makes base/NNNN (and base, if missing) for the first number after every numbered folder base
// holds, and returns its path. The folder is claimed by mkdir, which fails when the name
// exists: two writers (two windows, a window beside --write) never get the same folder, and a
// writer that loses the race takes the next number. Numbers are never reused, even after a
// folder was deleted from the middle. Throws FileError naming base.
std::string claim_numbered_folder(const std::string& base);

}  // namespace raycast
