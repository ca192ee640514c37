// A sweep's results as the human table raycast_bench prints and as JSON.
#pragma once

#include <string>
#include <vector>

#include "bench/crossover.h"
#include "bench/sweep.h"
#include "core/json_text.h"

namespace raycast {

std::string sweep_table_header(SweepKind kind, const SweepSettings& settings);
std::string sweep_table_row(const SweepPoint& point);
std::string crossover_line(SweepKind kind, const Crossover& crossover);

Json sweep_settings_json(const SweepSettings& settings, std::size_t max_n, int points_per_decade);
Json sweep_json(SweepKind kind, const std::vector<SweepPoint>& points, const Crossover& crossover, std::uint64_t seed);

}  // namespace raycast
