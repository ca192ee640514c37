#include "accel/bvh.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <utility>

#include "accel/bvh_build.h"
#include "accel/packed_primitives_loop.h"
#include "accel/ray_walk.h"
#include "core/simd_clones.h"

#if !defined(__clang__)
#include <immintrin.h>  // declares the compares and movemasks that the bits functions use
#endif

namespace raycast {
namespace {

// A wide tree is no deeper than its binary tree (kMaxDepth 60), and each node visited leaves at
// most all but one of its children waiting.
constexpr int kStackSize = (WideNode::kWidth - 1) * 64;
// pbrt's 1 + 2 gamma(3): the slab distances carry at most three roundings each, so growing the
// far distance by this much never lets a box the ray really crosses look missed.
constexpr double kSlabSafety =
    1 + 2 * (3 * std::numeric_limits<double>::epsilon() / 2) / (1 - 3 * std::numeric_limits<double>::epsilon() / 2);

// Eight doubles side by side: a wide node's children, or a packet's rays (one AVX-512 register,
// two AVX2 ones, four SSE2 ones). And eight floats (one AVX2 register, two SSE2 ones).
constexpr int kWideLanes = WideNode::kWidth;
typedef double WideLanes __attribute__((vector_size(kWideLanes * sizeof(double))));
typedef long WideMask __attribute__((vector_size(kWideLanes * sizeof(long))));
typedef float WideFloats __attribute__((vector_size(kWideLanes * sizeof(float))));
typedef int WideFloatMask __attribute__((vector_size(kWideLanes * sizeof(int))));

// A ray's walk and a packet's frustum test a node's boxes in float, against a float copy of the
// ray (TraversalRay's, PacketRays'): each distance
// then carries at most four roundings relative to the ray's own (the origin's gap to a plane, 1 / d
// in double and then in float, their product; the origin is rounded outwards, see
// TraversalRay), and its safety factor one more, so pbrt's argument with gamma(5) bounds them:
// far distances grown by 1 + 2 gamma(5) and near ones shrunk by 1 - 2 gamma(5) (as floats,
// 1 + 10 u and 1 - 10 u) bracket the true ones. A box the ray really enters within [0, t_max] is
// then entered, at a t no later than the truth, so it is skipped only when the best hit is nearer.
constexpr float kFloatGamma5 =
    5 * (std::numeric_limits<float>::epsilon() / 2) / (1 - 5 * (std::numeric_limits<float>::epsilon() / 2));
constexpr float kFloatFarSafety = 1 + 2 * kFloatGamma5;
constexpr float kFloatNearSafety = 1 - 2 * kFloatGamma5;
// Where every distance that matters stays in float's range: rays from within it, through trees
// within it (a ray's hit lies at most 2^102 away), each 1 / d a float (+-inf for a zero component,
// as in double). Other rays (a direction component under 3e-39 but not 0, a scene beyond 1e30)
// keep the double test.
constexpr double kFloatReach = 0x1p100;

// Whether a float walk may take a ray on axis: its origin and the tree within kFloatReach, and its
// 1 / d a float (infinite, or at most float's largest).
inline bool float_walk_takes(double origin, double inverse, const Box3& root_box, int axis) {
  return (std::isinf(inverse) || std::abs(inverse) <= std::numeric_limits<float>::max()) &&
         std::abs(origin) <= kFloatReach && root_box.min()[axis] >= -kFloatReach && root_box.max()[axis] <= kFloatReach;
}

// A float walk's origin on one axis, in every lane: rounded to floats whichever way keeps the
// near planes' distances no larger and the far planes' no smaller (down: the ray runs down the
// axis, so its near planes are the boxes' hi).
inline void float_origins(double origin, bool down, WideFloats& near, WideFloats& far) {
  const float lower = float_at_most(origin), upper = float_at_least(origin);
  near = WideFloats{} + (down ? lower : upper);
  far = WideFloats{} + (down ? upper : lower);
}
static_assert(kWideLanes == 2 * kLanes, "a wide mask is read as two halves of four lanes");

// Where in a node an axis's planes lie that a ray meets first (near: its lo planes where the ray
// runs up the axis, its hi where down) and last (far).
inline void place_planes(int axis, bool down, std::size_t& near, std::size_t& far) {
  const std::size_t lo = offsetof(WideNode, lo) + std::size_t(axis) * sizeof(WideNode::lo[0]);
  const std::size_t hi = offsetof(WideNode, hi) + std::size_t(axis) * sizeof(WideNode::hi[0]);
  near = down ? hi : lo;
  far = down ? lo : hi;
}

// What the traversal knows of its ray, computed once, each number in every lane.
struct TraversalRay {
  Lanes origin[3], direction[3];   // for the leaves' kernels, four shapes at a time
  WideLanes box_origin[3];         // for a node's eight boxes
  WideLanes inverse_direction[3];  // 1 / d per axis: +-inf for a zero component
  // Per axis, where in a node the planes the ray meets first lie (its lo where the ray runs up
  // the axis, its hi where down, by the sign of 1 / d), and the others.
  std::size_t near_planes[3], far_planes[3];
  // The float test's ray (when in_float): 1 / d, and the origin rounded to floats outwards, the
  // way that moves each plane's distance toward its side's safe end: nearer for the near planes,
  // farther for the far ones.
  bool in_float;
  WideFloats near_origin[3], far_origin[3], float_inverse[3];
};

// One axis of pbrt's slab test: [t0, t1] narrowed to where the ray lies between the planes lo and
// hi of that axis (a NaN from a ray lying in a face plane never wins a comparison, so that slab
// does not narrow it). For one box (T double) or several side by side (lanes of boxes or of
// rays): the same operations in the same order, so every lane decides as a one-box test would.
// The planes may also be plain doubles against lanes of rays (the packet traversal): each lane then
// takes the same number, as a broadcast, with no arithmetic.
template <typename T, typename Plane>
inline void narrow_to_slab(const Plane& lo, const Plane& hi, const T& origin, const T& inverse_direction, T& t0,
                           T& t1) {
  const T t_lo = (lo - origin) * inverse_direction;
  const T t_hi = (hi - origin) * inverse_direction;
  const auto swapped = t_lo > t_hi;
  const T t_near = swapped ? t_hi : t_lo;
  const T t_far = (swapped ? t_lo : t_hi) * kSlabSafety;
  t0 = t_near > t0 ? t_near : t0;
  t1 = t_far < t1 ? t_far : t1;
}

// The same for a ray whose octant tells its near and far planes on the axis, given them less its
// origin: no swap, and nothing else changes but where a NaN slab lands (it enters the box).
template <typename T, typename Gap>
inline void narrow_to_ordered_slab(const Gap& near_gap, const Gap& far_gap, const T& inverse_direction, T& t0, T& t1) {
  const T t_near = near_gap * inverse_direction;
  const T t_far = far_gap * inverse_direction * kSlabSafety;
  t0 = t_near > t0 ? t_near : t0;
  t1 = t_far < t1 ? t_far : t1;
}

// The ABI warnings below are for calls that pass a wide vector by value: these are all inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// One bit per lane where a <= b: AVX-512 compares into a mask register (GCC's generic vectors
// would spread the mask into a vector and read it back through four movemasks), AVX2 reads each
// half in one movemask, plain x86-64 each quarter in an SSE2 one. The same IEEE comparison.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned less_equal_bits(const WideLanes& a, const WideLanes& b) {
#if !defined(__clang__)
  if constexpr (kBuild == Bvh::Build::kAvx512)
    return __builtin_ia32_cmppd512_mask(a, b, _CMP_LE_OQ, 0xff, _MM_FROUND_CUR_DIRECTION);
  if constexpr (kBuild == Bvh::Build::kAvx2) {
    const WideMask mask = a <= b;
    __v4df halves[2];
    std::memcpy(halves, &mask, sizeof halves);
    return unsigned(__builtin_ia32_movmskpd256(halves[0])) | unsigned(__builtin_ia32_movmskpd256(halves[1])) << kLanes;
  }
#endif
  const WideMask mask = a <= b;
  LaneMask halves[2];
  std::memcpy(halves, &mask, sizeof halves);
  return lane_bits(halves[0]) | lane_bits(halves[1]) << kLanes;
}

// The same for eight floats: one compare into a mask register on AVX-512, one movemask on
// AVX2, two SSE2 ones on plain x86-64.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned less_equal_bits(const WideFloats& a, const WideFloats& b) {
#if !defined(__clang__)
  if constexpr (kBuild == Bvh::Build::kAvx512)
    // (The builtin's eight bits, without whatever its register holds above them.)
    return unsigned(static_cast<__mmask8>(__builtin_ia32_cmpps256_mask(a, b, _CMP_LE_OQ, 0xff)));
  if constexpr (kBuild == Bvh::Build::kAvx2) return unsigned(__builtin_ia32_movmskps256(__v8sf(a <= b)));
#endif
  const WideFloatMask mask = a <= b;
  __m128 halves[2];
  std::memcpy(halves, &mask, sizeof halves);
  return unsigned(_mm_movemask_ps(halves[0])) | unsigned(_mm_movemask_ps(halves[1])) << kLanes;
}

