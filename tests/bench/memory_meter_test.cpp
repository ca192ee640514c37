// MemoryMeter against memory of a known size, and each accelerator's structure measured with it.
#include <catch2/catch.hpp>

#include <vector>

#include "bench/measured_build.h"
#include "bench/memory_meter.h"
#include "bench/sweep_scene.h"
#include "core/sanitizers.h"

using namespace raycast;

TEST_CASE("Memory: eight megabytes allocated and written show in both figures", "[bench][memory]") {
  constexpr long long kBytes = 8 << 20;
  const MemoryMeter meter;
  std::vector<char> block(kBytes, 1);  // written, so every page is resident
  const MemoryUse use = meter.used();
  CHECK(block.back() == 1);
#ifndef RAYCAST_UNDER_SANITIZER  // AddressSanitizer's allocator is not glibc's: mallinfo2 does not see it
  CHECK(use.heap_bytes >= kBytes);
  CHECK(use.heap_bytes < kBytes + (1 << 20));
#endif
  CHECK(use.resident_bytes >= kBytes - 2 * 4096);  // pages at the block's two ends may have been resident
  CHECK(use.trusted_bytes() >= kBytes - 2 * 4096);
}

TEST_CASE("Memory: every accelerator's structure holds memory, more for more triangles", "[bench][memory]") {
  warm_up_every_kind();
  const SweepScene small = make_sweep_scene(SweepKind::kTriangles, 1000, 1);
  const SweepScene large = make_sweep_scene(SweepKind::kTriangles, 30000, 1);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    long long small_bytes = 0, large_bytes = 0;
    {
      const MeasuredBuild built = build_measured(info.kind, small.shapes);
      small_bytes = built.memory.trusted_bytes();
    }
    {
      const MeasuredBuild built = build_measured(info.kind, large.shapes);
      large_bytes = built.memory.trusted_bytes();
    }
    CHECK(small_bytes > 0);
    CHECK(large_bytes > 10 * small_bytes);  // 30 times the triangles; every structure here grows with N
  }
}
