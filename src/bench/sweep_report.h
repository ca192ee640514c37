// A sweep's results as the human table raycast_bench prints and as JSON.
#pragma once

#include <string>
#include <vector>

#include "bench/crossover.h"
#include "bench/sweep.h"
#include "core/json_text.h"

namespace raycast {

// One row per N: ms per frame of each kind, build ms of each kind, the KdBVH's shape, the hit
// fraction and which rays were validated.
std::string sweep_table_header(SweepKind kind, const SweepSettings& settings);
std::string sweep_table_row(const SweepPoint& point);
std::string crossover_line(SweepKind kind, const Crossover& crossover);

Json sweep_settings_json(const SweepSettings& settings, std::size_t max_n, int points_per_decade);
// crossovers: linear vs kdbvh first (the key "crossover", the course's question), then the
// others (keys "crossover_" + the tree's name).
Json sweep_json(SweepKind kind, const std::vector<SweepPoint>& points, const std::vector<Crossover>& crossovers,
                std::uint64_t seed);

}  // namespace raycast
