// --inspect X,Y: one pixel's ray walked through the very structure that rendered the images
// beside it, written as inspect.json into their set and told on stdout as a table.
#pragma once

#include "accel/accel_kinds.h"
#include "core/image_size.h"
#include "core/output_folder.h"
#include "render/ray_inspection.h"
#include "scene/scene.h"

namespace raycast {

// Walks pixel's ray (counted from the top left) of camera's size.width x size.height image
// through structure, the accel that rendered the set's images, and adds inspect.json to
// folder's set (the caller commits it with the rest). Throws FileError. Returns the inspection,
// for print_walk after the commit.
PixelInspection add_inspect_file(OutputFolder& folder, const Scene& scene, const Camera& camera, ImageSize size,
                                 const Accelerator& structure, AccelKind accel, PixelChoice pixel);

// The walk's table on stdout; nothing when quiet (it goes with the summary lines --quiet silences).
void print_walk(const Scene& scene, const PixelInspection& inspection, bool quiet);

}  // namespace raycast
