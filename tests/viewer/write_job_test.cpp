// WriteJob driven directly: each write claims the next numbered folder and fills it with the
// frame's files, the very frame it was given; a base it cannot use, or a frame whose files
// cannot be made, comes back as the write's error and leaves no folder.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/image_io.h"
#include "folder_names.h"
#include "session_support.h"
#include "temp_dir.h"
#include "test_values.h"
#include "viewer/write_job.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;

namespace {

// A w x h frame whose every pixel hit, at depth 1 + its index.
Frame counted_frame(int w, int h, bool with_cost = false) {
  Frame frame;
  frame.resize(w, h, with_cost);
  for (std::size_t i = 0; i < frame.depth.size(); ++i) {
    frame.hit[i] = 1;
    frame.depth[i] = float(i + 1);
    frame.normal[i] = Vec3f(0, 1, 0);
    frame.diffuse[i] = Vec3f(0.5f, 0.5f, 0.5f);
    if (with_cost) frame.cost[i] = RayCost{1, 2, 50};
  }
  frame.cost_counted = with_cost;
  return frame;
}

RenderRecord record_of(AccelKind accel) {
  RenderRecord record;
  record.scene = "write.scn";
  record.accel = accel;
  return record;
}

WriteResult written(WriteJob& job) {
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  std::optional<WriteResult> result = job.take_finished();
  REQUIRE(result);
  return *result;
}

}  // namespace

TEST_CASE("Write job: a new job is idle and has nothing to hand over", "[viewer][write_job]") {
  WriteJob job;
  CHECK(job.idle());
  CHECK_FALSE(job.running());
  CHECK(job.wait_for(0));
  CHECK_FALSE(job.take_finished());
}

TEST_CASE("Write job: a write fills base/0001 with the frame's files and says what it wrote, once",
          "[viewer][write_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_write_job", "first")};
  const fs::path base = folder.path / "out";
  WriteJob job;
  job.start(counted_frame(4, 3), record_of(AccelKind::kBvh), DepthRange{}, base.string());
  const WriteResult result = written(job);
  CHECK(result.error.empty());
  CHECK(fs::path(result.dir) == base / "0001");
  CHECK(result.files == 9);  // four PNG, four PFM and render.json
  CHECK(visible_names_in(result.dir).size() == 9);
  CHECK(result.width == 4);
  CHECK(result.height == 3);
  CHECK(result.accel == AccelKind::kBvh);
  CHECK(job.idle());
  CHECK_FALSE(job.take_finished());
}

TEST_CASE("Write job: the files are the frame it was given, and a cost pass adds its two", "[viewer][write_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_write_job", "content")};
  const fs::path base = folder.path / "out";
  WriteJob job;
  job.start(counted_frame(5, 2, /*with_cost=*/true), record_of(AccelKind::kKdBvh), DepthRange{}, base.string());
  const WriteResult result = written(job);
  REQUIRE(result.error.empty());
  CHECK(result.files == 11);
  CHECK(visible_names_in(result.dir).count("cost.pfm") == 1);
  const FloatImage depth = read_pfm((fs::path(result.dir) / "depth.pfm").string());
  REQUIRE(depth.width == 5);
  REQUIRE(depth.height == 2);
  CHECK(depth.values == std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  const std::string json = file_text(fs::path(result.dir) / "render.json");
  CHECK_THAT(json, Catch::Contains("\"accel\":\"kdbvh\""));
  CHECK_THAT(json, Catch::Contains("\"width\":5,\"height\":2"));
}

TEST_CASE("Write job: each write takes the next number, never an earlier folder", "[viewer][write_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_write_job", "numbers")};
  const fs::path base = folder.path / "out";
  fs::create_directories(base / "0007");  // an earlier session's: the next write goes after it
  WriteJob job;
  job.start(counted_frame(2, 2), record_of(AccelKind::kLinear), DepthRange{}, base.string());
  CHECK(fs::path(written(job).dir) == base / "0008");
  job.start(counted_frame(2, 2), record_of(AccelKind::kLinear), DepthRange{}, base.string());
  CHECK(fs::path(written(job).dir) == base / "0009");
  CHECK(fs::is_empty(base / "0007"));
}

TEST_CASE("Write job: a base that is a file is the write's error, and nothing is made", "[viewer][write_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_write_job", "base_is_file")};
  const fs::path base = folder.path / "out";
  std::ofstream(base) << "not a folder\n";
  WriteJob job;
  job.start(counted_frame(2, 2), record_of(AccelKind::kLinear), DepthRange{}, base.string());
  const WriteResult result = written(job);
  CHECK_FALSE(result.error.empty());
  CHECK(result.dir.empty());  // no folder was claimed
  CHECK(result.files == 0);
  CHECK(fs::is_regular_file(base));
  CHECK(file_text(base) == "not a folder\n");
}

TEST_CASE("Write job: a frame whose files cannot be made takes its claimed folder back", "[viewer][write_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_write_job", "bad_frame")};
  const fs::path base = folder.path / "out";
  Frame frame;
  frame.resize(3, 3);     // every ray missed, so the PNGs are black...
  frame.depth.resize(2);  // ...but depth.pfm cannot be 3 x 3 pixels of 2 values
  WriteJob job;
  job.start(frame, record_of(AccelKind::kLinear), DepthRange{}, base.string());
  const WriteResult result = written(job);
  CHECK_FALSE(result.error.empty());
  CHECK(fs::path(result.dir) == base / "0001");  // claimed, then given back
  CHECK_FALSE(fs::exists(result.dir));
  job.start(counted_frame(2, 2), record_of(AccelKind::kLinear), DepthRange{}, base.string());
  const WriteResult next = written(job);
  CHECK(next.error.empty());
  CHECK(fs::path(next.dir) == base / "0001");  // the failed write left nothing, not even its number
}