// A node's eight float planes of one side and axis as doubles, exactly: one conversion from
// memory on AVX-512, two on AVX2 (GCC's generic conversion goes through half-width ones and
// merges them).
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) void load_planes(WideLanes& planes, const float* from) {
#if !defined(__clang__)
  if constexpr (kBuild == Bvh::Build::kAvx512) {
    __v8sf floats;
    std::memcpy(&floats, from, sizeof floats);
    planes = WideLanes(__builtin_ia32_cvtps2pd512_mask(floats, __v8df{}, 0xff, _MM_FROUND_CUR_DIRECTION));
    return;
  }
  if constexpr (kBuild == Bvh::Build::kAvx2) {
    __v4sf floats[2];
    std::memcpy(floats, from, sizeof floats);
    const __v4df halves[2] = {__builtin_ia32_cvtps2pd256(floats[0]), __builtin_ia32_cvtps2pd256(floats[1])};
    std::memcpy(&planes, halves, sizeof planes);
    return;
  }
#endif
  WideFloats floats;
  std::memcpy(&floats, from, sizeof floats);
  planes = __builtin_convertvector(floats, WideLanes);
}

#pragma GCC diagnostic pop

// Which of node's eight boxes the ray enters within [0, t_max], and where: the slab test in
// eight lanes at once, each axis's near planes first.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned enter_children(const TraversalRay& r, const WideNode& node, double t_max,
                                                              WideLanes& t_enter) {
  // The far end at most the largest finite float or double: a box entered at t = +inf (an empty
  // lane, or a ray parallel to a slab outside it) is missed even while the query is open to +inf.
  const char* bytes = reinterpret_cast<const char*>(&node);
  if (r.in_float) {
    WideFloats t0 = WideFloats{} + 0.0f,
               t1 = WideFloats{} + float_at_least(std::min(t_max, double(std::numeric_limits<float>::max())));
    for (int axis = 0; axis < 3; ++axis) {
      WideFloats near, far;
      std::memcpy(&near, bytes + r.near_planes[axis], sizeof near);
      std::memcpy(&far, bytes + r.far_planes[axis], sizeof far);
      const WideFloats t_near = (near - r.near_origin[axis]) * r.float_inverse[axis];
      const WideFloats t_far = (far - r.far_origin[axis]) * r.float_inverse[axis] * kFloatFarSafety;
      t0 = t_near > t0 ? t_near : t0;  // a NaN (0 x inf: the ray in a plane of the slab) leaves it open
      t1 = t_far < t1 ? t_far : t1;
    }
    const WideFloats t_near = t0 * kFloatNearSafety;
    t_enter = __builtin_convertvector(t_near, WideLanes);
    return less_equal_bits<kBuild>(t_near, t1);
  }
  WideLanes t0 = WideLanes{} + 0.0, t1 = WideLanes{} + std::min(t_max, std::numeric_limits<double>::max());
  for (int axis = 0; axis < 3; ++axis) {
    WideLanes near, far;
    load_planes<kBuild>(near, reinterpret_cast<const float*>(bytes + r.near_planes[axis]));
    load_planes<kBuild>(far, reinterpret_cast<const float*>(bytes + r.far_planes[axis]));
    narrow_to_ordered_slab(near - r.box_origin[axis], far - r.box_origin[axis], r.inverse_direction[axis], t0, t1);
  }
  t_enter = t0;
  return less_equal_bits<kBuild>(t0, t1);
}

// Whether the ray enters box within [0, t_max]: enter_children's arithmetic for one box (the
// same far-distance safety, the same finite far end), so that the root's box never misses a
// ray that one of its children's boxes would take.
bool enters_box(const Ray& ray, const Vec3& inverse_direction, const Box3& box, double t_max, double& t_enter) {
  double t0 = 0.0, t1 = std::min(t_max, std::numeric_limits<double>::max());
  for (int axis = 0; axis < 3; ++axis)
    narrow_to_slab(box.min()[axis], box.max()[axis], ray.origin[axis], inverse_direction[axis], t0, t1);
  t_enter = t0;
  return t0 <= t1;
}

// The box of one of node's children, world space.
Box3 lane_box(const WideNode& node, int lane) {
  return Box3(Vec3(node.lo[0][lane], node.lo[1][lane], node.lo[2][lane]),
              Vec3(node.hi[0][lane], node.hi[1][lane], node.hi[2][lane]));
}

// A child waiting on the stack: a wide node (count 0) or a leaf's slots.
struct Pending {
  std::uint32_t child;
  std::uint32_t count;
  double t_enter;  // where the ray enters its box: skipped once the best hit is nearer
};

