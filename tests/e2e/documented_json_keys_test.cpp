// The JSON key lists of the docs against the programs' real output. Each list is the `| key |`
// table under a named heading of src/app/README.md or src/bench/README.md; the truth is what
// raycast and raycast_bench write on a small scene. A key documented but not written, written but
// not documented, or out of order fails, and so does a heading or table the reader cannot find.
// Nested objects are named by their path from the top ("sweeps[].points[]": each element of the
// sweeps' points), and every object of the output must have a table of its own.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "accel/accel_kinds.h"

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `binary arguments` with no standard input; it must exit with 0. Returns its stdout.
std::string run_ok(const std::string& binary, const std::string& arguments, const fs::path& scratch) {
  const fs::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  const std::string command =
      "'" + binary + "' " + arguments + " >'" + out_file.string() + "' 2>'" + err_file.string() + "' </dev/null";
  const int raw = std::system(command.c_str());
  INFO(command << "\nstderr: " << read_file(err_file));
  REQUIRE(WIFEXITED(raw));
  REQUIRE(WEXITSTATUS(raw) == 0);
  return read_file(out_file);
}

// Runs `binary arguments` as run_ok does, but accepts the exit status expected instead of 0.
void run_expecting(int expected, const std::string& binary, const std::string& arguments, const fs::path& scratch) {
  const fs::path err_file = scratch / "stderr.txt";
  const std::string command = "'" + binary + "' " + arguments + " >/dev/null 2>'" + err_file.string() + "' </dev/null";
  const int raw = std::system(command.c_str());
  INFO(command << "\nstderr: " << read_file(err_file));
  REQUIRE(WIFEXITED(raw));
  REQUIRE(WEXITSTATUS(raw) == expected);
}

// A scratch folder with a small scene: spheres, a box and a mesh, placed off the pixel grid, so
// that no ray runs exactly along an edge where Embree's float and our double may part.
fs::path scratch_with_scene(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("raycast_documented_keys_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "small.scn") << "screen 24 18\ncamera 0.05 0.03 6.1 0.5 x 3\nbrdf 0.7 0.5 0.3 0 0 0 1\n"
                                      "sphere -1.07 0.02 0.1 0.93\nsphere 1.11 -0.04 -0.2 1.02\n"
                                      "box -3.1 -2.9 -2.03 6.3 5.7 0.47\nmesh " RAYCAST_TEST_DATA_DIR
                                      "/cube.ply 0.13 1.37 0.21 0.53 z 17\n";
  return dir;
}

// ---- the docs ----

// The cells of a table row, trimmed; "\|" inside a cell is a character, not a border.
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      const std::size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

struct KeyTable {
  std::vector<std::vector<std::string>> rows;  // each row's cells, the key unquoted
  std::string error;                           // why the docs hold no such table; empty if they do
};

// The first table after the line `heading` (exactly, once in the text, with no other heading
// between them), whose first column is `key` and whose every first cell is one `name`.
KeyTable read_key_table(const std::string& text, const std::string& heading) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  KeyTable table;
  const auto at = std::find(lines.begin(), lines.end(), heading);
  if (at == lines.end()) return {{}, "no heading '" + heading + "'"};
  if (std::find(at + 1, lines.end(), heading) != lines.end()) return {{}, "the heading '" + heading + "' twice"};
  auto line = at + 1;
  while (line != lines.end() && (line->empty() || (*line)[0] != '|')) {
    if (!line->empty() && (*line)[0] == '#') return {{}, "no table under '" + heading + "' before '" + *line + "'"};
    ++line;
  }
  if (line == lines.end()) return {{}, "no table under '" + heading + "'"};
  if (cells_of(*line).empty() || cells_of(*line)[0] != "key") return {{}, "'" + heading + "': not a | key | table"};
  if (line + 1 == lines.end() || line[1].rfind("|---", 0) != 0) return {{}, "'" + heading + "': no |---| line"};
  for (line += 2; line != lines.end() && !line->empty() && (*line)[0] == '|'; ++line) {
    std::vector<std::string> cells = cells_of(*line);
    const std::string& key = cells[0];
    if (key.size() < 3 || key.front() != '`' || key.back() != '`' || key.find('`', 1) != key.size() - 1)
      return {{}, "'" + heading + "': a row whose first cell is not one `key`: " + *line};
    cells[0] = key.substr(1, key.size() - 2);
    table.rows.push_back(cells);
  }
  if (table.rows.empty()) return {{}, "'" + heading + "': a table without rows"};
  return table;
}

