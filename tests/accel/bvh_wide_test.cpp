// The wide tree of a binary one: against the plainest widening there is, written here, one
// thread and one node at a time, on a tree large enough that widen() shares the work among
// threads. Both must give the same nodes in the same order, bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>

#include "accel/bvh_build.h"
#include "accel/bvh_wide.h"
#include "core/next_float.h"
#include "shapes/sphere.h"

using namespace raycast;

namespace {

double surface(const BinaryNode& node) {
  const double x = node.hi[0] - node.lo[0], y = node.hi[1] - node.lo[1], z = node.hi[2] - node.lo[2];
  return 2 * (x * y + y * z + z * x);
}

// The widening bvh_wide.h describes: a node's two children, then, while fewer than four, the
// interior child of largest surface opened into its own two; nodes appended depth first.
class PlainWidening {
 public:
  explicit PlainWidening(const BinaryNodes& binary) : binary_(binary) {
    if (!binary.empty()) add(0);
  }
  WideNodes nodes;

 private:
  std::uint32_t add(std::uint32_t node) {
    std::vector<std::uint32_t> children;
    if (binary_[node].count > 0) {
      children = {node};
    } else {
      children = {binary_[node].first, binary_[node].first + 1};
    }
    while (children.size() < std::size_t(WideNode::kWidth)) {
      int largest = -1;
      for (int i = 0; i < int(children.size()); ++i)
        if (binary_[children[i]].count == 0 &&
            (largest < 0 || surface(binary_[children[i]]) > surface(binary_[children[largest]])))
          largest = i;
      if (largest < 0) break;
      const std::uint32_t opened = children[largest];
      children[largest] = binary_[opened].first;
      children.push_back(binary_[opened].first + 1);
    }
    const std::uint32_t index = std::uint32_t(nodes.size());
    nodes.emplace_back();
    const float never = std::numeric_limits<float>::infinity();
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      const bool used = lane < int(children.size());
      for (int axis = 0; axis < 3; ++axis) {
        nodes[index].lo[axis][lane] = used ? float_at_most(binary_[children[lane]].lo[axis]) : never;
        nodes[index].hi[axis][lane] = used ? float_at_least(binary_[children[lane]].hi[axis]) : never;
      }
      nodes[index].child[lane] = 0;
      nodes[index].count[lane] = WideNode::kEmpty;
    }
    for (int lane = 0; lane < int(children.size()); ++lane) {
      const BinaryNode& child = binary_[children[lane]];
      const std::uint32_t wide = child.count > 0 ? child.first : add(children[lane]);
      nodes[index].child[lane] = wide;
      nodes[index].count[lane] = child.count;
    }
    return index;
  }

  const BinaryNodes& binary_;
};

bool same_bits(const WideNode& a, const WideNode& b) {
  return std::memcmp(a.lo, b.lo, sizeof a.lo) == 0 && std::memcmp(a.hi, b.hi, sizeof a.hi) == 0 &&
         std::memcmp(a.child, b.child, sizeof a.child) == 0 && std::memcmp(a.count, b.count, sizeof a.count) == 0;
}

}  // namespace

TEST_CASE("BVH widening: a large tree, widened on every core, is the plain one-thread widening", "[accel][bvh]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coordinate(-50, 50), radius(0.01, 1);
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 12000; ++i)
    shapes.push_back(std::make_unique<Sphere>(Vec3(coordinate(rng), coordinate(rng), coordinate(rng)), radius(rng)));
  // One shape a leaf: 2n - 1 binary nodes, past the size from which the widening is shared.
  const BvhBuild build = build_bvh(shapes, 1);
  REQUIRE(build.nodes.size() == 2 * shapes.size() - 1);

  const WideNodes wide = widen(build.nodes);
  const WideNodes expected = PlainWidening(build.nodes).nodes;
  REQUIRE(wide.size() == expected.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < wide.size(); ++i) differ += !same_bits(wide[i], expected[i]);
  CHECK(differ == 0);
}

TEST_CASE("BVH widening: no tree widens to none, and a lone leaf to one node with one lane", "[accel][bvh]") {
  CHECK(widen(BinaryNodes{}).empty());
  std::vector<std::unique_ptr<Shape>> one;
  one.push_back(std::make_unique<Sphere>(Vec3(1, 2, 3), 0.5));
  const BvhBuild build = build_bvh(one, 1);
  const WideNodes wide = widen(build.nodes);
  REQUIRE(wide.size() == 1);
  CHECK(same_bits(wide[0], PlainWidening(build.nodes).nodes[0]));
  CHECK(wide[0].count[0] == 1);
  CHECK(wide[0].count[1] == WideNode::kEmpty);
}

TEST_CASE("BVH widening: a leaf's float box holds its binary box and is at most one float step wider", "[accel][bvh]") {
  // Coordinates of every size, so that most planes fall between two floats.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1), exponent(-3, 4);
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 3000; ++i) {
    const double scale = std::pow(10.0, exponent(rng));
    shapes.push_back(std::make_unique<Sphere>(Vec3(unit(rng), unit(rng), unit(rng)) * scale, 0.01 * scale));
  }
  const BvhBuild build = build_bvh(shapes, 4);
  std::map<std::uint32_t, const BinaryNode*> leaf_by_first_slot;
  for (std::vector<std::uint32_t> waiting{0}; !waiting.empty();) {
    const BinaryNode& node = build.nodes[waiting.back()];
    waiting.pop_back();
    if (node.count > 0) {
      leaf_by_first_slot[node.first] = &node;
    } else {
      waiting.push_back(node.first);
      waiting.push_back(node.first + 1);
    }
  }
  const WideNodes wide = widen(build.nodes);
  std::size_t leaves = 0, off = 0;
  const double up = std::numeric_limits<float>::infinity();
  for (const WideNode& node : wide)
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      if (node.count[lane] == 0 || node.count[lane] == WideNode::kEmpty) continue;
      ++leaves;
      const BinaryNode& binary = *leaf_by_first_slot.at(node.child[lane]);
      for (int axis = 0; axis < 3; ++axis) {
        const float lo = node.lo[axis][lane], hi = node.hi[axis][lane];
        off += !(lo <= binary.lo[axis] && std::nextafter(lo, float(up)) > binary.lo[axis]);
        off += !(hi >= binary.hi[axis] && std::nextafter(hi, -float(up)) < binary.hi[axis]);
      }
    }
  CHECK(leaves == leaf_by_first_slot.size());
  CHECK(off == 0);
}
