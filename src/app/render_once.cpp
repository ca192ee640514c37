#include "app/render_once.h"

#include "app/progress_bar.h"
#include "render/renderer.h"

namespace raycast {

RenderedFrame render_once(const Scene& scene, const Camera& camera, AccelKind accel, int width, int height,
                          int threads, bool quiet) {
  const BuiltAccelerator built = build_accelerator(accel, scene.shapes);
  ProgressBar bar(!quiet);
  RenderOptions options;
  options.threads = threads;
  options.progress = [&](int done, int total) { bar.update(double(done) / total, "rendering"); };
  RenderedFrame result;
  const RenderStats stats = render(scene, camera, *built.structure, width, height, result.frame, options);
  result.record = render_record(scene, camera, accel, built.build_ms, stats);
  return result;
}

}  // namespace raycast