KeyTable key_table_of(const std::string& doc, const std::string& heading) {
  const std::string text = read_file(fs::path(RAYCAST_SOURCE_DIR) / doc);
  REQUIRE_FALSE(text.empty());
  KeyTable table = read_key_table(text, heading);
  INFO(doc << ": " << table.error);
  REQUIRE(table.error.empty());
  return table;
}

std::vector<std::string> first_column(const KeyTable& table) {
  std::vector<std::string> keys;
  for (const std::vector<std::string>& row : table.rows) keys.push_back(row[0]);
  return keys;
}

// ---- the output ----

// The keys of every object in value, by the object's path: "" for the top, "a.b" for the
// object under a's key b, "a[]" for the elements of the array a (their keys merged, in the order
// first seen). A null, a number, a string and an array of them hold no keys.
void collect_objects(const ordered_json& value, const std::string& path,
                     std::map<std::string, std::vector<std::string>>& objects) {
  if (value.is_object()) {
    std::vector<std::string>& keys = objects[path];
    for (const auto& item : value.items()) {
      if (std::find(keys.begin(), keys.end(), item.key()) == keys.end()) keys.push_back(item.key());
      collect_objects(item.value(), path.empty() ? item.key() : path + "." + item.key(), objects);
    }
  } else if (value.is_array()) {
    for (const ordered_json& element : value) collect_objects(element, path + "[]", objects);
  }
}

std::map<std::string, std::vector<std::string>> objects_of(const std::string& json_text) {
  std::map<std::string, std::vector<std::string>> objects;
  collect_objects(ordered_json::parse(json_text), "", objects);
  return objects;
}

std::vector<std::string> missing_from(const std::vector<std::string>& these, const std::vector<std::string>& from) {
  std::vector<std::string> missing;
  for (const std::string& key : these)
    if (std::find(from.begin(), from.end(), key) == from.end()) missing.push_back(key);
  return missing;
}

// The documented keys against the written ones: neither side has one the other lacks, and the
// order is the same.
void check_keys(const std::string& what, const std::vector<std::string>& documented,
                const std::vector<std::string>& written) {
  INFO(what);
  CHECK(missing_from(documented, written) == std::vector<std::string>{});  // documented, not written
  CHECK(missing_from(written, documented) == std::vector<std::string>{});  // written, not documented
  CHECK(documented == written);
}

// A flat object (no nested objects) against the table under heading.
void check_flat_object(const std::string& json_text, const std::string& doc, const std::string& heading) {
  const std::map<std::string, std::vector<std::string>> objects = objects_of(json_text);
  REQUIRE(objects.size() == 1);
  check_keys(doc + " " + heading, first_column(key_table_of(doc, heading)), objects.at(""));
}

// `--time --json`'s table: a key with NAME in it is written once per accelerator of the table,
// in table order, for those that its second cell names: "each", or "each but `a`, `b`".
std::vector<std::string> timing_keys(const KeyTable& table) {
  std::vector<std::string> fixed, per_accel;
  for (const std::vector<std::string>& row : table.rows) {
    INFO("row " << row[0]);
    REQUIRE(row.size() >= 3);
    const bool named = row[0].find("NAME") != std::string::npos;
    CHECK((named ? row[1].rfind("each", 0) == 0 : row[1].empty()));
    if (!named) REQUIRE(per_accel.empty());  // the fixed keys come first, as they are written
    (named ? per_accel : fixed).push_back(row[0]);
  }
  std::vector<std::string> keys = fixed;
  for (const raycast::AccelInfo& info : raycast::accel_table())
    for (const std::vector<std::string>& row : table.rows) {
      const std::size_t name = row[0].find("NAME");
      if (name == std::string::npos || row[1].find("`" + std::string(info.name) + "`") != std::string::npos) continue;
      keys.push_back(row[0].substr(0, name) + info.name + row[0].substr(name + 4));
    }
  return keys;
}

}  // namespace

