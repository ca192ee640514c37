// The one way the programs turn JSON into text: nlohmann-json's ordered_json, so that keys stay
// in the order they were added, dumped on one line. Doubles come out as the shortest text that
// reads back exactly, and NaN and infinities (which JSON lacks) as null.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace raycast {

using Json = nlohmann::ordered_json;

// A scene path need not be UTF-8; its bad bytes become U+FFFD rather than an exception thrown
// halfway through writing results.
inline std::string json_text(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace raycast
