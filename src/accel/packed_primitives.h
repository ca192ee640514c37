// The scene's shapes in the form the hot loops read: structure-of-arrays doubles, four slots to a
// block. Triangles (first vertex and two edges) are tested four at a time by one Möller–Trumbore
// kernel; spheres, boxes and cylinders (by their box) are ruled out four at a time by their own
// kernels, and the few that remain are settled one by one from small arrays by kind. No virtual
// call, optional or allocation per test.
// The linear list packs the shapes in scene order; the BVH packs them in the order of its leaves.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/accelerator.h"
#include "accel/lanes.h"
#include "accel/uninitialised_allocator.h"
#include "core/next_float.h"
#include "shapes/box_kernel.h"
#include "shapes/triangle_kernel.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

// The closest hit found so far along one ray, by the accelerators' rule: smallest t, and on
// an exact tie the shape that comes first in the scene.
struct ClosestSoFar {
  double t_min = kRayEpsilon;  // hits must lie beyond this (the query's interval.min)
  double t = 0;                // the best t so far; the query's interval.max until found
  // The farthest t at which a shape (or a box) can still hold the answer: the query's own (open)
  // end until something is found, then one step past the best t, so that an exact tie is still
  // seen and settled by scene order. Kept up to date by take(): the loops read it all the time.
  double limit = 0;
  std::uint32_t index = 0;  // scene index of the best shape (when found)
  std::uint32_t slot = 0;   // its slot in the packed primitives that found it
  // Where on it: a triangle's u and v (Triangle::hit_record's), or a box's face, its axis and
  // outward sign (Box::hit_record's).
  double u = 0, v = 0;
  bool found = false;

  ClosestSoFar() = default;
  explicit ClosestSoFar(const Interval& interval) : t_min(interval.min), t(interval.max), limit(interval.max) {}
  bool improved_by(double candidate_t, std::uint32_t candidate_index) const {
    return candidate_t < t || (found && candidate_t == t && candidate_index < index);
  }
  void take(double candidate_t, std::uint32_t candidate_index, std::uint32_t candidate_slot, double candidate_u = 0,
            double candidate_v = 0) {
    t = candidate_t;
    u = candidate_u;
    v = candidate_v;
    limit = next_double_up(t);
    index = candidate_index;
    slot = candidate_slot;
    found = true;
  }
  double search_limit() const { return limit; }
};

// What the packed loops tell of each shape they test: nothing (the queries), or every shape in
// order (ray_walk's recorder), which then also sees the shapes a block's early exit would skip.
struct NoShapeObserver {
  static constexpr bool kWatches = false;
  void tested(std::uint32_t /*scene_index*/, bool /*took*/, double /*t*/, double /*best_before*/) {}
};

class PackedPrimitives {
 public:
  // Packs shapes[order[0]], shapes[order[1]], ... into slots 0, 1, ...
  PackedPrimitives(const std::vector<std::unique_ptr<Shape>>& shapes, const std::vector<std::uint32_t>& order);

  std::size_t size() const { return slots_.size(); }
  std::uint32_t scene_index(std::uint32_t slot) const { return slots_[slot].scene_index; }  // the shape in a slot

  static constexpr int kMaxPacket = 8;  // rays one call may test together

  // Tests slots [first, first + count) against each of rays[0 .. ray_count) (at most kMaxPacket)
  // and improves its best[r]. inverse_directions[r] is 1 / rays[r].direction per axis.
  void closest_in_range(const Ray* rays, const Vec3* inverse_directions, int ray_count, std::uint32_t first,
                        std::uint32_t count, ClosestSoFar* best) const;
  // A packet's rays in the form the loop reads them, made once for the packet: by axis, then ray
  // (as the BVH's packet traversal holds them), and whether they share one origin (bit for bit).
  // The loop puts a ray's numbers in every lane as it needs them: a packet's leaves test only
  // some of its rays.
  struct RayPacket {
    const Ray* rays;
    bool one_origin;
    double origin[3][kMaxPacket], direction[3][kMaxPacket], inverse_direction[3][kMaxPacket];
    double direction_squared[kMaxPacket];  // d.d, as the sphere kernel needs it
  };
  // The packet of rays, whose origins, directions and 1 / d are given by axis, then ray: every
  // lane one of the rays' (lanes past the packet's rays copy ray 0's).
  static inline void make_packet(const Ray* rays, const double origin[3][kMaxPacket],
                                 const double direction[3][kMaxPacket], const double inverse_direction[3][kMaxPacket],
                                 RayPacket& packet);
  // closest_in_range for the packet's rays whose bit is set in active only, improving best[r] of
  // each (inline, packed_primitives_loop.h).
  inline void closest_in_range_of_packet(const RayPacket& packet, unsigned active, std::uint32_t first,
                                         std::uint32_t count, ClosestSoFar* best) const;
  // The same, inline (packed_primitives_loop.h), for a caller built for its own SIMD.
  inline void closest_in_range_inline(const Ray* rays, const Vec3* inverse_directions, int ray_count,
                                      std::uint32_t first, std::uint32_t count, ClosestSoFar* best) const;
  // The same for one ray whose origin and direction the caller holds in every lane already,
  // telling observer of each shape tested.
  template <typename ShapeObserver>
  inline void closest_in_range_of_ray(const Ray& ray, const Vec3& inverse_direction, const Lanes origin[3],
                                      const Lanes direction[3], std::uint32_t first, std::uint32_t count,
                                      ClosestSoFar& best, ShapeObserver& observer) const;

