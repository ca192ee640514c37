// build_measured: the structure it hands over is a working one of the kind asked for (the linear
// list is the oracle), its build time is the build's, and the memory it reports is what stays
// held: all of it given back once the structure goes.
#include <catch2/catch.hpp>

#include <cmath>

#include "bench/frame_trace.h"
#include "bench/measured_build.h"
#include "bench/sweep_scene.h"
#include "core/sanitizers.h"

using namespace raycast;

TEST_CASE("Measured build: every kind's structure answers each ray as the linear list does",
          "[bench][measured_build]") {
  warm_up_every_kind();
  const SweepScene scene = make_sweep_scene(SweepKind::kSpheres, 300, 5);
  const std::vector<Ray> rays = frame_rays(scene.camera, 20, 15);
  const FrameAnswers expected = trace_frame(*make_accelerator(AccelKind::kLinear, scene.shapes), rays);
  REQUIRE(count_hits(expected) > 10);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const MeasuredBuild built = build_measured(info.kind, scene.shapes);
    REQUIRE(built.structure);
    CHECK(std::isfinite(built.build_ms));
    CHECK(built.build_ms >= 0);
    CHECK(built.structure->counts_tests() == (info.kind != AccelKind::kEmbree));
    CHECK((built.structure->box_levels() > 0) == (info.kind == AccelKind::kKdBvh || info.kind == AccelKind::kBvh));
    const Agreement agreement = count_disagreements(expected, trace_frame(*built.structure, rays), info.exact);
    CHECK(agrees_closely_enough(agreement, info.exact, count_hits(expected)));
  }
}

TEST_CASE("Measured build: every hit names its shape by its index in the list the structure was built over",
          "[bench][measured_build]") {
  const SweepScene scene = make_sweep_scene(SweepKind::kTriangles, 150, 9);
  const std::vector<Ray> rays = frame_rays(scene.camera, 16, 12);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const MeasuredBuild built = build_measured(info.kind, scene.shapes);
    int hits = 0;
    for (const std::optional<SceneHit>& answer : trace_frame(*built.structure, rays)) {
      if (!answer) continue;
      ++hits;
      REQUIRE(answer->shape_index < scene.shapes.size());
      CHECK(answer->hit.shape == scene.shapes[answer->shape_index].get());
    }
    CHECK(hits > 0);
  }
}

TEST_CASE("Measured build: over no shapes every kind builds, and every ray misses", "[bench][measured_build]") {
  const std::vector<std::unique_ptr<Shape>> none;
  const SweepScene scene = make_sweep_scene(SweepKind::kSpheres, 10, 1);  // only for its camera
  const std::vector<Ray> rays = frame_rays(scene.camera, 8, 6);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const MeasuredBuild built = build_measured(info.kind, none);
    REQUIRE(built.structure);
    CHECK(count_hits(trace_frame(*built.structure, rays)) == 0);
  }
}

#ifndef RAYCAST_UNDER_SANITIZER  // AddressSanitizer's allocator is not glibc's: mallinfo2 does not see it
TEST_CASE("Measured build: the memory reported is what the structure holds, and all of it goes with it",
          "[bench][measured_build][memory]") {
  warm_up_every_kind();
  const SweepScene scene = make_sweep_scene(SweepKind::kTriangles, 5000, 2);
  for (const AccelInfo& info : accel_table()) {
    if (info.kind == AccelKind::kEmbree) continue;  // Embree maps its memory itself: the heap does not see it
    INFO(info.name);
    const MemoryMeter around;  // a second meter, started before the build and read after it
    long long held = 0;
    {
      const MeasuredBuild built = build_measured(info.kind, scene.shapes);
      held = built.memory.heap_bytes;
      const long long seen = around.used().heap_bytes;
      CHECK(held > 0);
      // What the outer meter sees is the structure alone: the build's temporaries were freed.
      CHECK(std::abs(seen - held) < 4096);
    }
    CHECK(std::abs(around.used().heap_bytes) < 4096);  // nothing left behind
  }
}
#endif
