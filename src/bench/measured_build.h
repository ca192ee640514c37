// An accelerator built with its build time and the memory it holds once built, measured apart.
#pragma once

#include <memory>
#include <vector>

#include "accel/accel_kinds.h"
#include "bench/memory_meter.h"

namespace raycast {

struct MeasuredBuild {
  std::unique_ptr<Accelerator> structure;
  double build_ms = 0;  // wall clock of the constructor (Embree builds on every core)
  MemoryUse memory;     // what the structure still holds after the build, beside the shapes
};

MeasuredBuild build_measured(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes);

// Builds every kind once over one triangle and throws it away, the first time it is called in
// the process: the first Embree device starts a thread pool whose stacks and malloc arenas cost
// megabytes once per process, which would otherwise be counted against the first structure
// measured.
void warm_up_every_kind();

}  // namespace raycast