TEST_CASE("Documented JSON keys: the reader of the docs refuses what is not a key table", "[e2e][json][docs]") {
  const std::string heading = "### `x.json`";
  const std::string table = "| key | meaning |\n|---|---|\n| `a` | one |\n| `b\\|c` | two |\n";
  const KeyTable read = read_key_table("# A\n\n" + heading + "\n\ntext\n\n" + table, heading);
  REQUIRE(read.error.empty());
  CHECK(first_column(read) == std::vector<std::string>{"a", "b|c"});
  const auto refused = [&](const std::string& text) { return !read_key_table(text, heading).error.empty(); };
  CHECK(refused("### `y.json`\n\n" + table));                                      // no such heading
  CHECK(refused(heading + "\n\n" + table + heading + "\n"));                       // the heading twice
  CHECK(refused(heading + "\n\n### next\n\n" + table));                            // the table under another heading
  CHECK(refused(heading + "\n\ntext\n"));                                          // no table at all
  CHECK(refused(heading + "\n\n| name | meaning |\n|---|---|\n| `a` | one |\n"));  // not a key column
  CHECK(refused(heading + "\n\n| key | meaning |\n| `a` | one |\n"));              // no |---| line
  CHECK(refused(heading + "\n\n| key | meaning |\n|---|---|\n| a | one |\n"));     // a key not in backquotes
  CHECK(refused(heading + "\n\n| key | meaning |\n|---|---|\n"));                  // no rows
}

TEST_CASE("Documented JSON keys: render.json lists every key raycast --write writes, the cost pass's too",
          "[e2e][json][docs]") {
  const fs::path dir = scratch_with_scene("render");
  run_ok(RAYCAST_BINARY, "'" + (dir / "small.scn").string() + "' --quiet --write '" + (dir / "out").string() + "'",
         dir);
  check_flat_object(read_file(dir / "out" / "render.json"), "src/app/README.md", "### `render.json`");
  fs::remove_all(dir);
}

TEST_CASE("Documented JSON keys: window.json lists every key raycast --headless writes", "[e2e][json][docs]") {
  const fs::path dir = scratch_with_scene("window");
  run_ok(RAYCAST_BINARY,
         "'" + (dir / "small.scn").string() + "' --headless --quiet --write '" + (dir / "out").string() + "'", dir);
  check_flat_object(read_file(dir / "out" / "window.json"), "src/app/README.md", "### `--headless` and `window.json`");
  fs::remove_all(dir);
}

TEST_CASE("Documented JSON keys: check.json lists every key raycast --check writes, its shapes' too",
          "[e2e][json][docs][check]") {
  // The student's images: the scene with its first sphere moved, so that shapes[] is not empty.
  const fs::path dir = scratch_with_scene("check");
  std::string moved = read_file(dir / "small.scn");
  moved.replace(moved.find("sphere -1.07"), 12, "sphere -0.57");
  std::ofstream(dir / "moved.scn") << moved;
  run_ok(RAYCAST_BINARY, "'" + (dir / "moved.scn").string() + "' --quiet --write '" + (dir / "mine").string() + "'",
         dir);
  run_expecting(1, RAYCAST_BINARY,
                "'" + (dir / "small.scn").string() + "' --quiet --check '" + (dir / "mine").string() + "'", dir);
  std::map<std::string, std::vector<std::string>> objects = objects_of(read_file(dir / "mine" / "check.json"));
  REQUIRE(objects.count("shapes[]") == 1);
  check_keys("check.json", first_column(key_table_of("src/app/README.md", "### `check.json`")), objects.at(""));
  check_keys("check.json shapes[]", first_column(key_table_of("src/app/README.md", "### `check.json`: `shapes[]`")),
             objects.at("shapes[]"));
  CHECK(objects.size() == 2);  // no object without a table
  fs::remove_all(dir);
}

