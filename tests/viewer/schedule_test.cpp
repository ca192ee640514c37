// The window's schedule, transition by transition, with a stepped clock: from each named stage,
// what each event leads to. The viewer only carries out what these say.
#include <catch2/catch.hpp>

#include "viewer/schedule.h"

using namespace raycast;
using namespace std::chrono_literals;

namespace {

const Clock::time_point kScheduleStart{};  // the stepped clock's zero

// A schedule brought into stage by the events the viewer would send.
Schedule in_stage(Stage stage) {
  Schedule schedule;  // starts with the first pass wanted
  switch (stage) {
    case Stage::kPassWanted: break;
    case Stage::kBuilding: schedule.build_started(); break;
    case Stage::kRendering: schedule.pass_started(1); break;
    case Stage::kResting:
      schedule.pass_started(1);
      schedule.pass_ended(1, false);
      break;
    case Stage::kSettling: schedule.resized(kScheduleStart); break;
    case Stage::kPreviewing:
      schedule.camera_moved(/*fast=*/false, kScheduleStart);
      schedule.pass_started(kPreviewStep);
      break;
    case Stage::kPreviewed:
      schedule.camera_moved(false, kScheduleStart);
      schedule.pass_started(kPreviewStep);
      schedule.pass_ended(kPreviewStep, false);
      break;
    case Stage::kTiming:
      schedule = in_stage(Stage::kResting);
      schedule.timing_started();
      break;
    case Stage::kTimingThenPass: schedule.timing_started(); break;
    case Stage::kQuitting: schedule.quit(); break;
  }
  REQUIRE(schedule.stage() == stage);
  return schedule;
}

const Stage kAllStages[] = {Stage::kResting,        Stage::kPassWanted, Stage::kBuilding,  Stage::kSettling,
                            Stage::kRendering,      Stage::kPreviewing, Stage::kPreviewed, Stage::kTiming,
                            Stage::kTimingThenPass, Stage::kQuitting};

}  // namespace

TEST_CASE("Schedule: the first frame is wanted from the start, full size", "[viewer][schedule]") {
  const Schedule schedule;
  CHECK(schedule.stage() == Stage::kPassWanted);
  CHECK(schedule.wanted_step() == 1);
  CHECK(schedule.pass_due());
  CHECK(schedule.picture_pending());
}

TEST_CASE("Schedule: a wanted pass starts, or waits for its build, and a full pass ends at rest",
          "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kPassWanted);
  schedule.build_started();
  CHECK(schedule.stage() == Stage::kBuilding);
  CHECK_FALSE(schedule.pass_due());  // nothing starts while the build runs
  schedule.build_ended(true);
  CHECK(schedule.stage() == Stage::kPassWanted);
  schedule.pass_started(1);
  CHECK(schedule.stage() == Stage::kRendering);
  CHECK_FALSE(schedule.pass_ended(1, false));  // nobody pressed p
  CHECK(schedule.stage() == Stage::kResting);
  CHECK_FALSE(schedule.picture_pending());
}

TEST_CASE("Schedule: a failed build rests instead of trying again at every tick", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kBuilding);
  schedule.build_ended(false);
  CHECK(schedule.stage() == Stage::kResting);
}

TEST_CASE("Schedule: a build that ends after the wanted pass changed leaves the new wish alone", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kBuilding);
  schedule.want_pass(1);  // b again: another accelerator is wanted
  REQUIRE(schedule.stage() == Stage::kPassWanted);
  schedule.build_ended(false);
  CHECK(schedule.stage() == Stage::kPassWanted);
}

TEST_CASE("Schedule: a slow camera moves in previews, refined once it has rested kMoveSettle", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kResting);
  schedule.camera_moved(/*fast=*/false, kScheduleStart);
  CHECK(schedule.stage() == Stage::kPassWanted);
  CHECK(schedule.wanted_step() == kPreviewStep);
  schedule.pass_started(kPreviewStep);
  CHECK(schedule.stage() == Stage::kPreviewing);
  schedule.tick(kScheduleStart + kMoveSettle - 1ms, false);
  CHECK(schedule.stage() == Stage::kPreviewing);
  schedule.pass_ended(kPreviewStep, false);
  CHECK(schedule.stage() == Stage::kPreviewed);
  schedule.tick(kScheduleStart + kMoveSettle, /*dragging=*/true);  // a button still down: not at rest
  CHECK(schedule.stage() == Stage::kPreviewed);
  schedule.tick(kScheduleStart + kMoveSettle, false);
  CHECK(schedule.stage() == Stage::kPassWanted);
  CHECK(schedule.wanted_step() == 1);
}

