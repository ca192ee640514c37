// A file name as JSON text can carry it. Linux file names are bytes, not necessarily UTF-8, and
// JSON strings are Unicode: replacing the bad bytes (U+FFFD) would lose the name for good.
#pragma once

#include <string>

namespace raycast {

// name with each backslash doubled and each byte that is not part of a well-formed UTF-8
// sequence written as the four characters \xNN (NN its value in lower-case hex); everything else
// as it is. The result is valid UTF-8, and a name that is valid UTF-8 without a backslash is
// unchanged. To recover the bytes, read "\\" as one backslash and "\xNN" as the byte NN.
std::string file_name_text(const std::string& name);

}  // namespace raycast
