#include "accel/bvh_wide.h"

#include <limits>

#include "accel/build_threads.h"

namespace raycast {
namespace {

double area(const BinaryNode& node) {
  const double x = node.hi[0] - node.lo[0], y = node.hi[1] - node.lo[1], z = node.hi[2] - node.lo[2];
  return 2 * (x * y + y * z + z * x);
}

class Widener {
 public:
  explicit Widener(const BinaryNodes& binary) : binary_(binary) {}

  WideNodes nodes;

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

  // Writes the wide node standing for binary node `node` at index, and everything below it from
  // next on, each child's nodes straight after it: the order one depth-first walk would give.
  void widen(std::uint32_t node, std::uint32_t index, std::uint32_t& next) {
    std::uint32_t children[WideNode::kWidth];
    const int count = gather(node, children);
    set_boxes(index, children, count);
    for (int lane = 0; lane < count; ++lane) {
      const BinaryNode& child = binary_[children[lane]];
      std::uint32_t wide_child = child.first;
      if (child.count == 0) {
        wide_child = next++;
        widen(children[lane], wide_child, next);
      }
      nodes[index].child[lane] = wide_child;
      nodes[index].count[lane] = child.count;
    }
  }

  // The whole tree: the root's children's subtrees are widened side by side, each into the
  // nodes it will take (counted first), so the result is the one-thread walk's.
  void widen_all() {
    std::uint32_t children[WideNode::kWidth];
    const int count = gather(0, children);
    std::size_t sizes[WideNode::kWidth] = {};
    // One child a piece, on as many cores, unless the tree is too small to be worth a thread.
    const std::size_t pieces = piece_count(std::size_t(count), binary_.size() >= kParallelNodes ? 1 : WideNode::kWidth);
    in_pieces(std::size_t(count), pieces, [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t lane = begin; lane < end; ++lane)
        if (binary_[children[lane]].count == 0) sizes[lane] = count_wide(children[lane]);
    });
    std::uint32_t first[WideNode::kWidth];
    std::size_t total = 1;
    for (int lane = 0; lane < count; ++lane) {
      first[lane] = std::uint32_t(total);
      total += sizes[lane];
    }
    nodes.resize(total);
    set_boxes(0, children, count);
    for (int lane = 0; lane < count; ++lane) {
      const BinaryNode& child = binary_[children[lane]];
      nodes[0].child[lane] = child.count > 0 ? child.first : first[lane];
      nodes[0].count[lane] = child.count;
    }
    in_pieces(std::size_t(count), pieces, [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t lane = begin; lane < end; ++lane) {
        if (binary_[children[lane]].count > 0) continue;
        std::uint32_t next = first[lane] + 1;
        widen(children[lane], first[lane], next);
      }
    });
  }

 private:
  // Node index's lanes: the boxes of its children, and every lane empty until its child is set.
  void set_boxes(std::uint32_t index, const std::uint32_t children[WideNode::kWidth], int count) {
    WideNode& wide = nodes[index];
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      const bool used = lane < count;
      for (int axis = 0; axis < 3; ++axis) {
        wide.lo[axis][lane] = used ? binary_[children[lane]].lo[axis] : kNever;
        wide.hi[axis][lane] = used ? binary_[children[lane]].hi[axis] : kNever;
      }
      wide.child[lane] = 0;
      wide.count[lane] = WideNode::kEmpty;
    }
  }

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

  static constexpr std::size_t kParallelNodes = 16384;  // binary nodes
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  const BinaryNodes& binary_;
};

}  // namespace

WideNodes widen(const BinaryNodes& binary) {
  if (binary.empty()) return {};
  Widener widener(binary);
  widener.widen_all();
  return std::move(widener.nodes);
}

}  // namespace raycast