double best_t(const ClosestSoFar& best) { return best.found ? best.t : std::numeric_limits<double>::infinity(); }

// What the traversal tells as it goes: nothing (closest_hit), the number of its tests (the cost
// image's counted query), or each test in order (the inspector's walk, which counts them by the
// same code).
struct NoTraversalObserver : NoShapeObserver {
  void root_tested(const Box3& /*box*/, bool /*entered*/, double /*t_enter*/, const ClosestSoFar& /*best*/) {}
  void children_tested(const WideNode& /*node*/, unsigned /*entered*/, const WideLanes& /*t_enter*/,
                       const ClosestSoFar& /*best*/) {}
  void visiting(const Pending& /*pending*/) {}
  void passed_over(const Pending& /*pending*/, const ClosestSoFar& /*best*/) {}
};

struct CountingObserver : NoTraversalObserver {
  explicit CountingObserver(TraversalCounts& into) : counts(into) {}
  void root_tested(const Box3& /*box*/, bool /*entered*/, double /*t_enter*/, const ClosestSoFar& /*best*/) {
    ++counts.box_tests;
  }
  void children_tested(const WideNode& node, unsigned /*entered*/, const WideLanes& /*t_enter*/,
                       const ClosestSoFar& /*best*/) {
    for (int lane = 0; lane < WideNode::kWidth; ++lane) counts.box_tests += node.count[lane] != WideNode::kEmpty;
  }
  void visiting(const Pending& pending) { counts.shape_tests += pending.count; }  // a leaf tests its shapes
  TraversalCounts& counts;
};

// Every box and shape tested, into a walk. A box the ray enters waits (on the stack, or as the
// next to visit) until it is visited, opened, or passed over, skipped.
class WalkingObserver : public CountingObserver {
 public:
  static constexpr bool kWatches = true;
  explicit WalkingObserver(RayWalk& walk) : CountingObserver(walk.counts), recorder_(walk) {}

  void root_tested(const Box3& box, bool entered, double t_enter, const ClosestSoFar& best) {
    CountingObserver::root_tested(box, entered, t_enter, best);
    const std::size_t step = recorder_.add_box(box, 0, entered ? t_enter : kNoT, best_t(best));
    if (entered) waiting_[key(Pending{0, 0, t_enter})] = {step, 0};
  }
  void children_tested(const WideNode& node, unsigned entered, const WideLanes& t_enter, const ClosestSoFar& best) {
    CountingObserver::children_tested(node, entered, t_enter, best);
    for (int lane = 0; lane < WideNode::kWidth; ++lane) {
      if (node.count[lane] == WideNode::kEmpty) continue;
      const bool in = (entered >> lane) & 1;
      const std::size_t step =
          recorder_.add_box(lane_box(node, lane), level_ + 1, in ? t_enter[lane] : kNoT, best_t(best));
      if (in) waiting_[key(Pending{node.child[lane], node.count[lane], 0})] = {step, level_ + 1};
    }
  }
  void visiting(const Pending& pending) {
    CountingObserver::visiting(pending);
    const auto found = waiting_.find(key(pending));
    if (found == waiting_.end()) return;
    recorder_.opened(found->second.step);
    level_ = found->second.level;
    waiting_.erase(found);
  }
  void passed_over(const Pending& pending, const ClosestSoFar& best) {
    const auto found = waiting_.find(key(pending));
    if (found == waiting_.end()) return;
    recorder_.skipped(found->second.step, best_t(best));
    waiting_.erase(found);
  }
  void tested(std::uint32_t scene_index, bool took, double t, double best_before) {
    recorder_.add_shape(scene_index, took, t, best_before);
  }

 private:
  struct Waiting {
    std::size_t step;
    int level;
  };
  // A child of the tree once per walk: a node by its index, a leaf by its slots.
  static std::uint64_t key(const Pending& pending) { return std::uint64_t(pending.count) << 32 | pending.child; }

  WalkRecorder recorder_;
  std::unordered_map<std::uint64_t, Waiting> waiting_;
  int level_ = 0;  // the level of the box being visited
};

// The traversal itself, written once and told to an observer: the uncounted, counted and walked
// queries are instantiations of it, so the uncounted one carries no counting at all and the
// walk's tests are the counted query's.
// The root's own box is tested first, with the reciprocals the traversal needs anyway, so that
// a ray that misses the whole scene makes one box test, not one per child of the root.
template <Bvh::Build kBuild, typename Observer>
inline __attribute__((always_inline)) void traverse(const WideNodes& nodes, const Box3& root_box,
                                                    const PackedPrimitives& primitives, const Ray& ray,
                                                    ClosestSoFar& best, Observer& observer) {
  // Ray::inverse_direction's three divisions as one of four lanes: the same quotients.
  const Lanes quotients = 1.0 / Lanes{ray.direction.x(), ray.direction.y(), ray.direction.z(), 1.0};
  const Vec3 inverse(quotients[0], quotients[1], quotients[2]);
  double root_enter = 0;
  const bool enters_root = enters_box(ray, inverse, root_box, best.search_limit(), root_enter);
  observer.root_tested(root_box, enters_root, root_enter, best);
  if (!enters_root) return;
  TraversalRay r;
  for (int axis = 0; axis < 3; ++axis) {
    r.origin[axis] = Lanes{} + ray.origin[axis];
    r.direction[axis] = Lanes{} + ray.direction[axis];
    r.box_origin[axis] = WideLanes{} + ray.origin[axis];
    r.inverse_direction[axis] = WideLanes{} + inverse[axis];
    place_planes(axis, std::signbit(inverse[axis]), r.near_planes[axis], r.far_planes[axis]);
  }
  r.in_float = true;
  for (int axis = 0; axis < 3; ++axis) {
    const bool takes = float_walk_takes(ray.origin[axis], inverse[axis], root_box, axis);
    float_origins(ray.origin[axis], std::signbit(inverse[axis]), r.near_origin[axis], r.far_origin[axis]);
    r.float_inverse[axis] = WideFloats{} + (takes ? float(inverse[axis]) : 0.0f);  // defined where it fits
    r.in_float = r.in_float && takes;
  }
  Pending stack[kStackSize];
  int depth = 0;
  Pending current{0, 0, 0};  // the root node
  for (;;) {
    observer.visiting(current);
    if (current.count == 0) {
      const WideNode& node = nodes[current.child];
      WideLanes t_enter;
      unsigned entered = enter_children<kBuild>(r, node, best.search_limit(), t_enter);
      observer.children_tested(node, entered, t_enter, best);
      if (entered != 0) {
        // The entered children, nearest first (ties in lane order); the nearest is visited next
        // and the others wait, the farthest deepest in the stack. One or two entered children
        // are the common case and take the short way.
        const int first_lane = __builtin_ctz(entered);
        entered &= entered - 1;
        current = Pending{node.child[first_lane], node.count[first_lane], t_enter[first_lane]};
        if (entered == 0) continue;
        const int second_lane = __builtin_ctz(entered);
        entered &= entered - 1;
        Pending second{node.child[second_lane], node.count[second_lane], t_enter[second_lane]};
        if (second.t_enter < current.t_enter) std::swap(second, current);
        if (entered == 0) {
          stack[depth++] = second;
          continue;
        }
        Pending order[WideNode::kWidth] = {current, second};
        int entered_count = 2;
        for (; entered != 0; entered &= entered - 1) {
          const int lane = __builtin_ctz(entered);
          const Pending child{node.child[lane], node.count[lane], t_enter[lane]};
          int at = entered_count++;
          for (; at > 0 && order[at - 1].t_enter > child.t_enter; --at) order[at] = order[at - 1];
          order[at] = child;
        }
        for (int i = entered_count - 1; i > 0; --i) stack[depth++] = order[i];
        current = order[0];
        continue;
      }
    } else {
      primitives.closest_in_range_of_ray(ray, inverse, r.origin, r.direction, current.child, current.count, best,
                                         observer);
    }
    // Next: the nearest waiting child that can still hold the answer.
    bool found_next = false;
    while (depth > 0) {
      const Pending next = stack[--depth];
      if (next.t_enter <= best.search_limit()) {
        current = next;
        found_next = true;
        break;
      }
      observer.passed_over(next, best);
    }
    if (!found_next) return;
  }
}