TEST_CASE("Documented JSON keys: inspect.json lists every key --inspect writes, its ray's, steps' and hit's too",
          "[e2e][json][docs][inspect]") {
  // A step's keys depend on its kind: each kind has a table of its own. A KdBVH box step the ray
  // enters carries the bound Eigen queued it with, and only such a step: the one key that may be
  // absent, which the KdBVH's walk must then write somewhere.
  const std::string doc = "src/app/README.md";
  const std::vector<std::string> top = first_column(key_table_of(doc, "### `inspect.json`"));
  const std::vector<std::string> ray = first_column(key_table_of(doc, "### `inspect.json`: `ray`"));
  const std::vector<std::string> box = first_column(key_table_of(doc, "### `inspect.json`: box steps of `steps[]`"));
  const std::vector<std::string> shape =
      first_column(key_table_of(doc, "### `inspect.json`: shape steps of `steps[]`"));
  const std::vector<std::string> hit = first_column(key_table_of(doc, "### `inspect.json`: `hit`"));
  const fs::path dir = scratch_with_scene("inspect");
  for (const raycast::AccelInfo& info : raycast::accel_table()) {
    INFO(info.name);
    const fs::path out = dir / info.name;
    // Pixel 9,9 is on the first sphere.
    run_ok(RAYCAST_BINARY,
           "'" + (dir / "small.scn").string() + "' --quiet --accel " + info.name + " --inspect 9,9 --write '" +
               out.string() + "'",
           dir);
    const std::string text = read_file(out / "inspect.json");
    std::map<std::string, std::vector<std::string>> objects = objects_of(text);
    check_keys("inspect.json", top, objects.at(""));
    check_keys("inspect.json ray", ray, objects.at("ray"));
    REQUIRE(objects.count("hit") == 1);
    check_keys("inspect.json hit", hit, objects.at("hit"));
    for (const char* path : {"", "ray", "hit", "steps[]"}) objects.erase(path);
    CHECK(objects.empty());  // no object without a table
    bool bound_written = false;
    const ordered_json inspection = ordered_json::parse(text);
    for (const ordered_json& step : inspection.at("steps")) {
      std::vector<std::string> keys;
      for (const auto& item : step.items()) keys.push_back(item.key());
      const bool is_box = step.at("kind") == "box";
      std::vector<std::string> documented = is_box ? box : shape;
      const bool has_bound = step.contains("bound");
      bound_written = bound_written || has_bound;
      if (is_box && !has_bound) {
        const auto bound = std::find(documented.begin(), documented.end(), "bound");
        REQUIRE(bound != documented.end());
        documented.erase(bound);
      }
      check_keys(std::string("inspect.json ") + (is_box ? "box" : "shape") + " step", documented, keys);
    }
    CHECK(bound_written == (info.kind == raycast::AccelKind::kKdBvh));
  }
  fs::remove_all(dir);
}

TEST_CASE("Documented JSON keys: --time --json lists every key, per accelerator of the table", "[e2e][json][docs]") {
  const fs::path dir = scratch_with_scene("time");
  const std::string out = run_ok(RAYCAST_BINARY, "'" + (dir / "small.scn").string() + "' --time 1 --json --quiet", dir);
  const std::map<std::string, std::vector<std::string>> objects = objects_of(out);
  REQUIRE(objects.size() == 1);
  check_keys("--time --json", timing_keys(key_table_of("src/app/README.md", "### `--time --json`")), objects.at(""));
  fs::remove_all(dir);
}

TEST_CASE("Documented JSON keys: --fly --json lists every key", "[e2e][json][docs]") {
  const fs::path dir = scratch_with_scene("fly");
  const std::string out = run_ok(RAYCAST_BINARY, "'" + (dir / "small.scn").string() + "' --fly 2 --json --quiet", dir);
  check_flat_object(out, "src/app/README.md", "### `--fly --json`");
  fs::remove_all(dir);
}

