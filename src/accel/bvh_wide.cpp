#include "accel/bvh_wide.h"

#include <algorithm>
#include <atomic>
#include <limits>

#include "accel/build_threads.h"
#include "core/next_float.h"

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

  // What gather() found for one wide node.
  struct Gathered {
    std::uint32_t children[WideNode::kWidth];
    int count;
  };

  // The children of every wide node that widen(node) makes, appended to gathered in the order
  // widen() then takes them, so that each node is gathered once. Done first, so that the array is
  // allocated once at its real size, gathered's (a guess would leave unused room, growing it
  // would copy it).
  void gather_all(std::uint32_t node, std::vector<Gathered>& gathered) const {
    const std::size_t at = gathered.size();
    gathered.emplace_back();
    gathered[at].count = gather(node, gathered[at].children);
    for (int lane = 0; lane < gathered[at].count; ++lane) {
      const std::uint32_t child = gathered[at].children[lane];
      if (binary_[child].count == 0) gather_all(child, gathered);
    }
  }

  // Writes the wide node standing for the binary node that gathered[0] was gathered for at index,
  // and everything below it from next on, each child's nodes straight after it: the order one
  // depth-first walk would give (gather_all's). Moves gathered past the nodes written.
  void widen(const Gathered*& gathered, std::uint32_t index, std::uint32_t& next) {
    const Gathered& node = *gathered++;
    set_boxes(index, node.children, node.count);
    for (int lane = 0; lane < node.count; ++lane) {
      const BinaryNode& child = binary_[node.children[lane]];
      std::uint32_t wide_child = child.first;
      if (child.count == 0) {
        wide_child = next++;
        widen(gathered, wide_child, next);
      }
      nodes[index].child[lane] = wide_child;
      nodes[index].count[lane] = child.count;
    }
  }

  // The whole tree. The subtrees kSharedLevels wide levels down (up to 8^2 = 64) are counted, then
  // widened, side by side, each taken by the next free thread, so that a lopsided tree is still
  // shared out evenly; each goes where the one-thread walk puts it, and the levels above them are
  // written around them.
  void widen_all() {
    std::vector<Subtree> subtrees;
    collect(0, 0, subtrees);
    const int threads = binary_.size() >= kParallelNodes ? build_threads() : 1;
    // Room for a quarter of a subtree's share of the binary nodes, made at once: more than the wide
    // nodes it makes (one for seven interior nodes or so), and no growth from nothing, whose
    // small early blocks would stay in the threads' malloc caches once freed.
    const std::size_t room = binary_.size() / (4 * std::max<std::size_t>(1, subtrees.size())) + 64;
    for_each_subtree(subtrees, threads, [&](Subtree& subtree) {
      subtree.gathered.reserve(room);
      gather_all(subtree.binary, subtree.gathered);
    });
    std::uint32_t next = 1;
    std::size_t cursor = 0;
    place(0, 0, 0, next, subtrees, cursor, false);  // counts only
    nodes.resize(next);
    next = 1;
    cursor = 0;
    place(0, 0, 0, next, subtrees, cursor, true);
    for_each_subtree(subtrees, threads, [&](Subtree& subtree) {
      std::uint32_t after = subtree.index + 1;
      const Gathered* gathered = subtree.gathered.data();
      widen(gathered, subtree.index, after);
      subtree.gathered = {};
    });
  }

 private:
  static constexpr int kSharedLevels = 2;

  struct Subtree {
    std::uint32_t binary;            // the binary node it stands for
    std::uint32_t index;             // where its wide root goes
    std::vector<Gathered> gathered;  // its wide nodes' children, in the order widen() writes them
  };

  // The binary nodes of the subtrees kSharedLevels wide levels below node (at level), in the order
  // of a depth-first walk.
  void collect(std::uint32_t node, int level, std::vector<Subtree>& out) const {
    if (level == kSharedLevels) {
      out.push_back({node, 0, {}});
      return;
    }
    std::uint32_t children[WideNode::kWidth];
    const int count = gather(node, children);
    for (int lane = 0; lane < count; ++lane)
      if (binary_[children[lane]].count == 0) collect(children[lane], level + 1, out);
  }

  // The levels above the subtrees, as widen() would walk them: each node at index (written when
  // write), each interior child's at next, a subtree's root where its gathered nodes say. The subtrees
  // come in collect()'s order.
  void place(std::uint32_t node, int level, std::uint32_t index, std::uint32_t& next, std::vector<Subtree>& subtrees,
             std::size_t& cursor, bool write) {
    std::uint32_t children[WideNode::kWidth];
    const int count = gather(node, children);
    if (write) set_boxes(index, children, count);
    for (int lane = 0; lane < count; ++lane) {
      const BinaryNode& child = binary_[children[lane]];
      std::uint32_t wide_child = child.first;
      if (child.count == 0 && level + 1 == kSharedLevels) {
        Subtree& subtree = subtrees[cursor++];
        subtree.index = wide_child = next;
        next += std::uint32_t(subtree.gathered.size());
      } else if (child.count == 0) {
        wide_child = next++;
        place(children[lane], level + 1, wide_child, next, subtrees, cursor, write);
      }
      if (write) {
        nodes[index].child[lane] = wide_child;
        nodes[index].count[lane] = child.count;
      }
    }
  }

  // work(subtree) for each, on threads threads, each taking the next one left.
  template <typename Work>
  static void for_each_subtree(std::vector<Subtree>& subtrees, int threads, const Work& work) {
    std::atomic<std::size_t> next{0};
    BuildPool::shared().run(threads, [&](int) {
      for (std::size_t k = next++; k < subtrees.size(); k = next++) work(subtrees[k]);
    });
  }

  // Node index's lanes: the boxes of its children, and every lane empty until its child is set.
  void set_boxes(std::uint32_t index, const std::uint32_t children[WideNode::kWidth], int count) {
    WideNode& wide = nodes[index];
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      float lo[4] = {kNever, kNever, kNever, 0}, hi[4] = {kNever, kNever, kNever, 0};
      if (lane < count) {
        _mm_storeu_ps(lo, floats_outwards(load_xyz(binary_[children[lane]].lo), false));
        _mm_storeu_ps(hi, floats_outwards(load_xyz(binary_[children[lane]].hi), true));
      }
      for (int axis = 0; axis < 3; ++axis) {
        wide.lo[axis][lane] = lo[axis];
        wide.hi[axis][lane] = hi[axis];
      }
      wide.child[lane] = 0;
      wide.count[lane] = WideNode::kEmpty;
    }
  }

  // The children of the wide node for binary node `node`: its own two children (itself when the
  // whole tree is one leaf), then, while fewer than eight, the interior child with the largest
  // surface area (the one rays enter most often) opened into its two. Returns how many.
  int gather(std::uint32_t node, std::uint32_t children[WideNode::kWidth]) const {
    // Each interior child's area once, as it is gathered (leaves are never opened).
    double areas[WideNode::kWidth];
    bool interior[WideNode::kWidth];
    int count = 0;
    const auto add = [&](int at, std::uint32_t child) {
      children[at] = child;
      interior[at] = binary_[child].count == 0;
      if (interior[at]) areas[at] = area(binary_[child]);
    };
    if (binary_[node].count > 0) {
      children[count] = node;
      interior[count++] = false;
    } else {
      add(count++, binary_[node].first);
      add(count++, binary_[node].first + 1);
    }
    while (count < WideNode::kWidth) {
      int largest = -1;
      for (int i = 0; i < count; ++i)
        if (interior[i] && (largest < 0 || areas[i] > areas[largest])) largest = i;
      if (largest < 0) break;
      const std::uint32_t opened = children[largest];
      add(largest, binary_[opened].first);
      add(count++, binary_[opened].first + 1);
    }
    return count;
  }

  static constexpr std::size_t kParallelNodes = 16384;  // binary nodes
  static constexpr float kNever = std::numeric_limits<float>::infinity();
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