constexpr int kPacketRays = PackedPrimitives::kMaxPacket;
static_assert(kPacketRays == kWideLanes, "a packet's rays take a wide vector's lanes");
using PacketLanes = WideLanes;

// What the packet traversal knows of its rays, one lane each (lanes past the packet's rays copy
// ray 0's and are never active, so when the rays share their origin every lane of origin is it).
struct PacketRays {
  PacketLanes origin[3];
  PacketLanes inverse_direction[3];
  PacketLanes limit;  // each ray's best.search_limit(), refreshed after every leaf
  // When the rays share their origin and run the same way on every axis (a tile of primary
  // rays, nearly always): where in a node the planes they all meet first lie, and the others
  // (as TraversalRay's).
  std::size_t near_planes[3], far_planes[3];
  WideLanes least_inverse[3], most_inverse[3];  // the smallest and the largest 1 / d per axis
  double largest_limit;                         // of limit's lanes, kept up to date
  // The frustum's walk in float (when in_float), as the one-ray walk's (TraversalRay): the shared
  // origin rounded outwards per axis, the extreme 1 / d and each ray's, and each limit rounded up.
  bool in_float;
  WideFloats near_origin[3], far_origin[3];
  WideFloats float_least_inverse[3], float_most_inverse[3], float_inverse[3];
  WideFloats float_limit;
};

// Each lane of limits (positive, or +inf) as the least float at least it, at most float's largest.
inline __attribute__((always_inline)) void float_limits(const WideLanes& limits, WideFloats& rounded) {
  const WideLanes clamped = limits < double(std::numeric_limits<float>::max())
                                ? limits
                                : WideLanes{} + double(std::numeric_limits<float>::max());
  const WideFloats nearest = __builtin_convertvector(clamped, WideFloats);
  const WideFloatMask below =
      __builtin_convertvector(__builtin_convertvector(nearest, WideLanes) < clamped, WideFloatMask);
  WideFloatMask bits;
  std::memcpy(&bits, &nearest, sizeof bits);
  bits -= below;  // one step up where the nearest float lies below (a positive float's next)
  std::memcpy(&rounded, &bits, sizeof rounded);
}

// Which of the packet's active rays enter a box within [0, their limit], and where: narrow(axis,
// t0, t1) narrows each ray's lane to the box's slab on that axis (the far end starts at most the
// largest finite double, as enter_children's).
template <Bvh::Build kBuild, typename Narrow>
inline __attribute__((always_inline)) unsigned packet_enters_by(const PacketRays& r, unsigned active,
                                                                PacketLanes& t_enter, const Narrow& narrow) {
  PacketLanes t0 = PacketLanes{} + 0.0;
  PacketLanes t1 =
      r.limit < std::numeric_limits<double>::max() ? r.limit : PacketLanes{} + std::numeric_limits<double>::max();
  for (int axis = 0; axis < 3; ++axis) narrow(axis, t0, t1);
  t_enter = t0;
  return less_equal_bits<kBuild>(t0, t1) & active;
}

// For the box lo..hi: enter_children's arithmetic, lane by lane, with a lane per ray instead of
// per box, so each ray decides every box as its one-ray traversal would for the same limit.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned packet_enters(const PacketRays& r, const double lo[3],
                                                             const double hi[3], unsigned active,
                                                             PacketLanes& t_enter) {
  return packet_enters_by<kBuild>(r, active, t_enter, [&](int axis, PacketLanes& t0, PacketLanes& t1) {
    narrow_to_slab(lo[axis], hi[axis], r.origin[axis], r.inverse_direction[axis], t0, t1);
  });
}

// For rays of one origin and octant, given each axis's near and far planes of the box already
// less that origin (the same subtraction each ray's test makes, made once for the packet): what
// is left per ray is the one-ray traversal's octant-ordered slab test.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned packet_enters_from(const PacketRays& r, const double near_gap[3],
                                                                  const double far_gap[3], unsigned active,
                                                                  PacketLanes& t_enter) {
  return packet_enters_by<kBuild>(r, active, t_enter, [&](int axis, PacketLanes& t0, PacketLanes& t1) {
    narrow_to_ordered_slab(near_gap[axis], far_gap[axis], r.inverse_direction[axis], t0, t1);
  });
}

// packet_enters_from in float, for the frustum's float walk: its gaps (the rounded-outwards
// origin's) against each ray's float 1 / d, with the one-ray walk's float margins.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned packet_enters_in_float(const PacketRays& r, const float near_gap[3],
                                                                      const float far_gap[3], unsigned active,
                                                                      PacketLanes& t_enter) {
  WideFloats t0 = WideFloats{} + 0.0f, t1 = r.float_limit;
  for (int axis = 0; axis < 3; ++axis) {
    const WideFloats t_near = near_gap[axis] * r.float_inverse[axis];
    const WideFloats t_far = far_gap[axis] * r.float_inverse[axis] * kFloatFarSafety;
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
  }
  const WideFloats entry = t0 * kFloatNearSafety;
  t_enter = __builtin_convertvector(entry, PacketLanes);
  return less_equal_bits<kBuild>(entry, t1) & active;
}

// A child waiting on the packet's stack, with the rays that entered its box and where each did.
struct PacketPending {
  std::uint32_t child;
  std::uint32_t count;
  unsigned active;
  PacketLanes t_enter;
};