TEST_CASE("Documented JSON keys: raycast_bench --json has a table for every object, listing every key",
          "[e2e][json][docs][bench]") {
  // Each heading of src/bench/README.md and the paths of the objects its table describes.
  const std::vector<std::pair<std::string, std::vector<std::string>>> tables = {
      {"### `--json`: the top level", {""}},
      {"### `settings`", {"settings"}},
      {"### `sweeps[]`", {"sweeps[]"}},
      {"### `sweeps[].scene`", {"sweeps[].scene"}},
      {"### `sweeps[].points[]`", {"sweeps[].points[]"}},
      {"### `sweeps[].points[].validation`", {"sweeps[].points[].validation"}},
      {"### `sweeps[].points[].accels[]`", {"sweeps[].points[].accels[]"}},
      {"### `sweeps[].points[].scene_memory` and `sweeps[].points[].accels[].memory`",
       {"sweeps[].points[].scene_memory", "sweeps[].points[].accels[].memory"}},
      {"### `sweeps[].points[].accels[].tests_per_ray` and `accelerators[].kinds[].tests_per_ray`",
       {"sweeps[].points[].accels[].tests_per_ray", "accelerators[].kinds[].tests_per_ray"}},
      {"### `sweeps[].crossover` and `sweeps[].crossover_bvh`", {"sweeps[].crossover", "sweeps[].crossover_bvh"}},
      {"### `bvh_stats`", {"bvh_stats"}},
      {"### `accelerators[]`", {"accelerators[]"}},
      {"### `accelerators[].kinds[]`", {"accelerators[].kinds[]"}},
      {"### `accelerators[].kinds[].scaling`", {"accelerators[].kinds[].scaling"}},
      {"### `accelerators[].load`", {"accelerators[].load"}},
#ifdef RAYCAST_HAVE_EMBREE
      {"### `yardstick`", {"yardstick"}},
      {"### `yardstick.scenes[]`", {"yardstick.scenes[]"}},
      {"### `yardstick.scenes[].frames[]` and `yardstick.scenes[].builds[]`",
       {"yardstick.scenes[].frames[]", "yardstick.scenes[].builds[]"}},
      {"### `yardstick.scenes[].ratios`", {"yardstick.scenes[].ratios"}},
      {"### `yardstick.worst[]`", {"yardstick.worst[]"}},
#endif
  };
#ifdef RAYCAST_HAVE_EMBREE
  const std::string yardstick = " --yardstick ";
#else
  const std::string yardstick = " --compare ";  // the same scene once more, where there is no Embree to measure
#endif
  // Every part of the output at once: both sweeps, --bvh-stats, --compare and --yardstick, each as small as it goes.
  const fs::path dir = scratch_with_scene("bench");
  const std::string scene = "'" + (dir / "small.scn").string() + "'";
  run_ok(RAYCAST_BENCH_BINARY,
         "--sweep both --max-n 10 --points-per-decade 1 --size 8x6 --passes 1 --min-pass-ms 0.01 --builds 1 "
         "--bvh-stats " +
             scene + " --compare " + scene + yardstick + scene + " --json '" + (dir / "bench.json").string() + "'",
         dir);
  std::map<std::string, std::vector<std::string>> objects = objects_of(read_file(dir / "bench.json"));
  for (const auto& [heading, paths] : tables) {
    const std::vector<std::string> documented = first_column(key_table_of("src/bench/README.md", heading));
    for (const std::string& path : paths) {
      INFO("the object at '" << path << "'");
      REQUIRE(objects.count(path) == 1);  // documented, but the output holds no such object
      check_keys(heading + ": " + path, documented, objects.at(path));
      objects.erase(path);
    }
  }
  std::vector<std::string> undocumented;  // objects that no table describes
  for (const auto& object : objects) undocumented.push_back(object.first);
  CHECK(undocumented == std::vector<std::string>{});
  fs::remove_all(dir);
}