TEST_CASE("Schedule: a preview still running when the camera rests gives way to the full pass", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kPreviewing);
  schedule.tick(kScheduleStart + kMoveSettle, false);
  CHECK(schedule.stage() == Stage::kPassWanted);
  CHECK(schedule.wanted_step() == 1);
}

TEST_CASE("Schedule: a button pressed or released restarts the rest before refining", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kPreviewed);
  schedule.mouse_pressed_or_released(kScheduleStart + 150ms);
  schedule.tick(kScheduleStart + kMoveSettle, false);
  CHECK(schedule.stage() == Stage::kPreviewed);
  schedule.tick(kScheduleStart + 150ms + kMoveSettle, false);
  CHECK(schedule.stage() == Stage::kPassWanted);
}

TEST_CASE("Schedule: a fast camera renders full passes, and a move replaces any pass", "[viewer][schedule]") {
  for (Stage from : {Stage::kResting, Stage::kPassWanted, Stage::kBuilding, Stage::kRendering, Stage::kPreviewing,
                     Stage::kPreviewed}) {
    INFO(stage_name(from));
    Schedule schedule = in_stage(from);
    schedule.camera_moved(/*fast=*/true, kScheduleStart);
    CHECK(schedule.stage() == Stage::kPassWanted);
    CHECK(schedule.wanted_step() == 1);
  }
}

TEST_CASE("Schedule: a resize waits until the size has been still for kResizeSettle", "[viewer][schedule]") {
  for (Stage from : {Stage::kResting, Stage::kPassWanted, Stage::kBuilding, Stage::kRendering, Stage::kPreviewing,
                     Stage::kPreviewed, Stage::kSettling}) {
    INFO(stage_name(from));
    Schedule schedule = in_stage(from);
    schedule.resized(kScheduleStart + 100ms);
    CHECK(schedule.stage() == Stage::kSettling);
    CHECK_FALSE(schedule.pass_due());
    schedule.want_pass(1);  // a key meanwhile: the settled size's pass will be full anyway
    schedule.camera_moved(false, kScheduleStart + 150ms);
    CHECK(schedule.stage() == Stage::kSettling);
    schedule.tick(kScheduleStart + 100ms + kResizeSettle - 1ms, false);
    CHECK(schedule.stage() == Stage::kSettling);
    schedule.tick(kScheduleStart + 100ms + kResizeSettle, false);
    CHECK(schedule.stage() == Stage::kPassWanted);
    CHECK(schedule.wanted_step() == 1);
  }
}

TEST_CASE("Schedule: a resize during the timing renders the new size after it", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kTiming);
  schedule.resized(kScheduleStart);
  CHECK(schedule.stage() == Stage::kTimingThenPass);
  schedule.timing_ended();
  CHECK(schedule.stage() == Stage::kPassWanted);
}

TEST_CASE("Schedule: the timing rests after it if it started at rest, else renders again", "[viewer][schedule]") {
  for (Stage from : kAllStages) {
    if (from == Stage::kQuitting) continue;
    INFO(stage_name(from));
    Schedule schedule = in_stage(from);
    schedule.timing_started();
    const bool was_at_rest = from == Stage::kResting || from == Stage::kTiming;
    CHECK(schedule.stage() == (was_at_rest ? Stage::kTiming : Stage::kTimingThenPass));
    CHECK_FALSE(schedule.pass_due());
    schedule.timing_ended();
    CHECK(schedule.stage() == (was_at_rest ? Stage::kResting : Stage::kPassWanted));
  }
}

TEST_CASE("Schedule: a pass wanted during the timing cancels it, and its late end changes nothing",
          "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kTiming);
  schedule.camera_moved(true, kScheduleStart);
  CHECK(schedule.stage() == Stage::kPassWanted);
  schedule.pass_started(1);
  schedule.timing_ended();  // the cancelled timing stops a little later
  CHECK(schedule.stage() == Stage::kRendering);
}

TEST_CASE("Schedule: Esc rests from every stage and forgets p", "[viewer][schedule]") {
  for (Stage from : kAllStages) {
    if (from == Stage::kQuitting) continue;
    INFO(stage_name(from));
    Schedule schedule = in_stage(from);
    schedule.write_requested(false);
    schedule.cancelled();
    CHECK(schedule.stage() == Stage::kResting);
    CHECK(schedule.write() == WriteRequest::kNone);
    CHECK_FALSE(schedule.pass_ended(1, false));  // a pass that ends after Esc is not written
  }
}

