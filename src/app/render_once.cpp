#include "app/render_once.h"

#include "app/progress_bar.h"
#include "render/cost_image.h"
#include "render/renderer.h"

namespace raycast {

RenderedFrame render_once(const Scene& scene, const Camera& camera, AccelKind accel, int width, int height, int threads,
                          bool quiet) {
  BuiltAccelerator built = build_accelerator(accel, scene.shapes);
  ProgressBar bar(!quiet);
  RenderOptions options;
  options.threads = threads;
  options.progress = [&](int done, int total) { bar.update(double(done) / total, "rendering"); };
  RenderedFrame result;
  const RenderStats stats = render(scene, camera, *built.structure, width, height, result.frame, options);
  result.record = render_record(scene, camera, accel, built.build_ms, stats);
  if (stats.cancelled) {
    result.built = std::move(built);
    return result;
  }
  // The cost image from a pass of its own, so that the timed pass above is the normal one.
  Frame measured;
  options.cost = true;
  options.progress = [&](int done, int total) { bar.update(double(done) / total, "measuring every ray (cost image)"); };
  const RenderStats cost_stats = render(scene, camera, *built.structure, width, height, measured, options);
  result.frame.cost = std::move(measured.cost);
  result.frame.cost_counted = measured.cost_counted;
  result.record.cost = summarize_cost(result.frame);
  result.record.cost_counted = result.frame.cost_counted;
  result.record.cost_pass_ms = cost_stats.render_ms;
  result.built = std::move(built);
  return result;
}

}  // namespace raycast
