// The trees' counts against reference traversals written here: each walks the tree's own nodes
// by the rules its structure states (Eigen's best-first search for KdBVH, nearest-child-first
// with a stack for our BVH), counting every box and shape it tests, and must arrive at the
// same counts as closest_hit_counted and at the linear list's answer, ray for ray.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <queue>
#include <random>

#include "accel/bvh.h"
#include "accel/kdbvh.h"
#include "accel/linear_list.h"
#include "accel/ray_minimizer.h"
#include "core/next_float.h"
#include "shapes/sphere.h"

using namespace raycast;

namespace {

struct Case {
  std::vector<std::unique_ptr<Shape>> shapes;
  std::vector<Ray> rays;
};

// 60 spheres in a 20-unit cube and 400 rays from around and inside it: every other one aimed
// near a sphere's centre, the rest in any direction (no zero direction component: the
// references need no special case for rays in a slab's plane).
Case random_case() {
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> inside(-10, 10), around(-16, 16), radius(0.3, 2.5), unit(-1, 1);
  Case c;
  for (int i = 0; i < 60; ++i)
    c.shapes.push_back(std::make_unique<Sphere>(Vec3(inside(random), inside(random), inside(random)), radius(random)));
  std::uniform_int_distribution<std::size_t> sphere(0, 59);
  while (c.rays.size() < 400) {
    const Vec3 origin(around(random), around(random), around(random));
    Vec3 d(unit(random), unit(random), unit(random));
    if (c.rays.size() % 2 == 0) {
      const Box3 box = c.shapes[sphere(random)]->bounds();
      d = box.center() + 0.5 * box.sizes().x() * d - origin;
    }
    if (d.norm() < 0.1 || std::abs(d.x()) < 1e-3 || std::abs(d.y()) < 1e-3 || std::abs(d.z()) < 1e-3) continue;
    c.rays.push_back(Ray{origin, d.normalized()});
  }
  return c;
}

// Eigen's BVMinimize, written out: a queue of boxes by their lower bound, nearest first; a box is
// opened if its bound is below the best shape so far. The values are RayMinimizer's, so the test
// checks the walk, not the arithmetic. KdBvh tests the root's own box first.
TraversalCounts kdbvh_reference(const KdBvh& kdbvh, const Ray& ray) {
  using Tree = KdBvh::Tree;
  const Tree& tree = kdbvh.tree();
  TraversalCounts counts;
  RayMinimizer minimizer(ray, Interval{});
  constexpr float kNoBound = std::numeric_limits<float>::infinity();
  ++counts.box_tests;
  if (!(minimizer.minimumOnVolume(tree.getVolume(tree.getRootIndex())) < kNoBound)) return counts;
  float minimum = std::numeric_limits<float>::max();
  using Entry = std::pair<float, Tree::Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> todo;
  todo.push({0.0f, tree.getRootIndex()});
  while (!todo.empty()) {
    Tree::VolumeIterator volume = Tree::VolumeIterator(), volumes_end = Tree::VolumeIterator();
    Tree::ObjectIterator object = Tree::ObjectIterator(), objects_end = Tree::ObjectIterator();
    tree.getChildren(todo.top().second, volume, volumes_end, object, objects_end);
    todo.pop();
    for (; object != objects_end; ++object) {
      ++counts.shape_tests;
      minimum = std::min(minimum, minimizer.minimumOnObject(*object));
    }
    for (; volume != volumes_end; ++volume) {
      ++counts.box_tests;
      const float bound = minimizer.minimumOnVolume(tree.getVolume(*volume));
      if (bound < minimum) todo.push({bound, *volume});
    }
  }
  return counts;
}

// The BVH's walk, written out from bvh.h's rules: the root's box (in double, the far distance
// grown by pbrt's 1 + 2 gamma(3)), then at each node every child's box (in float: the origin
// rounded outwards, the far distance grown by 1 + 2 gamma(5), the near one shrunk by 1 - 2
// gamma(5); every ray here is within float's reach); the entered children
// nearest first, ties in lane order, the rest waiting on a stack; a waiting child is skipped once
// the best hit lies nearer than where the ray enters it. A leaf tests all its shapes; the best hit
// is the smallest t, ties to the earlier shape in the scene, and the search reaches one step past it.
struct Walk {
  double limit = std::numeric_limits<double>::infinity();
  double t = std::numeric_limits<double>::infinity();
  std::uint32_t index = 0;
  bool found = false;
};

bool reference_enters(const Ray& ray, const double lo[3], const double hi[3], double t_max, double& t_enter) {
  constexpr double kSafety =
      1 + 2 * (3 * std::numeric_limits<double>::epsilon() / 2) / (1 - 3 * std::numeric_limits<double>::epsilon() / 2);
  double t0 = 0, t1 = std::min(t_max, std::numeric_limits<double>::max());
  for (int axis = 0; axis < 3; ++axis) {
    const double inverse = 1.0 / ray.direction[axis];
    double near_t = (lo[axis] - ray.origin[axis]) * inverse, far_t = (hi[axis] - ray.origin[axis]) * inverse;
    if (near_t > far_t) std::swap(near_t, far_t);
    t0 = std::max(t0, near_t);
    t1 = std::min(t1, far_t * kSafety);
  }
  t_enter = t0;
  return t0 <= t1;
}

bool reference_enters_in_float(const Ray& ray, const float lo[3], const float hi[3], double t_max, double& t_enter) {
  constexpr float kU = std::numeric_limits<float>::epsilon() / 2;
  constexpr float kGamma5 = 5 * kU / (1 - 5 * kU);
  float t0 = 0, t1 = float_at_least(std::min(t_max, double(std::numeric_limits<float>::max())));
  for (int axis = 0; axis < 3; ++axis) {
    const double inverse = 1.0 / ray.direction[axis];
    const bool up = inverse > 0;
    const float below = float_at_most(ray.origin[axis]), above = float_at_least(ray.origin[axis]);
    // Each plane's distance moved toward its safe side: the near one nearer, the far one farther.
    const float near_t = ((up ? lo : hi)[axis] - (up ? above : below)) * float(inverse);
    const float far_t = ((up ? hi : lo)[axis] - (up ? below : above)) * float(inverse) * (1 + 2 * kGamma5);
    t0 = std::max(t0, near_t);
    t1 = std::min(t1, far_t);
  }
  const float entry = t0 * (1 - 2 * kGamma5);
  t_enter = entry;
  return entry <= t1;
}

TraversalCounts bvh_reference(const Bvh& bvh, const std::vector<std::unique_ptr<Shape>>& shapes, const Ray& ray) {
  const WideNodes& nodes = bvh.nodes();
  TraversalCounts counts;
  double root_lo[3], root_hi[3];
  for (int axis = 0; axis < 3; ++axis) {
    root_lo[axis] = std::numeric_limits<double>::infinity();
    root_hi[axis] = -std::numeric_limits<double>::infinity();
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      if (nodes[0].count[lane] == WideNode::kEmpty) continue;
      root_lo[axis] = std::min(root_lo[axis], double(nodes[0].lo[axis][lane]));
      root_hi[axis] = std::max(root_hi[axis], double(nodes[0].hi[axis][lane]));
    }
  }
  Walk best;
  double ignored = 0;
  ++counts.box_tests;
  if (!reference_enters(ray, root_lo, root_hi, best.limit, ignored)) return counts;
  struct Child {
    std::uint32_t child, count;
    double t_enter;
  };
  std::vector<Child> waiting;
  Child current{0, 0, 0};
  for (;;) {
    if (current.count == 0) {
      const WideNode& node = nodes[current.child];
      std::vector<Child> entered;
      for (int lane = 0; lane < WideNode::kWidth; ++lane) {
        if (node.count[lane] == WideNode::kEmpty) continue;
        ++counts.box_tests;
        const float lo[3] = {node.lo[0][lane], node.lo[1][lane], node.lo[2][lane]};
        const float hi[3] = {node.hi[0][lane], node.hi[1][lane], node.hi[2][lane]};
        double t_enter = 0;
        if (reference_enters_in_float(ray, lo, hi, best.limit, t_enter))
          entered.push_back({node.child[lane], node.count[lane], t_enter});
      }
      std::stable_sort(entered.begin(), entered.end(),
                       [](const Child& a, const Child& b) { return a.t_enter < b.t_enter; });
      if (!entered.empty()) {
        for (std::size_t i = entered.size() - 1; i > 0; --i) waiting.push_back(entered[i]);
        current = entered[0];
        continue;
      }
    } else {
      counts.shape_tests += current.count;
      for (std::uint32_t slot = current.child; slot < current.child + current.count; ++slot) {
        const std::uint32_t index = bvh.primitives().scene_index(slot);
        const std::optional<Hit> hit = shapes[index]->intersect(ray, Interval{kRayEpsilon, best.limit});
        if (hit && (hit->t < best.t || (best.found && hit->t == best.t && index < best.index))) {
          best.t = hit->t;
          best.limit = next_double_up(hit->t);
          best.index = index;
          best.found = true;
        }
      }
    }
    bool next = false;
    while (!waiting.empty()) {
      const Child child = waiting.back();
      waiting.pop_back();
      if (child.t_enter <= best.limit) {
        current = child;
        next = true;
        break;
      }
    }
    if (!next) return counts;
  }
}