  // The full hit record of best (found by these primitives), as its shape's own intersect makes
  // it: t is bit for bit best.t, since the same intersection code runs. A triangle's, a box's
  // and a sphere's record is made from what the query found (t, and a triangle's u and v or a
  // box's face) by the shape's own hit_record, with a triangle's packed edges and its mesh's
  // normals: nothing is intersected again, and the shape object is not read. A cylinder asks its
  // shape.
  std::optional<SceneHit> resolve(const Ray& ray, const ClosestSoFar& best) const;
  // Ask the memory for what resolve will read of each found best[0 .. count): a large mesh's
  // faces, normals and shapes are a cache miss each, and one after another per hit, so a packet's
  // hits are better fetched side by side, and early, before any is resolved. First the faces and
  // shapes, then, once the faces have arrived (ask_for_normals reads them), the normals. They
  // change nothing but the caches.
  void ask_for_faces(const ClosestSoFar* best, int count) const;
  void ask_for_normals(const ClosestSoFar* best, int count) const;

 private:
  enum class Kind : std::uint8_t { kTriangle = 0, kSphere, kBox, kCylinder };

  struct LoadedBlock;
  inline LoadedBlock load_block(std::uint32_t block) const;
  template <bool kMixed, typename ShapeObserver>
  inline void test_block(const LoadedBlock& loaded, std::uint32_t block, std::uint32_t lanes,
                         const TriangleNumerators<Lanes>& n, const Lanes origin[3], const Lanes direction[3],
                         double direction_squared, const Ray& ray, const Vec3& inverse_direction, ClosestSoFar& best,
                         ShapeObserver& observer) const;
  // One block against each of the packet's active rays, whose directions are in every lane of
  // directions[r] (kMixed as for test_block).
  template <bool kMixed>
  inline void test_block_for_packet(const RayPacket& packet, const Lanes (*directions)[3], unsigned active,
                                    const LoadedBlock& loaded, std::uint32_t block, std::uint32_t lanes,
                                    ClosestSoFar* best) const;
  // The lanes of a block whose sphere, box or cylinder the ray may hit within best's interval:
  // exactly those whose shape's own test does not say no at its first question (sphere_kernel.h,
  // and box_kernel.h for a box and a cylinder's box).
  // A box's (and a cylinder's box's) crossing is left in crossing, from which a box's answer is
  // then taken.
  inline unsigned analytic_candidates(const LoadedBlock& loaded, const Lanes origin[3], const Lanes direction[3],
                                      double direction_squared, const Vec3& inverse_direction, const ClosestSoFar& best,
                                      BoxCrossing<Lanes>& crossing) const;
  // Tests an analytic shape's slot; true when it became the best.
  bool test_analytic(const Ray& ray, const Vec3& inverse_direction, std::uint32_t slot, ClosestSoFar& best) const;

  const std::vector<std::unique_ptr<Shape>>& shapes_;  // the scene's shapes, for resolve()
  // The shapes' numbers by component, one entry per slot plus kLanes of padding, so that four slots
  // read from any slot stay inside. A triangle's are ax ay az, e1x e1y e1z, e2x e2y e2z (e1 = b - a,
  // e2 = c - a); a sphere's its centre, then r^2; a box's its min, then its max, and a cylinder's
  // those of the box cylinder_nearest_t asks about first. Unused entries,
  // and a triangle that is not usable, hold NaN, which never hits.
  std::vector<double, UninitialisedAllocator<double>> numbers_[9];
  // Per slot (and padding, a NaN triangle), read four at a time: the loop's copy of Slot::kind,
  // which resolve reads beside the rest of a hit's slot.
  std::vector<Kind, UninitialisedAllocator<Kind>> kinds_;
  // What a slot holds besides its triangle's numbers, together in 12 bytes: the query reads the
  // scene index of each shape it hits, and resolve then finds the rest on the same cache line.
  static constexpr std::uint16_t kNoMesh = 0xffff;
  struct Slot {
    std::uint32_t scene_index;
    std::uint32_t analytic;  // an analytic shape's position in its kind's array below; a triangle's face
    // A triangle's mesh, as an index into meshes_; kNoMesh where the slot holds none, or for a
    // scene of more meshes than the index can tell (resolve then asks the shape).
    std::uint16_t mesh;
    Kind kind;
  };
  static_assert(sizeof(Slot) == 12, "one slot's record is read per hit: it stays small");
  std::vector<Slot, UninitialisedAllocator<Slot>> slots_;
  std::vector<const TriangleMesh*> meshes_;
  struct SphereData {
    Vec3 center;
    double radius;
  };
  struct BoxData {
    Vec3 min, max;
  };
  struct CylinderData {
    Vec3 base, axis;
    double radius;
  };
  std::vector<SphereData> spheres_;
  std::vector<BoxData> boxes_;
  std::vector<CylinderData> cylinders_;

  // Slots [begin, end) packed into the arrays by slot, and what else they hold into piece: the
  // constructor packs pieces side by side, then joins them.
  struct Piece;
  void pack_slots(const std::vector<std::uint32_t>& order, std::size_t begin, std::size_t end, Piece& piece);
  void renumber_slots(std::size_t begin, std::size_t end, const Piece& piece);
};

}  // namespace raycast
