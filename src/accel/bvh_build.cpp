#include "accel/bvh_build.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>

#include "accel/build_threads.h"
#include "accel/lanes.h"
#include "core/next_float.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

// Candidate split planes per axis: bins - 1. A range of n shapes gets 4 + n / 8 bins, at most
// kMaxBins (Embree's builder gives 4 + n / 20): most nodes are near the leaves, and there the bins'
// set-up and sweep, not the shapes, would be the cost. The trees' SAH costs move by under 0.5%.
constexpr int kMaxBins = 16;
inline int bins_for(std::uint32_t count) { return int(std::min<std::uint32_t>(kMaxBins, 4 + count / 8)); }
constexpr double kTraversalCost = 0.5;       // a box test, against 1.0 for a block of shapes
constexpr int kBlock = kLanes;               // shapes the packed loops test at once
constexpr int kMaxDepth = 60;                // below this every range becomes a leaf (the stack holds 64)
constexpr std::uint32_t kTaskShapes = 1024;  // a subtree smaller than this is not worth handing over
// Node boxes grow by this much of their largest coordinate (and 1e-9 absolute): a hit the
// shapes' own code finds just on a box's face, after rounding, must not be pruned away.
constexpr double kBoxGrowth = 1e-9;

// Four floats side by side: x, y, z and a lane no box reads, one SSE register (part of every
// x86-64). The builder sorts by floats, as Embree's does: a shape takes 32 bytes, not 80, and a box
// grows by one minimum and one maximum. The tree's own boxes are doubles, made from these, and
// hold every shape as before, since the floats are rounded outwards. A float's step grows with its
// size, though: shapes finer than about 1e-7 of their distance from the origin are told apart less
// well, which makes a poorer tree there, never a wrong answer.
typedef float Quad __attribute__((vector_size(4 * sizeof(float))));
typedef int QuadInts __attribute__((vector_size(4 * sizeof(int))));
typedef unsigned QuadUints __attribute__((vector_size(4 * sizeof(unsigned))));

constexpr float kHuge = std::numeric_limits<float>::infinity();

struct Bounds {
  Quad lo = Quad{} + kHuge;
  Quad hi = Quad{} - kHuge;  // empty until extended

  void extend(const Quad& other_lo, const Quad& other_hi) {
    lo = other_lo < lo ? other_lo : lo;  // SSE's minps and maxps
    hi = other_hi > hi ? other_hi : hi;
  }
  void extend(const Bounds& other) { extend(other.lo, other.hi); }
  // The surface area of the box of floats, in doubles.
  double area() const {
    const double x = double(hi[0]) - lo[0], y = double(hi[1]) - lo[1], z = double(hi[2]) - lo[2];
    return x < 0 ? 0 : 2 * (x * y + y * z + z * x);
  }
};

// The least and the greatest of a and b on each axis, as Eigen's cwiseMin and cwiseMax take them.
inline DoubleXyz least(const DoubleXyz& a, const DoubleXyz& b) {
  return {_mm_min_pd(b.xy, a.xy), _mm_min_pd(b.z, a.z)};
}
inline DoubleXyz greatest(const DoubleXyz& a, const DoubleXyz& b) {
  return {_mm_max_pd(b.xy, a.xy), _mm_max_pd(b.z, a.z)};
}

// A shape as the builder sorts it, in 32 bytes: its bounds rounded outwards to floats (so that
// they still hold the shape) and, in the fourth lanes, its position in the scene as two whole
// numbers a float holds exactly: the high 20 bits in lo's, the low 12 in hi's, that one plus 1 and
// negated when the shape is analytic (a sphere, box or cylinder, not a triangle), so that a compare
// tells. Plain numbers, so that the vector arithmetic that carries them along costs what it costs
// on the other lanes.
struct BuildShape {
  Quad lo, hi;