// The children of node that the packet's active rays enter, each ray tested on its own: a bit
// per entered lane, each entered[lane] with its rays and where each enters, and key[lane] where
// the first of them does (a packet's rays are neighbours, so one ray's order is nearly all of
// theirs). Every lane is tested, with no branch on its answer (an empty lane's box is never
// entered).
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned packet_children(const PacketRays& r, const WideNode& node,
                                                               unsigned active, PacketPending entered[], double key[]) {
  unsigned entered_lanes = 0;
  for (int lane = 0; lane < WideNode::kWidth; ++lane) {
    PacketPending& child = entered[lane];
    const double lo[3] = {node.lo[0][lane], node.lo[1][lane], node.lo[2][lane]};
    const double hi[3] = {node.hi[0][lane], node.hi[1][lane], node.hi[2][lane]};
    child.active = packet_enters<kBuild>(r, lo, hi, active, child.t_enter);
    child.child = node.child[lane];
    child.count = node.count[lane];
    entered_lanes |= unsigned(child.active != 0) << lane;
  }
  for (unsigned lanes = entered_lanes; lanes != 0; lanes &= lanes - 1) {
    const int lane = __builtin_ctz(lanes);
    key[lane] = entered[lane].t_enter[__builtin_ctz(entered[lane].active)];
  }
  return entered_lanes;
}

// The largest limit of the packet's rays.
inline double largest_of_limits(const PacketRays& r) {
  double largest = r.limit[0];
  for (int i = 1; i < kPacketRays; ++i) largest = std::max(largest, r.limit[i]);
  return largest;
}

// The children of node in lanes, the lanes a frustum entered at t0: an interior child takes the
// node's active rays down, entered where the frustum enters it; a leaf child's box is tested by
// each ray on its own (leaf_enters(lane, t_enter): those that enter it, and where), and left out
// when none does. Each entered child's key is t0.
template <typename Distances, typename LeafEnters>
inline __attribute__((always_inline)) unsigned frustum_entered(unsigned lanes, const Distances& t0,
                                                               const WideNode& node, unsigned active,
                                                               PacketPending entered[], double key[],
                                                               const LeafEnters& leaf_enters) {
  unsigned entered_lanes = 0;
  for (; lanes != 0; lanes &= lanes - 1) {
    const int lane = __builtin_ctz(lanes);
    PacketPending& child = entered[lane];
    child.child = node.child[lane];
    child.count = node.count[lane];
    if (child.count == 0) {
      child.active = active;
      child.t_enter = PacketLanes{} + double(t0[lane]);
    } else {
      child.active = leaf_enters(lane, child.t_enter);
      if (child.active == 0) continue;
    }
    key[lane] = t0[lane];
    entered_lanes |= 1u << lane;
  }
  return entered_lanes;
}

// packet_children for rays of one origin and octant, every 1 / d finite, as their frustum
// (Embree's coherent traversal): node's eight boxes are tested at once, as for one ray, each
// axis's distances taken with the smallest and the largest of the rays' 1 / d, whichever makes
// them least and most. The rounding is monotonic, so the frustum's near distance is the least any
// ray's test computes and its far the most: it enters every box one of its rays' own tests enters
// (within the largest limit), and sometimes more. An interior child carries the node's rays down,
// with the frustum's near distance for each (none of them enters before it); a leaf child's box is
// then tested by each ray on its own, so its shapes are tested by every ray that enters it, as in
// the ray by ray walk. In float with the one-ray walk's margins where the rays allow (in_float),
// else in double.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) unsigned frustum_children(const PacketRays& r, const WideNode& node,
                                                                unsigned active, PacketPending entered[],
                                                                double key[]) {
  const char* bytes = reinterpret_cast<const char*>(&node);
  if (r.in_float) {
    WideFloats near_gap[3], far_gap[3];
    WideFloats t0 = WideFloats{} + 0.0f,
               t1 = WideFloats{} + float_at_least(std::min(r.largest_limit, double(std::numeric_limits<float>::max())));
    for (int axis = 0; axis < 3; ++axis) {
      std::memcpy(&near_gap[axis], bytes + r.near_planes[axis], sizeof near_gap[axis]);
      std::memcpy(&far_gap[axis], bytes + r.far_planes[axis], sizeof far_gap[axis]);
      near_gap[axis] -= r.near_origin[axis];
      far_gap[axis] -= r.far_origin[axis];
      const auto near_ahead = near_gap[axis] >= 0.0f, far_ahead = far_gap[axis] >= 0.0f;
      const WideFloats t_near =
          near_gap[axis] * (near_ahead ? r.float_least_inverse[axis] : r.float_most_inverse[axis]);
      const WideFloats t_far =
          far_gap[axis] * (far_ahead ? r.float_most_inverse[axis] : r.float_least_inverse[axis]) * kFloatFarSafety;
      t0 = t_near > t0 ? t_near : t0;
      t1 = t_far < t1 ? t_far : t1;
    }
    t0 *= kFloatNearSafety;
    return frustum_entered(less_equal_bits<kBuild>(t0, t1), t0, node, active, entered, key,
                           [&](int lane, PacketLanes& t_enter) {
                             const float near[3] = {near_gap[0][lane], near_gap[1][lane], near_gap[2][lane]};
                             const float far[3] = {far_gap[0][lane], far_gap[1][lane], far_gap[2][lane]};
                             return packet_enters_in_float<kBuild>(r, near, far, active, t_enter);
                           });
  }
  WideLanes near_gap[3], far_gap[3];
  WideLanes t0 = WideLanes{} + 0.0, t1 = WideLanes{} + std::min(r.largest_limit, std::numeric_limits<double>::max());
  for (int axis = 0; axis < 3; ++axis) {
    load_planes<kBuild>(near_gap[axis], reinterpret_cast<const float*>(bytes + r.near_planes[axis]));
    load_planes<kBuild>(far_gap[axis], reinterpret_cast<const float*>(bytes + r.far_planes[axis]));
    near_gap[axis] -= r.origin[axis];
    far_gap[axis] -= r.origin[axis];
    const auto near_ahead = near_gap[axis] >= 0.0, far_ahead = far_gap[axis] >= 0.0;
    const WideLanes t_near = near_gap[axis] * (near_ahead ? r.least_inverse[axis] : r.most_inverse[axis]);
    const WideLanes t_far = far_gap[axis] * (far_ahead ? r.most_inverse[axis] : r.least_inverse[axis]) * kSlabSafety;
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
  }
  return frustum_entered(less_equal_bits<kBuild>(t0, t1), t0, node, active, entered, key,
                         [&](int lane, PacketLanes& t_enter) {
                           const double near[3] = {near_gap[0][lane], near_gap[1][lane], near_gap[2][lane]};
                           const double far[3] = {far_gap[0][lane], far_gap[1][lane], far_gap[2][lane]};
                           return packet_enters_from<kBuild>(r, near, far, active, t_enter);
                         });
}