// Runs every ray of c through tree's counted query and through reference, requiring the same
// counts and the linear list's answer; returns the totals, so that a test can check the rays
// did real work (hits, deep walks).
struct Totals {
  long long hits = 0, box_tests = 0, shape_tests = 0;
};
template <typename Reference>
Totals compare_with_reference(const Case& c, const Accelerator& tree, Reference reference) {
  const LinearList linear(c.shapes);
  Totals totals;
  for (const Ray& ray : c.rays) {
    TraversalCounts counted;
    const std::optional<SceneHit> hit = tree.closest_hit_counted(ray, Interval{}, counted);
    const TraversalCounts expected = reference(ray);
    INFO("ray from " << ray.origin.transpose() << " along " << ray.direction.transpose());
    REQUIRE(counted.box_tests == expected.box_tests);
    REQUIRE(counted.shape_tests == expected.shape_tests);
    const std::optional<SceneHit> truth = linear.closest_hit(ray, Interval{});
    REQUIRE(hit.has_value() == truth.has_value());
    if (hit) REQUIRE(hit->shape_index == truth->shape_index);
    totals.hits += hit.has_value();
    totals.box_tests += counted.box_tests;
    totals.shape_tests += counted.shape_tests;
  }
  return totals;
}

}  // namespace

TEST_CASE("Counts: KdBVH's counts equal a reference best-first traversal, ray for ray", "[accel][counts]") {
  const Case c = random_case();
  const KdBvh kdbvh(c.shapes);
  const Totals totals = compare_with_reference(c, kdbvh, [&](const Ray& ray) { return kdbvh_reference(kdbvh, ray); });
  CHECK(totals.hits > 100);                                // not only misses...
  CHECK(totals.box_tests > 3 * (long long)c.rays.size());  // ... and deep walks
}

TEST_CASE("Counts: the BVH's counts equal a reference nearest-first traversal, ray for ray", "[accel][counts]") {
  const Case c = random_case();
  const Bvh bvh(c.shapes);
  const Totals totals =
      compare_with_reference(c, bvh, [&](const Ray& ray) { return bvh_reference(bvh, c.shapes, ray); });
  CHECK(totals.hits > 100);
  CHECK(totals.shape_tests < 60LL * (long long)c.rays.size() / 3);  // far fewer than the list's
}
