// A loaded scene: image size, camera, materials, and the shapes in file order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/camera.h"
#include "scene/material.h"
#include "shapes/shape.h"

namespace raycast {

struct Scene {
  std::string path;  // the scene file it was read from
  int width = 400;   // image size in pixels (`screen`)
  int height = 300;
  Camera camera;
  Vec3f ambient = Vec3f::Zero();               // kept, unused by the three images
  std::vector<Material> materials;             // every material the file defined (and the default)
  std::vector<std::unique_ptr<Shape>> shapes;  // in file order: earlier shapes win exact ties
  std::vector<std::size_t> material_of_shape;  // index into materials, one per shape
  std::size_t triangle_count = 0;              // how many of the shapes are mesh triangles

  const Material& material_of(std::size_t shape_index) const { return materials[material_of_shape[shape_index]]; }
};

}  // namespace raycast
