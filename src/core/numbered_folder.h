// The window's `p` writes each set of images into a folder of its own, out/0001/, out/0002/...,
// so that a later press never replaces an earlier one's files.
#pragma once

#include <string>

namespace raycast {

// base/NNNN for the first number after every numbered folder base already holds (0001 when it
// holds none, or does not exist): numbers are never reused, even after a folder was deleted
// from the middle, and a raycast started later goes on where the last one stopped.
std::string next_numbered_folder(const std::string& base);

}  // namespace raycast
