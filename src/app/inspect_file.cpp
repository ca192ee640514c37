#include "app/inspect_file.h"

#include <cstdio>

#include "core/json_text.h"

namespace raycast {

PixelInspection add_inspect_file(OutputFolder& folder, const Scene& scene, const Camera& camera, ImageSize size,
                                 const Accelerator& structure, AccelKind accel, PixelChoice pixel) {
  PixelInspection inspection =
      inspect_pixel(scene, camera, size.width, size.height, structure, accel_name(accel), pixel.x, pixel.y);
  folder.write("inspect.json", json_text(inspection_json(inspection)) + "\n");
  return inspection;
}

void print_walk(const Scene& scene, const PixelInspection& inspection, bool quiet) {
  if (quiet) return;
  std::fputs(walk_table(scene, inspection).c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace raycast
