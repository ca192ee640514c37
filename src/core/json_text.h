// The one way the programs turn JSON into text: nlohmann-json's ordered_json, so that keys stay
// in the order they were added, dumped on one line. Doubles come out as the shortest text that
// reads back exactly, and NaN and infinities (which JSON lacks) as null.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace raycast {

using Json = nlohmann::ordered_json;

// File names go in through file_name_text (core/file_name_text.h), which keeps every byte; any
// other text that is not UTF-8 gets U+FFFD for its bad bytes rather than an exception thrown
// halfway through writing results.
inline std::string json_text(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace raycast
