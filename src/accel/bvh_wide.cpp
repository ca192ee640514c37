#include "accel/bvh_wide.h"

#include <limits>

namespace raycast {
namespace {

double area(const BinaryNode& node) {
  const double x = node.hi[0] - node.lo[0], y = node.hi[1] - node.lo[1], z = node.hi[2] - node.lo[2];
  return 2 * (x * y + y * z + z * x);
}

class Widener {
 public:
  explicit Widener(const BinaryNodes& binary) : binary_(binary) {}

  std::vector<WideNode> nodes;

  // How many wide nodes widen(node) makes: counted first, so that the array is allocated once at
  // its real size (a guess would leave unused room, growing it would copy it).
  std::size_t count_wide(std::uint32_t node) const {
    std::uint32_t children[WideNode::kWidth];
    const int count = gather(node, children);
    std::size_t wide = 1;
    for (int lane = 0; lane < count; ++lane)
      if (binary_[children[lane]].count == 0) wide += count_wide(children[lane]);
    return wide;
  }

  // The wide node standing for binary node `node` and everything below it; its index.
  std::uint32_t widen(std::uint32_t node) {
    std::uint32_t children[WideNode::kWidth];
    const int count = gather(node, children);

    const std::uint32_t index = std::uint32_t(nodes.size());
    nodes.emplace_back();
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      const bool used = lane < count;
      for (int axis = 0; axis < 3; ++axis) {
        nodes[index].lo[axis][lane] = used ? binary_[children[lane]].lo[axis] : kNever;
        nodes[index].hi[axis][lane] = used ? binary_[children[lane]].hi[axis] : kNever;
      }
      nodes[index].child[lane] = 0;
      nodes[index].count[lane] = WideNode::kEmpty;
    }
    for (int lane = 0; lane < count; ++lane) {
      const BinaryNode& child = binary_[children[lane]];
      // Indexes, not references: the recursion grows the vector.
      const std::uint32_t wide_child = child.count > 0 ? child.first : widen(children[lane]);
      nodes[index].child[lane] = wide_child;
      nodes[index].count[lane] = child.count;
    }
    return index;
  }

 private:
  // The children of the wide node for binary node `node`: its own two children (itself when the
  // whole tree is one leaf), then, while fewer than four, the interior child with the largest
  // surface area (the one rays enter most often) opened into its two. Returns how many.
  int gather(std::uint32_t node, std::uint32_t children[WideNode::kWidth]) const {
    int count = 0;
    if (binary_[node].count > 0) {
      children[count++] = node;
    } else {
      children[count++] = binary_[node].first;
      children[count++] = binary_[node].first + 1;
    }
    while (count < WideNode::kWidth) {
      int largest = -1;
      for (int i = 0; i < count; ++i) {
        const BinaryNode& candidate = binary_[children[i]];
        if (candidate.count == 0 && (largest < 0 || area(candidate) > area(binary_[children[largest]]))) largest = i;
      }
      if (largest < 0) break;
      const std::uint32_t opened = children[largest];
      children[largest] = binary_[opened].first;
      children[count++] = binary_[opened].first + 1;
    }
    return count;
  }

  static constexpr double kNever = std::numeric_limits<double>::infinity();
  const BinaryNodes& binary_;
};

}  // namespace

std::vector<WideNode> widen(const BinaryNodes& binary) {
  if (binary.empty()) return {};
  Widener widener(binary);
  widener.nodes.reserve(widener.count_wide(0));
  widener.widen(0);
  return std::move(widener.nodes);
}

}  // namespace raycast
