// The sweep's memory figures as a human table and as JSON: bytes per shape of the scene's own
// shapes and of each accelerator, both ways memory_meter.h measures them.
#pragma once

#include <string>
#include <vector>

#include "bench/sweep.h"
#include "core/json_text.h"

namespace raycast {

Json memory_json(const MemoryUse& use, std::size_t shapes);

std::string memory_table(SweepKind kind, const std::vector<SweepPoint>& points);

// Which figure the report should quote, and why; printed under the table and put in the JSON.
extern const char* const kMemoryNote;

}  // namespace raycast
