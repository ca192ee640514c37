#include "app/check_report.h"

#include <cstdio>

#include "core/file_name_text.h"
#include "core/json_text.h"

namespace raycast {
namespace {

std::string pixels(long long count) { return grouped_count(count) + (count == 1 ? " pixel: " : " pixels: "); }

std::string amount(double value, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g%s", value, unit);
  return text;
}

void add_shape_lines(const CheckResult& result, const ShapeDifferences& shape, std::vector<std::string>& lines) {
  if (shape.missed > 0) lines.push_back(pixels(shape.missed) + "yours hit nothing where " + shape.name + " is hit");
  if (shape.depth > 0)
    lines.push_back(pixels(shape.depth) + "depth off by up to " +
                    amount(shape.depth_off_max, result.depth_in_grey ? " grey levels" : "") + " on " + shape.name);
  if (shape.normal > 0)
    lines.push_back(pixels(shape.normal) + "normal off by up to " + amount(shape.normal_off_max, " degrees") + " on " +
                    shape.name);
}

Json json_or_null(bool known, const Json& value) { return known ? value : Json(nullptr); }

}  // namespace

std::string grouped_count(long long count) {
  std::string digits = std::to_string(count < 0 ? -count : count);
  for (std::size_t at = digits.size(); at > 3; at -= 3) digits.insert(at - 3, ",");
  return (count < 0 ? "-" : "") + digits;
}

std::vector<std::string> check_report_lines(const CheckResult& result, std::size_t max_shape_lines) {
  std::vector<std::string> lines;
  if (result.agrees()) {
    lines.push_back("everything agrees: " + grouped_count(static_cast<long long>(result.width) * result.height) +
                    " pixels");
    return lines;
  }
  for (std::size_t i = 0; i < result.shapes.size() && i < max_shape_lines; ++i)
    add_shape_lines(result, result.shapes[i], lines);
  if (result.shapes.size() > max_shape_lines)
    lines.push_back("... and " + grouped_count(static_cast<long long>(result.shapes.size() - max_shape_lines)) +
                    " more shapes with differences (check.json lists them all)");
  if (result.extra > 0) lines.push_back(pixels(result.extra) + "yours hit something where this program hits nothing");
  return lines;
}

std::string check_json(const CheckResult& result, const std::string& scene_path, const std::string& dir,
                       const CheckTolerance& tolerance) {
  const bool depth = result.depth_image.size() > 0, normal = result.normal_image.size() > 0;
  Json json;
  json["scene"] = file_name_text(scene_path);
  json["dir"] = file_name_text(dir);
  json["width"] = result.width;
  json["height"] = result.height;
  json["compared"] = result.compared;
  json["agrees"] = result.agrees();
  json["missed_pixels"] = result.missed;
  json["extra_pixels"] = result.extra;
  json["depth_pixels"] = json_or_null(depth, result.depth);
  json["depth_off_max"] = json_or_null(depth, result.depth_off_max);
  json["depth_unit"] = json_or_null(depth, result.depth_in_grey ? "grey levels" : "t");
  json["depth_tolerance"] =
      json_or_null(depth, result.depth_in_grey ? double(tolerance.depth_grey_levels) : tolerance.depth_relative);
  json["normal_pixels"] = json_or_null(normal, result.normal);
  json["normal_off_max_degrees"] = json_or_null(normal, result.normal_off_max);
  json["normal_tolerance_degrees"] =
      json_or_null(normal, result.normal_in_png ? tolerance.normal_png_degrees : tolerance.normal_degrees);
  json["shapes"] = Json::array();
  for (const ShapeDifferences& shape : result.shapes) {
    Json entry;
    entry["name"] = shape.name;
    entry["command"] = json_or_null(shape.line > 0, shape.command);
    entry["line"] = json_or_null(shape.line > 0, shape.line);
    entry["first_shape"] = shape.first_shape;
    entry["missed_pixels"] = shape.missed;
    entry["depth_pixels"] = shape.depth;
    entry["depth_off_max"] = shape.depth_off_max;
    entry["normal_pixels"] = shape.normal;
    entry["normal_off_max_degrees"] = shape.normal_off_max;
    json["shapes"].push_back(entry);
  }
  return json_text(json);
}

}  // namespace raycast