TEST_CASE("Schedule: quitting is final", "[viewer][schedule]") {
  for (Stage from : kAllStages) {
    INFO(stage_name(from));
    Schedule schedule = in_stage(from);
    schedule.quit();
    schedule.want_pass(1);
    schedule.camera_moved(true, kScheduleStart);
    schedule.resized(kScheduleStart);
    schedule.timing_started();
    schedule.cancelled();
    schedule.scene_replaced();
    schedule.tick(kScheduleStart + 1h, false);
    CHECK_FALSE(schedule.write_requested(true));
    CHECK_FALSE(schedule.reload_requested(false));
    CHECK(schedule.stage() == Stage::kQuitting);
    CHECK(schedule.quitting());
    CHECK_FALSE(schedule.pass_due());
  }
}

TEST_CASE("Schedule: p writes at once only a complete frame at rest", "[viewer][schedule][write]") {
  for (Stage from : kAllStages) {
    INFO(stage_name(from));
    for (bool complete : {false, true}) {
      Schedule schedule = in_stage(from);
      const bool now = schedule.write_requested(complete);
      const bool resting = from == Stage::kResting || from == Stage::kTiming;
      CHECK(now == (complete && resting));
      if (from == Stage::kQuitting) {
        CHECK(schedule.write() == WriteRequest::kNone);
      } else if (!now) {
        CHECK(schedule.write() == WriteRequest::kWaiting);
        // An incomplete frame at rest (Esc cut it short) is rendered again for p.
        if (resting) CHECK(schedule.stage() == Stage::kPassWanted);
      }
    }
  }
}

TEST_CASE("Schedule: p waits for the next full pass that ends uncut, whatever came before",
          "[viewer][schedule][write]") {
  Schedule schedule = in_stage(Stage::kRendering);
  REQUIRE_FALSE(schedule.write_requested(false));
  CHECK_FALSE(schedule.pass_ended(1, /*cancelled=*/true));  // cut short: not that one
  CHECK(schedule.write() == WriteRequest::kWaiting);
  schedule.pass_cut_short();
  CHECK(schedule.write() == WriteRequest::kWaitingMovedOn);
  schedule.want_pass(kPreviewStep);
  schedule.pass_started(kPreviewStep);
  CHECK_FALSE(schedule.pass_ended(kPreviewStep, false));  // a preview is not a frame to write
  CHECK(schedule.write() == WriteRequest::kWaitingMovedOn);
  schedule.want_pass(1);
  schedule.pass_started(1);
  CHECK(schedule.pass_ended(1, false));
  CHECK(schedule.write() == WriteRequest::kNone);
  CHECK(schedule.stage() == Stage::kResting);
}

TEST_CASE("Schedule: a full pass ending while another is wanted is still the one p waited for",
          "[viewer][schedule][write]") {
  Schedule schedule = in_stage(Stage::kRendering);
  schedule.write_requested(false);
  schedule.want_pass(1);  // b: the next accelerator's pass is wanted, and waits for its build
  schedule.build_started();
  CHECK(schedule.pass_ended(1, false));  // the first accelerator's frame: written
  CHECK(schedule.stage() == Stage::kBuilding);
}

TEST_CASE("Schedule: r starts a reload when the scene job is free, else gathers into one more", "[viewer][schedule]") {
  Schedule schedule = in_stage(Stage::kResting);
  CHECK(schedule.reload_requested(false));
  schedule.reload_started();
  CHECK_FALSE(schedule.reload_requested(true));
  CHECK_FALSE(schedule.reload_requested(true));
  CHECK(schedule.reload_queued());
  schedule.reload_started();
  CHECK_FALSE(schedule.reload_queued());
  schedule.scene_replaced();
  CHECK(schedule.stage() == Stage::kPassWanted);
  CHECK(schedule.wanted_step() == 1);
}

TEST_CASE("Schedule: a reloaded scene wants a full pass from every stage but settling and quitting",
          "[viewer][schedule]") {
  for (Stage from : kAllStages) {
    INFO(stage_name(from));
    Schedule schedule = in_stage(from);
    schedule.scene_replaced();
    if (from == Stage::kSettling || from == Stage::kQuitting)
      CHECK(schedule.stage() == from);
    else
      CHECK(schedule.stage() == Stage::kPassWanted);
  }
}

TEST_CASE("Schedule: every stage has a name", "[viewer][schedule]") {
  for (Stage stage : kAllStages) CHECK(stage_name(stage) != "?");
}