// The packet's walk down the tree from the root (entered by current's rays). kShared: the rays
// share one origin and octant, and go down as their frustum (frustum_children).
template <Bvh::Build kBuild, bool kShared>
inline __attribute__((always_inline)) void walk_packet(const WideNodes& nodes, const PackedPrimitives& primitives,
                                                       const PackedPrimitives::RayPacket& leaf_packet, PacketRays& r,
                                                       PacketPending current, ClosestSoFar* best) {
  PacketPending stack[kStackSize];
  int depth = 0;
  for (;;) {
    if (current.count == 0) {
      const WideNode& node = nodes[current.child];
      PacketPending entered[WideNode::kWidth];
      double key[WideNode::kWidth];
      unsigned entered_lanes = kShared ? frustum_children<kBuild>(r, node, current.active, entered, key)
                                       : packet_children<kBuild>(r, node, current.active, entered, key);
      // Nearest first.
      int order[WideNode::kWidth];
      int entered_count = 0;
      for (; entered_lanes != 0; entered_lanes &= entered_lanes - 1) {
        const int lane = __builtin_ctz(entered_lanes);
        int at = entered_count++;
        for (; at > 0 && key[order[at - 1]] > key[lane]; --at) order[at] = order[at - 1];
        order[at] = lane;
      }
      if (entered_count > 0) {
        for (int i = entered_count - 1; i > 0; --i) stack[depth++] = entered[order[i]];
        current = entered[order[0]];
        continue;
      }
    } else {
      // The leaf's shapes against its active rays.
      primitives.closest_in_range_of_packet(leaf_packet, current.active, current.child, current.count, best);
      for (unsigned active = current.active; active != 0; active &= active - 1) {
        const int i = __builtin_ctz(active);
        r.limit[i] = best[i].search_limit();
      }
      if constexpr (kShared) {
        r.largest_limit = largest_of_limits(r);
        if (r.in_float) float_limits(r.limit, r.float_limit);
      }
    }
    // Next: the nearest waiting child that one of its rays can still find the answer in.
    bool found_next = false;
    while (depth > 0) {
      PacketPending next = stack[--depth];
      next.active &= less_equal_bits<kBuild>(next.t_enter, r.limit);
      if (next.active != 0) {
        current = next;
        found_next = true;
        break;
      }
    }
    if (!found_next) return;
  }
}

// The traversal of a packet of rays at once (Wald's coherent packets, as Embree's rtcIntersect8
// runs them): a box is opened when any of the packet's active rays enters it, and carries down
// the set of those that did; a leaf tests its shapes against those rays only. Each ray keeps its
// own best, and sees every leaf its own traversal would have to see (its box tests are its own,
// and its limit only shrinks), so each ray's answer is its one-ray query's, bit for bit.
template <Bvh::Build kBuild>
inline __attribute__((always_inline)) void traverse_packet(const WideNodes& nodes, const Box3& root_box,
                                                           const PackedPrimitives& primitives, const Ray* rays,
                                                           int ray_count, ClosestSoFar* best) {
  PacketRays r;
  r.limit = PacketLanes{} + 0.0;
  // The reciprocals side by side (Ray::inverse_direction's divisions, lane by lane): one
  // division per axis for the packet, not one per ray. Lanes past the packet's rays take ray 0's
  // origin and direction, so that every lane's sign and extreme below are one of the rays'.
  PacketLanes direction[3];
  for (int axis = 0; axis < 3; ++axis) {
    r.origin[axis] = PacketLanes{} + rays[0].origin[axis];
    direction[axis] = PacketLanes{} + rays[0].direction[axis];
  }
  for (int i = 0; i < ray_count; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      r.origin[axis][i] = rays[i].origin[axis];
      direction[axis][i] = rays[i].direction[axis];
    }
    r.limit[i] = best[i].search_limit();
  }
  for (int axis = 0; axis < 3; ++axis) r.inverse_direction[axis] = 1.0 / direction[axis];
  r.largest_limit = largest_of_limits(r);
  const unsigned all = (1u << ray_count) - 1;
  const double root_lo[3] = {root_box.min().x(), root_box.min().y(), root_box.min().z()};
  const double root_hi[3] = {root_box.max().x(), root_box.max().y(), root_box.max().z()};
  PacketPending root{0, 0, 0, {}};
  root.active = packet_enters<kBuild>(r, root_lo, root_hi, all, root.t_enter);
  if (root.active == 0) return;
  // The frustum's walk takes rays of one origin and octant whose every 1 / d is finite: a ray
  // along a plane (a zero component, 1 / d infinite) meets a box's face in that plane as 0 x inf,
  // a NaN, which leaves its slab open, where the frustum's extreme 1 / d of another ray would close
  // it. Nor zero, so that a comparison tells its sign. Every lane is one of the rays'.
  constexpr unsigned kAllLanes = (1u << kPacketRays) - 1;
  const PacketLanes smallest = PacketLanes{} + std::numeric_limits<double>::denorm_min();
  const PacketLanes largest = PacketLanes{} + std::numeric_limits<double>::max();
  bool usable = true, one_octant = true;
  for (int axis = 0; axis < 3; ++axis) {
    const PacketLanes& inverse = r.inverse_direction[axis];
    const PacketLanes magnitude = inverse < 0.0 ? -inverse : inverse;
    usable = usable &&
             (less_equal_bits<kBuild>(smallest, magnitude) & less_equal_bits<kBuild>(magnitude, largest)) == kAllLanes;
    const unsigned down = less_equal_bits<kBuild>(inverse, -smallest);
    one_octant = one_octant && (down == 0 || down == kAllLanes);
    place_planes(axis, down != 0, r.near_planes[axis], r.far_planes[axis]);
    double least = inverse[0], most = inverse[0];
    for (int i = 1; i < kPacketRays; ++i) {
      least = std::min(least, inverse[i]);
      most = std::max(most, inverse[i]);
    }
    r.least_inverse[axis] = WideLanes{} + least;
    r.most_inverse[axis] = WideLanes{} + most;
  }
  // The frustum's walk in float where every distance that matters stays in float's range (as the
  // one-ray walk's, kFloatReach): the rays share their origin, and every 1 / d is finite here.
  r.in_float = usable;
  for (int axis = 0; axis < 3 && r.in_float; ++axis) {
    const double origin = rays[0].origin[axis];
    // (The frustum walk takes rays of one octant: the extremes' sign is then every ray's.)
    float_origins(origin, std::signbit(r.most_inverse[axis][0]), r.near_origin[axis], r.far_origin[axis]);
    r.in_float = float_walk_takes(origin, r.least_inverse[axis][0], root_box, axis) &&
                 float_walk_takes(origin, r.most_inverse[axis][0], root_box, axis);
    if (!r.in_float) break;  // (and float's conversions below would not be defined)
    r.float_least_inverse[axis] = WideFloats{} + float(r.least_inverse[axis][0]);
    r.float_most_inverse[axis] = WideFloats{} + float(r.most_inverse[axis][0]);
    r.float_inverse[axis] = __builtin_convertvector(r.inverse_direction[axis], WideFloats);
  }
  if (r.in_float) float_limits(r.limit, r.float_limit);
  double origin[3][kPacketRays], by_axis[3][kPacketRays], inverse[3][kPacketRays];
  std::memcpy(origin, r.origin, sizeof origin);
  std::memcpy(by_axis, direction, sizeof by_axis);
  std::memcpy(inverse, r.inverse_direction, sizeof inverse);
  PackedPrimitives::RayPacket leaf_packet;
  PackedPrimitives::make_packet(rays, origin, by_axis, inverse, leaf_packet);
  if (one_octant && usable && leaf_packet.one_origin) {
    walk_packet<kBuild, true>(nodes, primitives, leaf_packet, r, root, best);
  } else {
    walk_packet<kBuild, false>(nodes, primitives, leaf_packet, r, root, best);
  }
}

