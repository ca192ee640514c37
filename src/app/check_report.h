// What --check says: the report's lines on stdout and check.json.
#pragma once

#include <string>
#include <vector>

#include "render/frame_check.h"

namespace raycast {

// "1,204 pixels: yours hit nothing where sphere line 12 is hit", one line per kind of
// difference and shape, the shapes with the most first (at most max_shape_lines of them, then
// a line saying how many more check.json names); "everything agrees" when nothing differs.
std::vector<std::string> check_report_lines(const CheckResult& result, std::size_t max_shape_lines = 20);

// check.json's text (src/app/README.md lists its keys).
std::string check_json(const CheckResult& result, const std::string& scene_path, const std::string& dir,
                       const CheckTolerance& tolerance);

// 1204 as "1,204": a count a student reads at a glance.
std::string grouped_count(long long count);

}  // namespace raycast
