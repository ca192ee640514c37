// Building the BVH's nodes: binned SAH over the shapes' boxes.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/bvh.h"

namespace raycast {

struct BvhBuild {
  std::vector<Bvh::Node> nodes;      // root first, children side by side
  std::vector<std::uint32_t> order;  // scene index of each leaf slot, in slot order
};

BvhBuild build_bvh(const std::vector<std::unique_ptr<Shape>>& shapes, int max_leaf);

}  // namespace raycast
