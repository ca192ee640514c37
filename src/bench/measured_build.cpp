#include "bench/measured_build.h"

namespace raycast {

MeasuredBuild build_measured(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes) {
  const MemoryMeter meter;
  BuiltAccelerator built = build_accelerator(kind, shapes);
  MeasuredBuild measured;
  measured.memory = meter.used();  // the temporaries of the build are freed by now: what stays
  measured.structure = std::move(built.structure);
  measured.build_ms = built.build_ms;
  return measured;
}

}  // namespace raycast
