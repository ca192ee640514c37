// The timing table's factors, from hand-made pass times; and the time left of a progress line.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "core/time_left.h"
#include "render/timing.h"

using namespace raycast;

TEST_CASE("Timing table: each tree's factor over the linear list and over the KdBVH", "[render][timing]") {
  TimingResult r;
  r.scene = "hand.scn";
  r.width = 4;
  r.height = 3;
  r.columns = {TimedAccel{AccelKind::kLinear, {90, 110}, 0.5}, TimedAccel{AccelKind::kKdBvh, {8, 12}, 3},
               TimedAccel{AccelKind::kBvh, {1, 3}, 2}};
  CHECK(r.speedup(AccelKind::kKdBvh) == Approx(10));        // 100 / 10
  CHECK(r.speedup(AccelKind::kBvh) == Approx(50));          // 100 / 2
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
