#include "bench/measured_build.h"

#include "bench/sweep_scene.h"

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

void warm_up_every_kind() {
  static const bool warmed_up = [] {
    const SweepScene one_triangle = make_sweep_scene(SweepKind::kTriangles, 1, 1);
    for (const AccelInfo& info : accel_table()) make_accelerator(info.kind, one_triangle.shapes);
    return true;
  }();
  (void)warmed_up;
}

}  // namespace raycast