  void set(const DoubleXyz& box_lo, const DoubleXyz& box_hi, std::uint32_t index, bool is_analytic) {
    lo = Quad(floats_outwards(box_lo, false));
    hi = Quad(floats_outwards(box_hi, true));
    lo[3] = float(index >> 12);
    hi[3] = is_analytic ? -float((index & 0xfff) + 1) : float(index & 0xfff);
  }
  std::uint32_t index() const {
    return std::uint32_t(lo[3]) << 12 | (analytic() ? std::uint32_t(-hi[3]) - 1 : std::uint32_t(hi[3]));
  }
  bool analytic() const { return hi[3] < 0; }
  // Twice the box's centre, where the shape is binned (the halving would change no comparison).
  Quad doubled_centroid() const { return lo + hi; }
};
static_assert(sizeof(BuildShape) == 32, "a shape's record stays one half of a cache line");

// Allocated, not filled: the pieces of the prologue write every shape, each on its own core, and
// so also take the page faults of first touching the memory side by side.
using BuildShapes = std::vector<BuildShape, UninitialisedAllocator<BuildShape>>;

// Where a range's centroids fall among bins on an axis: the binning and the partition both ask
// this, so that a shape goes to the side whose bin counted it.
class BinMap {
 public:
  BinMap(const Bounds& centroids, int bins) : origin_(centroids.lo), last_(Quad{} + float(bins - 1)), bins_(bins) {
    const Quad extent = centroids.hi - centroids.lo;
    scale_ = extent > 0 ? float(bins) / extent : Quad{};
    scale_[3] = 0;
  }
  int bin_count() const { return bins_; }
  bool splits(int axis) const { return scale_[axis] > 0; }  // 0: every centroid in one plane
  // The bin of each axis, in the first three lanes. No centroid lies below the origin, the
  // range's least; one that is not a number (a box that reaches infinity) goes to the last bin.
  QuadInts bins(const BuildShape& shape) const {
    const Quad at = (shape.doubled_centroid() - origin_) * scale_;
    return __builtin_convertvector(at < last_ ? at : last_, QuadInts);
  }
  // Whether the shape's bin on axis is below bin: the same float operations as bins(), on one lane.
  bool below(const BuildShape& shape, int axis, int bin) const {
    const float at = (shape.lo[axis] + shape.hi[axis] - origin_[axis]) * scale_[axis];
    return at < float(bin);  // a NaN is in the last bin
  }

 private:
  Quad origin_;
  Quad last_;  // the last bin, in every lane
  Quad scale_;
  int bins_;
};

// std::partition's result, without its branch on each shape: which way a shape goes is as likely
// one as the other near the top of the tree, so that branch is mispredicted half the time. Blocks
// from both ends are classified first, each shape noting its offset unconditionally (Edelkamp and
// Weiss's block partition), then the misplaced pairs are swapped. (A run of 64: its offsets fit
// a byte, and both runs' stay in the first-level cache.)
template <typename GoesLeft>
BuildShape* partition_shapes(BuildShape* first, BuildShape* last, const GoesLeft& goes_left) {
  constexpr int kRun = 64;
  std::uint8_t wrong_left[kRun], wrong_right[kRun];  // offsets, from first up and from last down
  int left_count = 0, left_start = 0, right_count = 0, right_start = 0;
  while (last - first > 2 * kRun) {
    if (left_count == 0) {
      left_start = 0;
      for (int i = 0; i < kRun; ++i) {
        wrong_left[left_count] = std::uint8_t(i);
        left_count += !goes_left(first[i]);
      }
    }
    if (right_count == 0) {
      right_start = 0;
      for (int i = 0; i < kRun; ++i) {
        wrong_right[right_count] = std::uint8_t(i);
        right_count += goes_left(*(last - 1 - i));
      }
    }
    const int swaps = std::min(left_count, right_count);
    for (int k = 0; k < swaps; ++k)
      std::swap(first[wrong_left[left_start + k]], *(last - 1 - wrong_right[right_start + k]));
    left_count -= swaps;
    right_count -= swaps;
    left_start += swaps;
    right_start += swaps;
    if (left_count == 0) first += kRun;  // a block all in place
    if (right_count == 0) last -= kRun;
  }
  // Everything below first goes left and everything from last on right: the rest, at most two
  // blocks, without a branch on a shape's side either. Each shape's side is noted and the
  // left-going ones counted, which places the middle; then the right-going ones below it trade
  // places with the left-going ones from it on (as many of each, and at most kRun).
  const int rest = int(last - first);
  bool to_left[2 * kRun];
  int lefts = 0;
  for (int i = 0; i < rest; ++i) {
    to_left[i] = goes_left(first[i]);
    lefts += to_left[i];
  }
  int below = 0, above = 0;
  for (int i = 0; i < lefts; ++i) {
    wrong_left[below] = std::uint8_t(i);
    below += !to_left[i];
  }
  for (int i = lefts; i < rest; ++i) {
    wrong_right[above] = std::uint8_t(i);
    above += to_left[i];
  }
  for (int k = 0; k < below; ++k) std::swap(first[wrong_left[k]], first[wrong_right[k]]);
  return first + lefts;
}

