// The timing table's factors, from hand-made pass times, also of a cancelled timing; and the
// time left of a progress line.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/time_left.h"
#include "render/timing.h"

using namespace raycast;

namespace {

// The words of the table's row that starts with label ("avg", "done", "1"), or none.
std::vector<std::string> row_words(const std::string& table, const std::string& label) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string word; words >> word;) row.push_back(word);
    if (!row.empty() && row.front() == label) return row;
  }
  return {};
}

using Words = std::vector<std::string>;

}  // namespace

TEST_CASE("Timing table: each tree's factor over the linear list and over the KdBVH", "[render][timing]") {
  TimingResult r;
  r.scene = "hand.scn";
  r.width = 4;
  r.height = 3;
  r.columns = {TimedAccel{AccelKind::kLinear, {90, 110}, 0.5}, TimedAccel{AccelKind::kKdBvh, {8, 12}, 3},
               TimedAccel{AccelKind::kBvh, {1, 3}, 2}};
  CHECK(r.speedup(AccelKind::kKdBvh) == Approx(10));          // 100 / 10
  CHECK(r.speedup(AccelKind::kBvh) == Approx(50));            // 100 / 2
  CHECK(r.speedup_over_kdbvh(AccelKind::kBvh) == Approx(5));  // 10 / 2
  const std::string table = timing_table(r);
  CHECK(table.find("kdbvh speedup factor 10.0 (of the averages; 10.0 of the medians)\n") != std::string::npos);
  CHECK(table.find("bvh speedup factor 50.0 (of the averages; 50.0 of the medians); 5.00 times the KdBVH's speed\n") !=
        std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(timing_json(r));
  CHECK(json.at("bvh_vs_kdbvh").get<double>() == Approx(5));
  CHECK_FALSE(json.contains("kdbvh_vs_kdbvh"));
  CHECK_FALSE(json.contains("linear_vs_kdbvh"));
}

TEST_CASE("Time left: the rest of the work at the pace so far, once there is enough to go by", "[core][progress]") {
  CHECK(seconds_left(0.25, 10.0) == Approx(30.0));
  CHECK(seconds_left(1.0, 10.0) == Approx(0.0));
  CHECK_FALSE(seconds_left(0.005, 10.0));  // too little done to say
  CHECK_FALSE(seconds_left(0.5, 0.2));     // too early to say
}

TEST_CASE("Timing table: a cancelled timing shows the passes that finished and not timed where none did",
          "[render][timing][cancel]") {
  TimingResult r;
  r.scene = "hand.scn";
  r.width = 4;
  r.height = 3;
  r.cancelled = true;  // in pass 2 of the KdBVH, say: the linear list has two passes, the BVH none
  r.columns = {TimedAccel{AccelKind::kLinear, {90, 110}, 0.5}, TimedAccel{AccelKind::kKdBvh, {10}, 3},
               TimedAccel{AccelKind::kBvh, {}, 2}};
  REQUIRE(r.passes_done() == 3);
  const std::string table = timing_table(r);
  INFO(table);
  CHECK(table.find("cancelled after 3 passes") != std::string::npos);
  CHECK(row_words(table, "1") == Words{"1", "90.0", "10.0", "-"});
  CHECK(row_words(table, "2") == Words{"2", "110.0", "-", "-"});
  CHECK(row_words(table, "3").empty());
  CHECK(row_words(table, "done") == Words{"done", "2", "1", "0"});
  CHECK(row_words(table, "avg") == Words{"avg", "100.0", "10.0", "not", "timed"});
  CHECK(row_words(table, "med") == Words{"med", "100.0", "10.0", "not", "timed"});
  CHECK(row_words(table, "build") == Words{"build", "0.5", "3.0", "2.0"});  // every structure was built
  CHECK(table.find("kdbvh speedup factor 10.0 (of the averages; 10.0 of the medians)\n") != std::string::npos);
  CHECK(table.find("\nbvh") == std::string::npos);  // no factor for a structure without passes
}

TEST_CASE("Timing table: without linear-list passes, only the factor over the KdBVH is given",
          "[render][timing][cancel]") {
  TimingResult r;
  r.cancelled = true;
  r.columns = {TimedAccel{AccelKind::kLinear, {}, 0.5}, TimedAccel{AccelKind::kKdBvh, {10}, 3},
               TimedAccel{AccelKind::kBvh, {2}, 2}};
  const std::string table = timing_table(r);
  INFO(table);
  CHECK(row_words(table, "avg") == Words{"avg", "not", "timed", "10.0", "2.0"});
  CHECK(table.find("speedup factor") == std::string::npos);
  CHECK(table.find("bvh: 5.00 times the KdBVH's speed\n") != std::string::npos);  // 10 / 2
}

TEST_CASE("Timing table: a finished timing has no cancelled line and no done row", "[render][timing]") {
  TimingResult r;
  r.columns = {TimedAccel{AccelKind::kLinear, {90}, 0.5}, TimedAccel{AccelKind::kKdBvh, {10}, 3}};
  const std::string table = timing_table(r);
  CHECK(table.find("cancelled") == std::string::npos);
  CHECK(row_words(table, "done").empty());
  CHECK(row_words(table, "avg") == Words{"avg", "90.0", "10.0"});
}

TEST_CASE("Progress text: the percentage done, then the time left once there is enough to go by", "[core][progress]") {
  CHECK(progress_text("rendering", 0.4, 2.0) == "rendering 40%, 3 s left");     // 2 s * 0.6 / 0.4
  CHECK(progress_text("rendering", 0.4, 0.5) == "rendering 40%");               // too early to say
  CHECK(progress_text("preview", 0.005, 30.0) == "preview 0%");                 // too little done to say
  CHECK(progress_text("rendering", 0.999, 10.0) == "rendering 99%, 0 s left");  // 100% only when done
  CHECK(progress_text("rendering", 1.0, 10.0) == "rendering 100%, 0 s left");
  CHECK(time_left_text(0.1, 20.0) == "3 min left");  // 180 s
}

TEST_CASE("Duration text: as precise as a person waiting needs", "[core][progress]") {
  CHECK(duration_text(0.35) == "350 ms");
  CHECK(duration_text(1.54) == "1.5 s");
  CHECK(duration_text(42.2) == "42 s");
  CHECK(duration_text(760) == "13 min");  // 12.7 min
}
