// The timing table's factors, from hand-made pass times, also of a cancelled timing; its
// estimate rows, its skipped columns, the Markdown table; and the time left of a progress line.
#include <catch2/catch.hpp>

#include <algorithm>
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

std::vector<std::string> lines_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The cells of a Markdown table row "| a | b |": {"a", "b"}; empty if line is not one.
std::vector<std::string> markdown_cells(const std::string& line) {
  if (line.size() < 2 || line.front() != '|' || line.back() != '|') return {};
  std::vector<std::string> cells;
  std::size_t start = 1;
  for (std::size_t bar = line.find('|', start); bar != std::string::npos; bar = line.find('|', start)) {
    std::string cell = line.substr(start, bar - start);
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    cells.push_back(cell);
    start = bar + 1;
  }
  return cells;
}

// A cancelled timing by hand: the KdBVH's pass 1 done, its pass 2 stopped; the samples of
// 3x2 pixels of a 20x12 frame.
TimingResult cancelled_by_hand() {
  TimingResult r;
  r.scene = "hand_made.scn";
  r.width = 20;
  r.height = 12;
  r.threads = 1;
  r.cancelled = true;
  r.stopped_in = "pass 2 kdbvh";
  r.columns = {TimedAccel{AccelKind::kLinear, {90, 110}, 0.5, false}, TimedAccel{AccelKind::kKdBvh, {10}, 3, false},
               TimedAccel{AccelKind::kBvh, {2}, 2, false}};
  TimingEstimate estimate;
  estimate.passes = 5;
  estimate.sample_width = 3;
  estimate.sample_height = 2;
  estimate.accels = {AccelEstimate{AccelKind::kLinear, 0.5, 2.5, 100, false},
                     AccelEstimate{AccelKind::kKdBvh, 3, 0.25, 10, false},
                     AccelEstimate{AccelKind::kBvh, 2, 0.05, 2, false}};
  r.estimate = estimate;
  return r;
}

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

TEST_CASE("Timing table: a cancelled timing is labelled partial and gives each structure's sample and estimate",
          "[render][timing][cancel][estimate]") {
  const TimingResult r = cancelled_by_hand();
  const std::string table = timing_table(r);
  INFO(table);
  CHECK(lines_of(table).at(0) == "hand_made.scn, 20x12, 1 thread");
  CHECK(lines_of(table).at(1) == "partial: cancelled after 4 passes, in pass 2 kdbvh; the passes that finished");
  CHECK(row_words(table, "done") == Words{"done", "2", "1", "1"});
  CHECK(row_words(table, "sample") == Words{"sample", "2.5", "0.2", "0.1"});  // %.1f of 2.5, 0.25, 0.05
  CHECK(row_words(table, "est") == Words{"est", "100.0", "10.0", "2.0"});
  CHECK(table.find("\nsample: the estimate's sample, every 8th pixel of every 8th row (3x2 of 20x12 pixels), "
                   "traced once (ms)\n") != std::string::npos);
  CHECK(table.find("\nest: one pass extrapolated from the sample (ms): an estimate, not a timed pass\n") !=
        std::string::npos);
}

TEST_CASE("Timing table: a finished timing has no estimate rows", "[render][timing][estimate]") {
  TimingResult r = cancelled_by_hand();
  r.cancelled = false;
  const std::string table = timing_table(r);
  CHECK(row_words(table, "sample").empty());
  CHECK(row_words(table, "est").empty());
  CHECK(table.find("partial") == std::string::npos);
}

TEST_CASE("Timing table: a skipped column says so, with its expected time, and has no factor",
          "[render][timing][estimate]") {
  TimingResult r = cancelled_by_hand();
  r.cancelled = false;
  r.columns[0].pass_ms.clear();
  r.columns[0].skipped = true;
  r.estimate->accels[0].skipped = true;
  r.estimate->accels[0].frame_ms = 276000;  // 4.6 min a pass: 23 min for five
  const std::string table = timing_table(r);
  INFO(table);
  CHECK(row_words(table, "avg") == Words{"avg", "skipped", "10.0", "2.0"});
  CHECK(row_words(table, "est") == Words{"est", "276000.0", "10.0", "2.0"});
  CHECK(table.find("linear skipped: expected about 23 min (build, sample and 5 passes)\n") != std::string::npos);
  CHECK(table.find("speedup factor") == std::string::npos);
  CHECK(table.find("bvh: 5.00 times the KdBVH's speed\n") != std::string::npos);
  CHECK(timing_summary(r) == "timing: kdbvh 10.0 ms, bvh 2.0 ms");
}

TEST_CASE("Timing table: as Markdown, a GitHub table with the plain table's columns and rows",
          "[render][timing][markdown]") {
  for (const bool cancelled : {false, true}) {
    TimingResult r = cancelled_by_hand();
    r.cancelled = cancelled;
    r.scene = "my_scene*2.scn";
    const std::string markdown = timing_markdown(r);
    INFO(markdown);
    const std::vector<std::string> lines = lines_of(markdown);
    CHECK(lines.at(0) == "my\\_scene\\*2.scn, 20x12, 1 thread");  // read as the name, not as emphasis
    const auto header = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l[0] == '|'; });
    REQUIRE(header != lines.end());
    CHECK((header == lines.begin() || (header - 1)->empty()));  // a table needs a blank line above it
    CHECK(markdown_cells(*header) == Words{"pass", "linear ms", "kdbvh ms", "bvh ms"});
    REQUIRE(header + 1 != lines.end());
    CHECK(*(header + 1) == "|---|---:|---:|---:|");
    // Every row of the plain table is a row here, with the same cells.
    std::size_t rows = 0;
    for (auto line = header + 2; line != lines.end() && !line->empty(); ++line, ++rows) {
      const std::vector<std::string> cells = markdown_cells(*line);
      REQUIRE(cells.size() == 4);
      const std::vector<std::string> plain = row_words(timing_table(r), cells[0]);
      CHECK(plain.size() >= 4);
      CHECK(plain.front() == cells.front());
    }
    CHECK(rows == (cancelled ? 2u + 1 + 3 + 2 : 2u + 3));  // passes, done, avg med build, sample est
    CHECK(markdown.find("- kdbvh speedup factor 10.0 (of the averages; 10.0 of the medians)\n") != std::string::npos);
  }
}