// What testing a leaf's shapes costs, in units of one shape alone. The packed loops test triangles a
// block of four at a time, for about what one costs, so four triangles cost what one does. An
// analytic shape is ruled out a block at a time too, but the rays that may hit it are settled
// one shape at a time, so each counts in full.
// (Unsigned, so that the division is a shift; the sweeps' leaf_costs is the same, lane by lane.)
double leaf_cost(int count, int analytic) {
  return double((unsigned(count - analytic) + kBlock - 1) / kBlock + unsigned(analytic));
}

struct Split {
  int axis = -1;    // -1: no split better than a leaf
  int bin = 0;      // shapes in the axis's bins below this go left (a pair: the first-sorted)
  double cost = 0;  // SAH cost of the split, in units of shape tests
};

// A subtree waiting to be built: its node and its shapes.
struct BuildTask {
  std::uint32_t node, begin, end;
  int depth;
};

// The subtrees that no thread builds yet. Any idle thread takes the oldest, which is the largest:
// they are queued top down, as the splits make them. Work is handed over wherever a split makes
// two large halves, so a thread that finishes early takes a share of the rest at once, however
// lopsided the scene's splits are.
class BuildTasks {
 public:
  void add(const BuildTask& task) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      queued_.push_back(task);
      ++unfinished_;
      update_ready();
    }
    changed_.notify_one();
  }
  // The next task; false once every task added has been finished. Meanwhile, the pieces of a
  // range's pass that its owner shares (share()) are worked on. Watched for a while before
  // sleeping: the first task comes only once the root's split is done, a millisecond or more.
  bool take(BuildTask& task) {
    for (;;) {
      spin_while([&] { return !ready_.load(std::memory_order_acquire); }, kBuildSpin);
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return piece_left() || !queued_.empty() || unfinished_ == 0; });
      if (piece_left()) {
        run_piece(lock);
        continue;
      }
      if (queued_.empty()) return false;
      task = queued_.front();
      queued_.pop_front();
      update_ready();
      return true;
    }
  }
  void finished() {
    bool all_done;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      all_done = --unfinished_ == 0;
      update_ready();
    }
    if (all_done) changed_.notify_all();
  }

  // work(0), ..., work(pieces - 1), by this thread and by any that is waiting for a task: a pass
  // over a range near the top of the tree, while the other cores have no subtree yet. Returns
  // once all have returned. One range at a time: another thread's share runs its pieces itself.
  void share(std::size_t pieces, const std::function<void(std::size_t)>& work) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (pieces <= 1 || shared_.work) {
      lock.unlock();
      for (std::size_t piece = 0; piece < pieces; ++piece) work(piece);
      return;
    }
    shared_ = Shared{&work, pieces, 0, 0};
    update_ready();
    lock.unlock();
    changed_.notify_all();
    lock.lock();
    while (piece_left()) run_piece(lock);
    changed_.wait(lock, [&] { return shared_.done == shared_.pieces; });
    shared_ = Shared{};
    update_ready();
  }

 private:
  // The range pass being shared: its pieces, the next one nobody has taken, and those finished.
  struct Shared {
    const std::function<void(std::size_t)>* work = nullptr;
    std::size_t pieces = 0, next = 0, done = 0;
  };

  bool piece_left() const { return shared_.work && shared_.next < shared_.pieces; }
  // Takes the next piece, and runs it without the lock.
  void run_piece(std::unique_lock<std::mutex>& lock) {
    const std::size_t piece = shared_.next++;
    const std::function<void(std::size_t)>& work = *shared_.work;
    update_ready();
    lock.unlock();
    work(piece);
    lock.lock();
    if (++shared_.done == shared_.pieces) changed_.notify_all();
  }
  void update_ready() { ready_.store(piece_left() || !queued_.empty() || unfinished_ == 0, std::memory_order_release); }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<BuildTask> queued_;
  std::size_t unfinished_ = 0;  // added and not yet finished, queued or being built
  Shared shared_;
  std::atomic<bool> ready_{false};  // whether take() would return at once: what a spinning thread watches
};