// The wide tree of binary, which is freed as soon as it is gathered: the binary tree, the wide
// tree and the packed shapes are never all in memory at once.
WideNodes widen_and_free(BinaryNodes& binary) {
  const BinaryNodes gathered = std::move(binary);
  return widen(gathered);
}

}  // namespace

Bvh::Bvh(const std::vector<std::unique_ptr<Shape>>& shapes) : Bvh(shapes, build_bvh(shapes, kMaxLeaf)) {}

Bvh::Bvh(const std::vector<std::unique_ptr<Shape>>& shapes, BvhBuild&& build)
    : nodes_(widen_and_free(build.nodes)), primitives_(shapes, build.order) {
  if (nodes_.empty()) return;
  const WideNode& root = nodes_[0];
  for (int lane = 0; lane < WideNode::kWidth; ++lane)
    if (root.count[lane] != WideNode::kEmpty) root_box_.extend(lane_box(root, lane));
}

RAYCAST_SIMD_CLONES void Bvh::find_closest_counted(const Ray& ray, ClosestSoFar& best, TraversalCounts& counts) const {
  CountingObserver counting(counts);
  traverse<Bvh::Build::kPlain>(nodes_, root_box_, primitives_, ray, best, counting);
}

// The query's traversals, one ray's and a packet's, are built three times by hand rather than
// by target_clones: only a build that knows its own level may use that level's compares and
// movemasks (GCC's clones share one source). The three run the same IEEE operations, so they
// find the same bits.
namespace {

using OneRayTraversal = void (*)(const WideNodes&, const Box3&, const PackedPrimitives&, const Ray&, ClosestSoFar&);
using PacketTraversal = void (*)(const WideNodes&, const Box3&, const PackedPrimitives&, const Ray*, int,
                                 ClosestSoFar*);

template <Bvh::Build kBuild>
inline __attribute__((always_inline)) void traverse_one_ray(const WideNodes& nodes, const Box3& root_box,
                                                            const PackedPrimitives& primitives, const Ray& ray,
                                                            ClosestSoFar& best) {
  NoTraversalObserver nothing;
  traverse<kBuild>(nodes, root_box, primitives, ray, best, nothing);
}

void one_ray_plain(const WideNodes& nodes, const Box3& root_box, const PackedPrimitives& primitives, const Ray& ray,
                   ClosestSoFar& best) {
  traverse_one_ray<Bvh::Build::kPlain>(nodes, root_box, primitives, ray, best);
}

void packet_plain(const WideNodes& nodes, const Box3& root_box, const PackedPrimitives& primitives, const Ray* rays,
                  int count, ClosestSoFar* best) {
  traverse_packet<Bvh::Build::kPlain>(nodes, root_box, primitives, rays, count, best);
}

#if !defined(__clang__)
__attribute__((target("avx2"))) void one_ray_avx2(const WideNodes& nodes, const Box3& root_box,
                                                  const PackedPrimitives& primitives, const Ray& ray,
                                                  ClosestSoFar& best) {
  traverse_one_ray<Bvh::Build::kAvx2>(nodes, root_box, primitives, ray, best);
}

__attribute__((target("arch=x86-64-v4"))) void one_ray_avx512(const WideNodes& nodes, const Box3& root_box,
                                                              const PackedPrimitives& primitives, const Ray& ray,
                                                              ClosestSoFar& best) {
  traverse_one_ray<Bvh::Build::kAvx512>(nodes, root_box, primitives, ray, best);
}

__attribute__((target("avx2"))) void packet_avx2(const WideNodes& nodes, const Box3& root_box,
                                                 const PackedPrimitives& primitives, const Ray* rays, int count,
                                                 ClosestSoFar* best) {
  traverse_packet<Bvh::Build::kAvx2>(nodes, root_box, primitives, rays, count, best);
}

__attribute__((target("arch=x86-64-v4"))) void packet_avx512(const WideNodes& nodes, const Box3& root_box,
                                                             const PackedPrimitives& primitives, const Ray* rays,
                                                             int count, ClosestSoFar* best) {
  traverse_packet<Bvh::Build::kAvx512>(nodes, root_box, primitives, rays, count, best);
}

#endif

// A build's two traversals. (Built with clang, the sanitizer builds, there is only the plain
// one, as simd_clones.h says.)
struct Traversals {
  OneRayTraversal one_ray;
  PacketTraversal packet;
};

Traversals traversals_of(Bvh::Build build) {
#if !defined(__clang__)
  if (build == Bvh::Build::kAvx512) return {one_ray_avx512, packet_avx512};
  if (build == Bvh::Build::kAvx2) return {one_ray_avx2, packet_avx2};
#endif
  (void)build;
  return {one_ray_plain, packet_plain};
}

// The best build this CPU runs, as target_clones would pick it.
const Traversals& traversals_for_this_cpu() {
  static const Traversals chosen = traversals_of(Bvh::build_runs_here(Bvh::Build::kAvx512) ? Bvh::Build::kAvx512
                                                 : Bvh::build_runs_here(Bvh::Build::kAvx2) ? Bvh::Build::kAvx2
                                                                                           : Bvh::Build::kPlain);
  return chosen;
}

}  // namespace

bool Bvh::build_runs_here(Build build) {
  if (build == Build::kPlain) return true;
#if defined(__clang__)
  return false;
#else
  __builtin_cpu_init();
  return build == Build::kAvx512 ? __builtin_cpu_supports("x86-64-v4") : __builtin_cpu_supports("avx2");
#endif
}

void Bvh::find_closest(const Ray& ray, ClosestSoFar& best) const {
  traversals_for_this_cpu().one_ray(nodes_, root_box_, primitives_, ray, best);
}

void Bvh::find_closest_packet(const Ray* rays, int count, ClosestSoFar* best) const {
  traversals_for_this_cpu().packet(nodes_, root_box_, primitives_, rays, count, best);
}

