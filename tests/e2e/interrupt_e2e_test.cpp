// The long runs without a window, end to end on the real binary: --fly's progress bar, and
// Ctrl-C (SIGINT) during --time or --fly, which prints what finished and exits 130.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "core/sanitizers.h"
#include "folder_names.h"
#include "spawned_program.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

// A scene whose linear-list frame takes a tenth of a second or more: 300 spheres on a grid.
fs::path slow_scene(const fs::path& dir, int spheres = 300) {
  std::ostringstream text;
  text << "screen 160 120\ncamera 0 -12 0 0.5 x 90\nbrdf 0.8 0.4 0.2 0 0 0 1\n";
  for (int i = 0; i < spheres; ++i)
    text << "sphere " << (i % 20) * 0.5 - 5 << " " << (i / 300) * 0.5 << " " << (i / 20 % 15) * 0.5 - 4 << " 0.2\n";
  write_text(dir / "slow.scn", text.str());
  return dir / "slow.scn";
}

// The words of the table's line that starts with first, or none.
std::vector<std::string> row_words(const std::string& table, const std::string& first) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string word; words >> word;) row.push_back(word);
    if (!row.empty() && row[0] == first) return row;
  }
  return {};
}

}  // namespace

TEST_CASE("raycast --fly: a progress bar with the frame and the time left on a terminal, none with --quiet",
          "[e2e][fly][progress]") {
  const fs::path dir = fresh_temp_dir("raycast_interrupt_e2e", "fly_bar");
  const fs::path scene = slow_scene(dir);
  {
    // Frames slow enough (tens of ms at least) that all of them outlast the first second, and
    // few enough that 1% of them is soon done: under the sanitizers a frame is many times slower.
#ifdef RAYCAST_UNDER_SANITIZER
    const std::string frames = "100", size = "160x120";
#else
    const std::string frames = "300", size = "320x240";
#endif
    SpawnedProgram fly(RAYCAST_BINARY,
                       {scene.string(), "--fly", frames, "--size", size, "--accel", "linear", "--threads", "1"}, dir);
    REQUIRE(fly.started());
    // The bar draws from the first second on, the time left once 1% is done too.
    CHECK(fly.wait_for_terminal_match("frame [0-9]+ of " + frames, 30));
    CHECK(fly.wait_for_terminal_text(" s left", 60));
    INFO(fly.terminal_text());
    CHECK(fly.terminal_text().find("\r[") != std::string::npos);
    kill(fly.pid(), SIGINT);
    CHECK(fly.wait_exit(20) == 130);
  }
  {
    SpawnedProgram quiet(RAYCAST_BINARY,
                         {scene.string(), "--fly", "100000", "--accel", "linear", "--threads", "1", "--quiet"}, dir);
    REQUIRE(quiet.started());
    CHECK_FALSE(quiet.wait_for_terminal_text("\r[", 2.5));  // the bar would be drawn after 1 s
    kill(quiet.pid(), SIGINT);
    CHECK(quiet.wait_exit(20) == 130);
    CHECK(quiet.terminal_text().find("frame 1 of") == std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --fly: Ctrl-C prints the statistics of the frames done and exits 130, writing no file",
          "[e2e][fly][interrupt]") {
  const fs::path dir = fresh_temp_dir("raycast_interrupt_e2e", "fly_sigint");
  const fs::path scene = slow_scene(dir);
  SpawnedProgram fly(RAYCAST_BINARY, {scene.string(), "--fly", "100000", "--accel", "linear", "--threads", "1"}, dir);
  REQUIRE(fly.started());
  // The bar shows from the first second on; then "frame 3 of" would mean two frames are done.
  REQUIRE(fly.wait_for_terminal_match("frame ([3-9]|[1-9][0-9]+) of 100000", 30));
  kill(fly.pid(), SIGINT);
  REQUIRE(fly.wait_exit(20) == 130);
  const std::string out = fly.stdout_text();
  INFO(out << fly.terminal_text());
  int frames = 0, width = 0, height = 0;
  REQUIRE(std::sscanf(out.c_str(), (scene.string() + ": %d frames of %dx%d").c_str(), &frames, &width, &height) == 3);
  CHECK(frames >= 2);  // the frames done, not the 100000 asked for
  CHECK(frames < 100000);
  CHECK((width == 160 && height == 120));
  CHECK(out.find("frame ms: median ") != std::string::npos);
  const std::string said = "raycast --fly: interrupted after " + std::to_string(frames) + " of 100000 frames";
  CHECK(fly.terminal_text().find(said) != std::string::npos);
  CHECK(names_in(dir) == std::set<std::string>{"slow.scn", "spawned_stdout.txt"});
  fs::remove_all(dir);
}

TEST_CASE("raycast --time: Ctrl-C prints the table of the passes done and exits 130, writing no file",
          "[e2e][timing][interrupt]") {
  const fs::path dir = fresh_temp_dir("raycast_interrupt_e2e", "time_sigint");
  const fs::path scene = slow_scene(dir);
  SpawnedProgram timing(RAYCAST_BINARY, {scene.string(), "--time", "1000"}, dir);
  REQUIRE(timing.started());
  // The passes take turns between the structures: once pass 2 (or a later one) of any begins,
  // each has one done. The bar's label shows from the first second on.
  REQUIRE(timing.wait_for_terminal_match("pass ([2-9]|[1-9][0-9]+) ", 60));
  kill(timing.pid(), SIGINT);
  REQUIRE(timing.wait_exit(30) == 130);
  const std::string table = timing.stdout_text();
  INFO(table << timing.terminal_text());
  const std::vector<std::string> done = row_words(table, "done");
  REQUIRE(done.size() >= 3);  // "done", then one count per structure: the linear list and the KdBVH at least
  int passes = 0;
  for (std::size_t k = 1; k < done.size(); ++k) {
    CHECK(std::stoi(done[k]) >= 1);
    CHECK(std::stoi(done[k]) < 1000);
    passes += std::stoi(done[k]);
  }
  CHECK(table.find("cancelled after " + std::to_string(passes) + " passes") != std::string::npos);
  CHECK(timing.terminal_text().find("raycast --time: interrupted after " + std::to_string(passes) + " passes") !=
        std::string::npos);
  CHECK(names_in(dir) == std::set<std::string>{"slow.scn", "spawned_stdout.txt"});
  fs::remove_all(dir);
}

TEST_CASE("raycast --time: Ctrl-C in the first pass prints the partial table of the builds and the estimate",
          "[e2e][timing][interrupt][estimate]") {
  const fs::path dir = fresh_temp_dir("raycast_interrupt_e2e", "time_first_pass");
  // A hundred times the scene's pixels and ten times its spheres: the linear list's first pass
  // lasts many seconds, its sample (a 64th of it) well under one.
  const fs::path scene = slow_scene(dir, 3000);
  SpawnedProgram timing(RAYCAST_BINARY, {scene.string(), "--time", "5", "--size", "1600x1200"}, dir);
  REQUIRE(timing.started());
  REQUIRE(timing.wait_for_terminal_match("pass 1 linear", 60));
  kill(timing.pid(), SIGINT);
  REQUIRE(timing.wait_exit(60) == 130);
  const std::string table = timing.stdout_text();
  INFO(table << timing.terminal_text());
  CHECK(table.find("partial: cancelled after 0 passes, in pass 1 linear; the passes that finished\n") !=
        std::string::npos);
  const std::size_t structures = accel_table().size();
  std::vector<std::string> none_done(structures + 1, "0");
  none_done[0] = "done";
  CHECK(row_words(table, "done") == none_done);
  for (const char* label : {"build", "sample", "est"}) {
    const std::vector<std::string> row = row_words(table, label);
    INFO(label);
    REQUIRE(row.size() == structures + 1);  // the label, then a number for each structure
    for (std::size_t k = 1; k < row.size(); ++k) CHECK(std::stod(row[k]) >= 0);
  }
  CHECK(table.find("(200x150 of 1600x1200 pixels)") != std::string::npos);
  CHECK(timing.terminal_text().find("raycast --time: interrupted after 0 passes") != std::string::npos);
  fs::remove_all(dir);
}