class Builder {
 public:
  // Room for every node a binary tree over shapes can have (2n - 1), allocated in pairs, and left
  // uninitialised (BinaryNodes' allocator).
  Builder(BinaryNodes& tree, BuildShapes& shapes, int max_leaf) : nodes(tree), shapes_(shapes), max_leaf_(max_leaf) {
    nodes.resize(std::max<std::size_t>(1, 2 * shapes.size()));
  }

  BinaryNodes& nodes;

  // The whole tree, on every core: each thread builds tasks until none is left.
  void build_all() {
    tasks_.add(BuildTask{0, 0, std::uint32_t(shapes_.size()), 0});
    const auto work = [this] {
      BuildTask task;
      while (tasks_.take(task)) {
        build(task.node, task.begin, task.end, task.depth);
        tasks_.finished();
      }
    };
    BuildPool::shared().run(shapes_.size() >= 2 * kTaskShapes ? threads_ : 1, [&](int) { work(); });
  }

  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth) {
    const std::uint32_t count = end - begin;
    // A range this large is near the top of the tree, where cores may have no subtree yet: its
    // passes are cut into pieces that they can share.
    const std::size_t pieces = piece_count(count);
    const RangeBounds bounds = bounds_of(begin, end, pieces);
    const Bounds &box = bounds.box, &centroids = bounds.centroids;
    set_box(nodes[node], box);
    // A range of one block of triangles is a leaf without a split search, as in Embree's builder
    // (its least leaf is its block): a split could pay only where the two halves' boxes are
    // together under half the node's area, for a few such ranges in a thousand.
    if (count <= 1 || depth >= kMaxDepth || (count <= std::uint32_t(kBlock) && bounds.analytic == 0))
      return make_leaf(node, begin, count);
    const BinMap map(centroids, bins_for(count));
    const Split split = count == 2 ? split_pair(begin, box, centroids) : best_split(begin, end, box, map, pieces);
    if (int(count) <= max_leaf_ && (split.axis < 0 || split.cost >= leaf_cost(int(count), bounds.analytic)))
      return make_leaf(node, begin, count);

    std::uint32_t middle = begin + count / 2;  // shapes that cannot be told apart: halve the range
    if (split.axis >= 0 && count == 2) {
      if (shapes_[begin].doubled_centroid()[split.axis] > shapes_[begin + 1].doubled_centroid()[split.axis])
        std::swap(shapes_[begin], shapes_[begin + 1]);
    } else if (split.axis >= 0) {
      const auto goes_left = [&](const BuildShape& s) { return map.below(s, split.axis, split.bin); };
      middle = partition(begin, end, goes_left, pieces);  // as many on each side as the bins counted
    }
    const std::uint32_t children = used.fetch_add(2);
    nodes[node].first = children;
    nodes[node].count = 0;
    // The two halves share nothing (their own shapes, their own nodes): when both are large, the
    // first waits for any thread while this one builds the second.
    if (threads_ > 1 && std::min(middle - begin, end - middle) >= kTaskShapes) {
      tasks_.add(BuildTask{children, begin, middle, depth + 1});
      build(children + 1, middle, end, depth + 1);
    } else {
      build(children, begin, middle, depth + 1);
      build(children + 1, middle, end, depth + 1);
    }
  }

 private:
  // Where piece piece of pieces pieces of [begin, end) begins.
  static std::uint32_t piece_begin(std::uint32_t begin, std::uint32_t end, std::size_t piece, std::size_t pieces) {
    return begin + std::uint32_t(piece_start(end - begin, piece, pieces));
  }

  struct RangeBounds {
    Bounds box, centroids;
    int analytic = 0;
  };

  RangeBounds bounds_of(std::uint32_t begin, std::uint32_t end, std::size_t pieces) {
    const auto gather = [&](std::uint32_t from, std::uint32_t to, RangeBounds& into) {
      for (std::uint32_t i = from; i < to; ++i) {
        into.box.extend(shapes_[i].lo, shapes_[i].hi);
        const Quad centroid = shapes_[i].doubled_centroid();
        into.centroids.extend(centroid, centroid);
        into.analytic += shapes_[i].analytic();
      }
    };
    RangeBounds bounds;
    if (pieces == 1) {
      gather(begin, end, bounds);
      return bounds;
    }
    std::vector<RangeBounds> parts(pieces);
    tasks_.share(pieces, [&](std::size_t piece) {
      gather(piece_begin(begin, end, piece, pieces), piece_begin(begin, end, piece + 1, pieces), parts[piece]);
    });
    for (const RangeBounds& part : parts) {
      bounds.box.extend(part.box);
      bounds.centroids.extend(part.centroids);
      bounds.analytic += part.analytic;
    }
    return bounds;
  }

  // partition_shapes over [begin, end), in pieces side by side: each piece partitions its own
  // shapes, then the right ones that lie below the middle trade places with the left ones above
  // it. Returns the middle.
  template <typename GoesLeft>
  std::uint32_t partition(std::uint32_t begin, std::uint32_t end, const GoesLeft& goes_left, std::size_t pieces) {
    BuildShape* const at = &shapes_[0];
    if (pieces == 1) return std::uint32_t(partition_shapes(at + begin, at + end, goes_left) - at);
    std::vector<std::uint32_t> middle(pieces);
    tasks_.share(pieces, [&](std::size_t piece) {
      middle[piece] = std::uint32_t(partition_shapes(at + piece_begin(begin, end, piece, pieces),
                                                     at + piece_begin(begin, end, piece + 1, pieces), goes_left) -
                                    at);
    });
    std::uint32_t split = begin;
    for (std::size_t piece = 0; piece < pieces; ++piece)
      split += middle[piece] - piece_begin(begin, end, piece, pieces);
    // The misplaced shapes, as runs: right ones below split, left ones from split on; as many of each.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> right_below, left_above;
    for (std::size_t piece = 0; piece < pieces; ++piece) {
      const std::uint32_t first = piece_begin(begin, end, piece, pieces);
      const std::uint32_t last = piece_begin(begin, end, piece + 1, pieces);
      if (middle[piece] < std::min(last, split)) right_below.push_back({middle[piece], std::min(last, split)});
      if (std::max(first, split) < middle[piece]) left_above.push_back({std::max(first, split), middle[piece]});
    }
    std::size_t run = 0;
    std::uint32_t to = left_above.empty() ? 0 : left_above[0].first;
    for (const auto& [from, past] : right_below)
      for (std::uint32_t i = from; i < past; ++i) {
        if (to == left_above[run].second) to = left_above[++run].first;
        std::swap(shapes_[i], shapes_[to++]);
      }
    return split;
  }

  void make_leaf(std::uint32_t node, std::uint32_t begin, std::uint32_t count) {
    // Triangles first, so that they fill whole blocks of their own.
    std::partition(shapes_.begin() + begin, shapes_.begin() + begin + count,
                   [](const BuildShape& s) { return !s.analytic(); });
    nodes[node].first = begin;
    nodes[node].count = count;
  }

  static void set_box(BinaryNode& node, const Bounds& box) {
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = box.lo[axis], hi = box.hi[axis];  // exact: every float is a double
      const double growth = kBoxGrowth * (1 + std::max(std::abs(lo), std::abs(hi)));
      node.lo[axis] = lo - growth;
      node.hi[axis] = hi + growth;
    }
  }

  // Two shapes: the only split there is, one on each side, at the SAH cost the bins would give it
  // (most nodes near the leaves are pairs, and binning them costs more than the rest of their build).
  Split split_pair(std::uint32_t begin, const Bounds& node_box, const Bounds& centroids) const {
    Split split;
    const double node_area = node_box.area();
    if (node_area <= 0) return split;
    for (int axis = 0; axis < 3 && split.axis < 0; ++axis) {
      if (!(centroids.hi[axis] > centroids.lo[axis])) continue;
      split.axis = axis;
      const Bounds first{shapes_[begin].lo, shapes_[begin].hi}, second{shapes_[begin + 1].lo, shapes_[begin + 1].hi};
      split.cost = kTraversalCost + (first.area() + second.area()) / node_area;
    }
    return split;
  }

  // A range's shapes by bin: on each axis, each bin's box; in each bin, on each axis (lanes), its
  // shapes and analytic shapes. Only the bins in use are set.
  struct Bins {
    struct Box {  // Bounds without their initial values, which only the bins in use need
      Quad lo, hi;
      void extend(const Quad& other_lo, const Quad& other_hi) {
        lo = other_lo < lo ? other_lo : lo;
        hi = other_hi > hi ? other_hi : hi;
      }
    };
    // Flat arrays, each read by one index a shape computes in lanes: boxes by axis, then bin
    // (box_index); counts by bin, then axis (count_index), four to a bin so that a bin's counts on
    // the three axes are one vector. Plain numbers, not vectors, so that counting a shape adds to
    // memory (one instruction).
    Box boxes[3 * kMaxBins];
    alignas(sizeof(QuadInts)) int counts[4 * kMaxBins], analytic_counts[4 * kMaxBins];
    int used;

    static int box_index(int axis, int b) { return axis * kMaxBins + b; }
    static int count_index(int b, int axis) { return 4 * b + axis; }

    explicit Bins(int bins) : used(bins) {
      const Bounds empty;
      for (int b = 0; b < used; ++b) {
        for (int axis = 0; axis < 3; ++axis) boxes[box_index(axis, b)] = Box{empty.lo, empty.hi};
        for (int axis = 0; axis < 4; ++axis) counts[count_index(b, axis)] = analytic_counts[count_index(b, axis)] = 0;
      }
    }
    const Box& box(int axis, int b) const { return boxes[box_index(axis, b)]; }
    QuadInts count(int b) const { return lanes_at(counts, b); }
    QuadInts analytic(int b) const { return lanes_at(analytic_counts, b); }
    static QuadInts lanes_at(const int (&numbers)[4 * kMaxBins], int b) {
      QuadInts lanes;
      std::memcpy(&lanes, &numbers[count_index(b, 0)], sizeof(lanes));
      return lanes;
    }
    void add(const BuildShape& shape, const QuadInts& at) {
      // box_index and count_index of the shape's bin on each axis, found in lanes, as unsigned
      // numbers (an address needs no sign extension then).
      const QuadUints box_at = QuadUints(at) + QuadUints{0, kMaxBins, 2 * kMaxBins, 0};
      const QuadUints count_at = QuadUints(at) * 4 + QuadUints{0, 1, 2, 3};
      for (int axis = 0; axis < 3; ++axis) {
        boxes[box_at[axis]].extend(shape.lo, shape.hi);
        ++counts[count_at[axis]];
      }
      if (shape.analytic())
        for (int axis = 0; axis < 3; ++axis) ++analytic_counts[count_at[axis]];
    }
    void add(const Bins& other) {
      for (int b = 0; b < used; ++b)
        for (int axis = 0; axis < 3; ++axis) {
          const Box& theirs = other.box(axis, b);
          boxes[box_index(axis, b)].extend(theirs.lo, theirs.hi);
          counts[count_index(b, axis)] += other.counts[count_index(b, axis)];
          analytic_counts[count_index(b, axis)] += other.analytic_counts[count_index(b, axis)];
        }
    }
  };

  // One box for each axis, side by side: lo[c] and hi[c] hold coordinate c of each axis's box in
  // that axis's lane (the fourth lanes repeat the third), so that the sweeps weigh a plane of
  // every axis with the same operations.
  struct AxisBoxes {
    Quad lo[3] = {Quad{} + kHuge, Quad{} + kHuge, Quad{} + kHuge};
    Quad hi[3] = {Quad{} - kHuge, Quad{} - kHuge, Quad{} - kHuge};

    // Grown by bin b of each axis.
    void extend(const Bins& bins, int b) {
      Quad bin_lo[3], bin_hi[3];
      turn(bins.box(0, b).lo, bins.box(1, b).lo, bins.box(2, b).lo, bin_lo);
      turn(bins.box(0, b).hi, bins.box(1, b).hi, bins.box(2, b).hi, bin_hi);
      for (int c = 0; c < 3; ++c) {
        lo[c] = bin_lo[c] < lo[c] ? bin_lo[c] : lo[c];
        hi[c] = bin_hi[c] > hi[c] ? bin_hi[c] : hi[c];
      }
    }
    // Half of each box's surface area, its extents scaled by scale.
    Quad half_areas(const Quad& scale) const {
      const Quad x = (hi[0] - lo[0]) * scale, y = (hi[1] - lo[1]) * scale, z = (hi[2] - lo[2]) * scale;
      return x * y + y * z + z * x;
    }
    // x, y and z of a, b and c (points side by side in lanes) as three lanes each.
    static void turn(const Quad& a, const Quad& b, const Quad& c, Quad (&out)[3]) {
      const Quad ab_xy = __builtin_shufflevector(a, b, 0, 4, 1, 5), ab_zw = __builtin_shufflevector(a, b, 2, 6, 3, 7);
      out[0] = __builtin_shufflevector(ab_xy, c, 0, 1, 4, 4);
      out[1] = __builtin_shufflevector(ab_xy, c, 2, 3, 5, 5);
      out[2] = __builtin_shufflevector(ab_zw, c, 0, 1, 6, 6);
    }
  };

  void fill_bins(std::uint32_t begin, std::uint32_t end, const BinMap& map, Bins& bins) const {
    for (std::uint32_t i = begin; i < end; ++i) bins.add(shapes_[i], map.bins(shapes_[i]));
  }

  // leaf_cost, lane by lane.
  static Quad leaf_costs(const QuadInts& count, const QuadInts& analytic) {
    return __builtin_convertvector(((count - analytic + (kBlock - 1)) >> 2) + analytic, Quad);
  }

  // The cheapest of the bins - 1 planes on each axis by the surface area heuristic: a ray that
  // reaches the node tests a child's shapes with probability area(child) / area(node). One pass
  // over the shapes bins them on all three axes, and one sweep weighs the planes of all three at
  // once, in floats, as Embree's builder does. The extents are scaled by the node's largest, so
  // that no area overflows or vanishes however large or small the scene.
  Split best_split(std::uint32_t begin, std::uint32_t end, const Bounds& node_box, const BinMap& map,
                   std::size_t pieces) {
    static_assert(kBlock == 4, "leaf_costs divides by shifting");
    Split best;
    if (!(node_box.area() > 0)) return best;
    const Quad node_extent = node_box.hi - node_box.lo;
    const float largest = std::max(node_extent[0], std::max(node_extent[1], node_extent[2]));
    const Quad scale = Quad{} + (largest < kHuge ? 1 / largest : 1.0f);
    const int bin_count = map.bin_count();
    Bins bins(bin_count);
    std::vector<Bins> parts;  // the first piece's go straight into bins
    if (pieces > 1) parts.assign(pieces - 1, bins);
    const auto fill = [&](std::size_t piece) {
      fill_bins(piece_begin(begin, end, piece, pieces), piece_begin(begin, end, piece + 1, pieces), map,
                piece == 0 ? bins : parts[piece - 1]);
    };
    if (pieces == 1)
      fill(0);
    else
      tasks_.share(pieces, fill);
    for (const Bins& part : parts) bins.add(part);

    // What testing everything right of each plane costs, on each axis, then a sweep from the left.
    Quad right_cost[kMaxBins];
    {
      AxisBoxes right;
      QuadInts count{}, analytic{};
      for (int b = bin_count - 1; b > 0; --b) {
        right.extend(bins, b);
        count += bins.count(b);
        analytic += bins.analytic(b);
        right_cost[b] = leaf_costs(count, analytic) * right.half_areas(scale);
      }
    }
    // A plane is weighed where it leaves shapes on both sides, on an axis the map splits. (An empty
    // side's box has no area, and its cost is not a number: the masks keep it out.)
    const QuadInts total = QuadInts{} + int(end - begin);
    const QuadInts splits{-map.splits(0), -map.splits(1), -map.splits(2), 0};
    Quad best_sum = Quad{} + kHuge;
    QuadInts best_bin{};
    AxisBoxes left;
    QuadInts count{}, analytic{};
    for (int b = 1; b < bin_count; ++b) {  // the plane between bin b - 1 and bin b
      left.extend(bins, b - 1);
      count += bins.count(b - 1);
      analytic += bins.analytic(b - 1);
      const Quad sum = leaf_costs(count, analytic) * left.half_areas(scale) + right_cost[b];
      const QuadInts better = splits & (count > 0) & (count < total) & (sum < best_sum);
      best_sum = better ? sum : best_sum;
      best_bin = better ? QuadInts{} + b : best_bin;
    }
    // The cheapest axis; of equal ones, the first.
    for (int axis = 0; axis < 3; ++axis)
      if (best_bin[axis] > 0 && (best.axis < 0 || best_sum[axis] < best_sum[best.axis])) best.axis = axis;
    if (best.axis < 0) return best;
    best.bin = best_bin[best.axis];
    const Quad e = node_extent * scale;
    best.cost = kTraversalCost + double(best_sum[best.axis]) / double(e[0] * e[1] + e[1] * e[2] + e[2] * e[0]);
    return best;
  }

  BuildShapes& shapes_;
  int max_leaf_;
  const int threads_ = build_threads();
  BuildTasks tasks_;

 public:
  // Nodes handed out; the root is nodes[0]. Last, on a cache line of its own: every split on
  // either core takes two nodes from it, and the members beside it would be sent back and forth
  // with it, though they are only ever read.
  alignas(64) std::atomic<std::uint32_t> used{1};
};

}  // namespace