void Bvh::closest_shapes_built_for(Build build, const Ray* rays, std::size_t count, ClosestShape* one_by_one,
                                   ClosestShape* in_packets) const {
  const Traversals traversals = traversals_of(build);
  const auto answer = [](const ClosestSoFar& best) {
    return best.found ? ClosestShape{best.t, best.index, true} : ClosestShape{};
  };
  for (std::size_t i = 0; i < count; ++i) {
    ClosestSoFar best{Interval{}};
    if (!nodes_.empty()) traversals.one_ray(nodes_, root_box_, primitives_, rays[i], best);
    one_by_one[i] = answer(best);
  }
  for (std::size_t start = 0; start < count; start += PackedPrimitives::kMaxPacket) {
    const int packet = int(std::min<std::size_t>(PackedPrimitives::kMaxPacket, count - start));
    ClosestSoFar best[PackedPrimitives::kMaxPacket];
    for (int i = 0; i < packet; ++i) best[i] = ClosestSoFar(Interval{});
    if (!nodes_.empty()) traversals.packet(nodes_, root_box_, primitives_, rays + start, packet, best);
    for (int i = 0; i < packet; ++i) in_packets[start + std::size_t(i)] = answer(best[i]);
  }
}

// Not cloned: the walk is one ray at a time, for a person to read, and both builds of the lane
// code compute the same bits.
void Bvh::find_closest_walked(const Ray& ray, ClosestSoFar& best, RayWalk& walk) const {
  WalkingObserver walking(walk);
  traverse<Bvh::Build::kPlain>(nodes_, root_box_, primitives_, ray, best, walking);
}

namespace {

// The wide nodes level by level: level k holds the nodes whose child boxes are boxes level k + 1.
std::vector<std::vector<std::uint32_t>> node_levels(const WideNodes& nodes) {
  std::vector<std::vector<std::uint32_t>> levels;
  if (nodes.empty()) return levels;
  levels.push_back({0});
  for (;;) {
    std::vector<std::uint32_t> next;
    for (const std::uint32_t index : levels.back())
      for (int lane = 0; lane < WideNode::kWidth; ++lane)
        if (nodes[index].count[lane] == 0) next.push_back(nodes[index].child[lane]);
    if (next.empty()) return levels;
    levels.push_back(std::move(next));
  }
}

}  // namespace

int Bvh::box_levels() const { return nodes_.empty() ? 0 : 1 + int(node_levels(nodes_).size()); }

std::vector<Box3> Bvh::boxes_at_level(int level) const {
  std::vector<Box3> boxes;
  if (level == 0 && !nodes_.empty()) boxes.push_back(root_box_);
  const auto levels = node_levels(nodes_);
  if (level < 1 || level > int(levels.size())) return boxes;
  for (const std::uint32_t index : levels[std::size_t(level - 1)])
    for (int lane = 0; lane < WideNode::kWidth; ++lane)
      if (nodes_[index].count[lane] != WideNode::kEmpty) boxes.push_back(lane_box(nodes_[index], lane));
  return boxes;
}

std::vector<Box3> Bvh::leaf_boxes() const {
  std::vector<Box3> boxes;
  for (const WideNode& node : nodes_)
    for (int lane = 0; lane < WideNode::kWidth; ++lane)
      if (node.count[lane] != 0 && node.count[lane] != WideNode::kEmpty) boxes.push_back(lane_box(node, lane));
  return boxes;
}

std::optional<SceneHit> Bvh::closest_hit(const Ray& ray, const Interval& interval) const {
  if (nodes_.empty()) return std::nullopt;
  ClosestSoFar best(interval);
  find_closest(ray, best);
  return primitives_.resolve(ray, best);
}

int Bvh::trace_packet(const Ray* rays, std::size_t count, std::size_t start, const Interval& interval,
                      ClosestSoFar* best) const {
  const int packet = int(std::min<std::size_t>(PackedPrimitives::kMaxPacket, count - start));
  for (int i = 0; i < packet; ++i) best[i] = ClosestSoFar(interval);
  if (!nodes_.empty()) find_closest_packet(rays + start, packet, best);
  return packet;
}

void Bvh::closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                       std::optional<SceneHit>* out) const {
  // Three packets in flight: once a packet is traced its hits' faces are asked for, once the
  // next is traced their normals (the faces have arrived), and once the one after is traced
  // their records are made (so have the normals).
  constexpr std::size_t kInFlight = 3, kPacket = PackedPrimitives::kMaxPacket;
  ClosestSoFar best[kInFlight][kPacket];
  int sizes[kInFlight] = {0, 0, 0};
  const std::size_t packets = (count + kPacket - 1) / kPacket;
  for (std::size_t p = 0; p < packets + 2; ++p) {
    if (p < packets) {
      sizes[p % kInFlight] = trace_packet(rays, count, p * kPacket, interval, best[p % kInFlight]);
      primitives_.ask_for_faces(best[p % kInFlight], sizes[p % kInFlight]);
    }
    if (p >= 1 && p - 1 < packets) primitives_.ask_for_normals(best[(p - 1) % kInFlight], sizes[(p - 1) % kInFlight]);
    if (p >= 2) {
      const std::size_t done = p - 2;
      for (int i = 0; i < sizes[done % kInFlight]; ++i) {
        const std::size_t ray = done * kPacket + std::size_t(i);
        out[ray] = primitives_.resolve(rays[ray], best[done % kInFlight][i]);
      }
    }
  }
}

void Bvh::closest_shapes(const Ray* rays, std::size_t count, const Interval& interval, ClosestShape* out) const {
  for (std::size_t start = 0; start < count; start += PackedPrimitives::kMaxPacket) {
    ClosestSoFar best[PackedPrimitives::kMaxPacket];
    const int packet = trace_packet(rays, count, start, interval, best);
    for (int i = 0; i < packet; ++i)
      out[start + std::size_t(i)] = best[i].found ? ClosestShape{best[i].t, best[i].index, true} : ClosestShape{};
  }
}

ClosestShape Bvh::closest_shape(const Ray& ray, const Interval& interval) const {
  if (nodes_.empty()) return {};
  ClosestSoFar best(interval);
  find_closest(ray, best);
  return best.found ? ClosestShape{best.t, best.index, true} : ClosestShape{};
}

std::optional<SceneHit> Bvh::closest_hit_counted(const Ray& ray, const Interval& interval,
                                                 TraversalCounts& counts) const {
  if (nodes_.empty()) return std::nullopt;
  ClosestSoFar best(interval);
  find_closest_counted(ray, best, counts);
  return primitives_.resolve(ray, best);
}

std::optional<SceneHit> Bvh::closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const {
  if (nodes_.empty()) return std::nullopt;
  ClosestSoFar best(interval);
  find_closest_walked(ray, best, walk);
  return primitives_.resolve(ray, best);
}

}  // namespace raycast