BvhBuild build_bvh(const std::vector<std::unique_ptr<Shape>>& shapes, int max_leaf) {
  BvhBuild result;
  if (shapes.empty()) return result;
  BuildShapes build_shapes(shapes.size());
  in_pieces(shapes.size(), piece_count(shapes.size()), [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      // A triangle's box straight from its vertices (nearly every shape of a large scene), with
      // no virtual call and no Box3 in memory between.
      if (const auto* triangle = exactly<Triangle>(shapes[i].get())) {
        const TriangleMesh& mesh = triangle->mesh();
        const TriangleMesh::Face& face = mesh.faces[triangle->face()];
        const DoubleXyz a = load_xyz(mesh.positions[face[0]].data()), b = load_xyz(mesh.positions[face[1]].data()),
                        c = load_xyz(mesh.positions[face[2]].data());
        build_shapes[i].set(least(least(a, b), c), greatest(greatest(a, b), c), std::uint32_t(i), false);
      } else {
        const Box3 box = shapes[i]->bounds();
        build_shapes[i].set(load_xyz(box.min().data()), load_xyz(box.max().data()), std::uint32_t(i), true);
      }
    }
  });
  Builder builder(result.nodes, build_shapes, max_leaf);
  builder.build_all();
  result.nodes.resize(builder.used.load());  // smaller: nothing is copied, untouched room stays untouched
  result.order.resize(build_shapes.size());
  in_pieces(build_shapes.size(), piece_count(build_shapes.size()),
            [&](std::size_t, std::size_t begin, std::size_t end) {
              for (std::size_t i = begin; i < end; ++i) result.order[i] = build_shapes[i].index();
            });
  return result;
}

}  // namespace raycast
