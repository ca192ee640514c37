#include "accel/packed_primitives.h"

#include <cmath>
#include <iterator>
#include <limits>
#include <unordered_map>

#include "accel/build_threads.h"
#include "accel/packed_primitives_loop.h"
#include "core/simd_clones.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// What a piece of the slots holds besides the arrays by slot: its analytic shapes and its meshes,
// which its slots number from 0, and where those begin once the pieces are joined.
struct PackedPrimitives::Piece {
  std::vector<SphereData> spheres;
  std::vector<BoxData> boxes;
  std::vector<CylinderData> cylinders;
  std::vector<const TriangleMesh*> meshes;  // in the order its slots first name them
  std::uint32_t first_sphere = 0, first_box = 0, first_cylinder = 0;
  std::vector<std::uint16_t> mesh_numbers;  // each of meshes' number in the whole
};

PackedPrimitives::PackedPrimitives(const std::vector<std::unique_ptr<Shape>>& shapes,
                                   const std::vector<std::uint32_t>& order)
    : shapes_(shapes) {
  const std::size_t slot_count = order.size(), padded = slot_count + kLanes;
  for (auto& component : numbers_) component.resize(padded);  // each piece writes its own slots'
  kinds_.resize(padded);
  slots_.resize(slot_count);
  for (std::size_t slot = slot_count; slot < padded; ++slot) {
    for (auto& component : numbers_) component[slot] = kNaN;
    kinds_[slot] = Kind::kTriangle;
  }
  // In pieces, side by side: in a BVH's slot order each slot's shape lies anywhere in memory,
  // so a large scene's packing waits on memory more than it computes.
  std::vector<Piece> pieces(piece_count(slot_count));
  in_pieces(slot_count, pieces.size(), [&](std::size_t piece, std::size_t begin, std::size_t end) {
    pack_slots(order, begin, end, pieces[piece]);
  });
  // Joined in slot order, so that a mesh's number is where the slots first name it, as one pass
  // would number them.
  std::unordered_map<const TriangleMesh*, std::uint16_t> mesh_numbers;
  for (Piece& piece : pieces) {
    piece.first_sphere = std::uint32_t(spheres_.size());
    piece.first_box = std::uint32_t(boxes_.size());
    piece.first_cylinder = std::uint32_t(cylinders_.size());
    spheres_.insert(spheres_.end(), piece.spheres.begin(), piece.spheres.end());
    boxes_.insert(boxes_.end(), piece.boxes.begin(), piece.boxes.end());
    cylinders_.insert(cylinders_.end(), piece.cylinders.begin(), piece.cylinders.end());
    for (const TriangleMesh* mesh : piece.meshes) {
      const auto numbered = mesh_numbers.emplace(mesh, std::uint16_t(meshes_.size()));
      if (numbered.second && meshes_.size() < kNoMesh) meshes_.push_back(mesh);
      piece.mesh_numbers.push_back(numbered.first->second);
    }
  }
  // The first piece's numbers are already the whole's.
  in_pieces(slot_count, pieces.size(), [&](std::size_t piece, std::size_t begin, std::size_t end) {
    if (piece > 0) renumber_slots(begin, end, pieces[piece]);
  });
}

void PackedPrimitives::pack_slots(const std::vector<std::uint32_t>& order, std::size_t begin, std::size_t end,
                                  Piece& piece) {
  const std::vector<std::unique_ptr<Shape>>& shapes = shapes_;
  std::unordered_map<const TriangleMesh*, std::uint16_t> mesh_numbers;
  const TriangleMesh* last_mesh = nullptr;  // neighbouring slots mostly share a mesh
  std::uint16_t last_mesh_number = kNoMesh;
  // In a BVH's slot order, not the scene's, each slot's shape, face and vertices lie anywhere in
  // memory, each found through the one before. Asked for ahead of time, a link of that chain per
  // distance, they arrive together instead of one after another.
  constexpr std::size_t kAhead = 8;
  const auto ask_ahead = [&](std::size_t slot) {
    if (slot + 4 * kAhead < end) __builtin_prefetch(&shapes[order[slot + 4 * kAhead]]);
    if (slot + 3 * kAhead < end) __builtin_prefetch(shapes[order[slot + 3 * kAhead]].get());
    if (slot + 2 * kAhead < end)
      if (const auto* triangle = exactly<Triangle>(shapes[order[slot + 2 * kAhead]].get()))
        __builtin_prefetch(&triangle->mesh().faces[triangle->face()]);
    if (slot + kAhead < end)
      if (const auto* triangle = exactly<Triangle>(shapes[order[slot + kAhead]].get()))
        for (std::uint32_t vertex : triangle->mesh().faces[triangle->face()])
          __builtin_prefetch(&triangle->mesh().positions[vertex]);
  };
  for (std::size_t slot = begin; slot < end; ++slot) {
    ask_ahead(slot);
    slots_[slot] = {order[slot], 0, kNoMesh, Kind::kTriangle};
    kinds_[slot] = Kind::kTriangle;
    const Shape* shape = shapes[order[slot]].get();
    // Numbers a slot's kind does not use are NaN, from the first one on.
    const auto unused_from = [&](int component) {
      for (; component < int(std::size(numbers_)); ++component) numbers_[component][slot] = kNaN;
    };
    if (const auto* triangle = exactly<Triangle>(shape)) {
      if (triangle->degenerate()) {
        unused_from(0);  // never hit, as Triangle::intersect
        continue;
      }
      if (&triangle->mesh() != last_mesh) {
        const auto numbered = mesh_numbers.emplace(&triangle->mesh(), std::uint16_t(piece.meshes.size()));
        if (numbered.second && piece.meshes.size() < kNoMesh) piece.meshes.push_back(&triangle->mesh());
        last_mesh = &triangle->mesh();
        last_mesh_number = numbered.first->second;
      }
      if (last_mesh_number < kNoMesh) {
        slots_[slot].mesh = last_mesh_number;
        slots_[slot].analytic = triangle->face();
      }
      const Vec3 a = triangle->vertex_a(), e1 = triangle->edge_ab(), e2 = triangle->edge_ac();
      for (int axis = 0; axis < 3; ++axis) {
        numbers_[axis][slot] = a[axis];
        numbers_[3 + axis][slot] = e1[axis];
        numbers_[6 + axis][slot] = e2[axis];
      }
      continue;
    }
    if (const auto* sphere = exactly<Sphere>(shape)) {
      slots_[slot].kind = Kind::kSphere;
      slots_[slot].analytic = std::uint32_t(piece.spheres.size());
      piece.spheres.push_back({sphere->center(), sphere->radius()});
      for (int axis = 0; axis < 3; ++axis) numbers_[axis][slot] = sphere->center()[axis];
      numbers_[3][slot] = sphere->radius() * sphere->radius();  // as sphere_nearest_t squares it
      unused_from(4);
    } else if (const auto* box = exactly<Box>(shape)) {
      slots_[slot].kind = Kind::kBox;
      slots_[slot].analytic = std::uint32_t(piece.boxes.size());
      piece.boxes.push_back({box->min(), box->max()});
      for (int axis = 0; axis < 3; ++axis) {
        numbers_[axis][slot] = box->min()[axis];
        numbers_[3 + axis][slot] = box->max()[axis];
      }
      unused_from(6);
    } else if (const auto* cylinder = exactly<Cylinder>(shape)) {
      slots_[slot].kind = Kind::kCylinder;
      slots_[slot].analytic = std::uint32_t(piece.cylinders.size());
      piece.cylinders.push_back({cylinder->base(), cylinder->axis(), cylinder->radius()});
      Vec3 lo, hi;
      cylinder_test_bounds(cylinder->base(), cylinder->axis(), cylinder->radius(), lo, hi);
      for (int axis = 0; axis < 3; ++axis) {
        numbers_[axis][slot] = lo[axis];
        numbers_[3 + axis][slot] = hi[axis];
      }
      unused_from(6);
    } else {
      throw std::logic_error("PackedPrimitives: a shape of a kind it does not know");
    }
    kinds_[slot] = slots_[slot].kind;
  }
}

// From a piece's own numbering of its analytic shapes and meshes to the whole's.
void PackedPrimitives::renumber_slots(std::size_t begin, std::size_t end, const Piece& piece) {
  for (std::size_t slot = begin; slot < end; ++slot) {
    Slot& s = slots_[slot];
    switch (s.kind) {
      case Kind::kTriangle:
        if (s.mesh == kNoMesh) break;
        s.mesh = piece.mesh_numbers[s.mesh];
        if (s.mesh == kNoMesh) s.analytic = 0;  // past the meshes the index can tell
        break;
      case Kind::kSphere: s.analytic += piece.first_sphere; break;
      case Kind::kBox: s.analytic += piece.first_box; break;
      case Kind::kCylinder: s.analytic += piece.first_cylinder; break;
    }
  }
}

bool PackedPrimitives::test_analytic(const Ray& ray, const Vec3& inverse_direction, std::uint32_t slot,
                                     ClosestSoFar& best) const {
  // Ties must still be seen, so the interval reaches one step past the best t.
  const Interval interval{best.t_min, best.search_limit()};
  double t = 0;
  int axis = 0;  // a box's: the face's axis and outward sign, which its hit record is made of
  double outward = 0;
  bool hit = false;
  switch (slots_[slot].kind) {
    case Kind::kSphere: {
      const SphereData& s = spheres_[slots_[slot].analytic];
      hit = sphere_nearest_t(s.center, s.radius, ray, interval, t);
      break;
    }
    case Kind::kBox: {
      const BoxData& b = boxes_[slots_[slot].analytic];
      hit = box_nearest_t(b.min, b.max, ray, inverse_direction, interval, t, axis, outward);
      break;
    }
    case Kind::kCylinder: {
      const CylinderData& c = cylinders_[slots_[slot].analytic];
      Vec3 normal;
      hit = cylinder_nearest_t(c.base, c.axis, c.radius, ray, inverse_direction, interval, t, normal);
      break;
    }
    case Kind::kTriangle: break;
  }
  if (!hit || !best.improved_by(t, slots_[slot].scene_index)) return false;
  best.take(t, slots_[slot].scene_index, slot, double(axis), outward);
  return true;
}

// Built for AVX-512, AVX2 and plain x86-64, and chosen when the program starts: the same
// lane arithmetic either way, so the same answers.
RAYCAST_SIMD_CLONES void PackedPrimitives::closest_in_range(const Ray* rays, const Vec3* inverse_directions,
                                                            int ray_count, std::uint32_t first, std::uint32_t count,
                                                            ClosestSoFar* best) const {
  closest_in_range_inline(rays, inverse_directions, ray_count, first, count, best);
}

void PackedPrimitives::ask_for_faces(const ClosestSoFar* best, int count) const {
  // A hit's slot is in the cache: the query read it to take the hit.
  for (int i = 0; i < count; ++i) {
    if (!best[i].found) continue;
    const Slot& slot = slots_[best[i].slot];
    __builtin_prefetch(&shapes_[best[i].index]);
    if (slot.mesh != kNoMesh) __builtin_prefetch(&meshes_[slot.mesh]->faces[slot.analytic]);
  }
}

void PackedPrimitives::ask_for_normals(const ClosestSoFar* best, int count) const {
  for (int i = 0; i < count; ++i) {
    if (!best[i].found) continue;
    const Slot& slot = slots_[best[i].slot];
    if (slot.mesh == kNoMesh) continue;
    const TriangleMesh& mesh = *meshes_[slot.mesh];
    if (mesh.normals.empty()) continue;
    for (const std::uint32_t vertex : mesh.faces[slot.analytic]) __builtin_prefetch(&mesh.normals[vertex]);
  }
}

std::optional<SceneHit> PackedPrimitives::resolve(const Ray& ray, const ClosestSoFar& best) const {
  if (!best.found) return std::nullopt;
  const std::uint32_t slot = best.slot;
  if (slots_[slot].mesh != kNoMesh) {
    // best's t, u and v are triangle_hit's, as in Triangle::intersect; the edges its packed copy.
    const Vec3 e1(numbers_[3][slot], numbers_[4][slot], numbers_[5][slot]);
    const Vec3 e2(numbers_[6][slot], numbers_[7][slot], numbers_[8][slot]);
    const TriangleMesh& mesh = *meshes_[slots_[slot].mesh];
    return SceneHit{Triangle::hit_record(ray, best.t, best.u, best.v, e1, e2, mesh.faces[slots_[slot].analytic], mesh,
                                         shapes_[best.index].get()),
                    best.index};
  }
  // A box's or a sphere's record from what test_analytic found: a box's face in u and v.
  const Shape* shape = shapes_[best.index].get();
  if (slots_[slot].kind == Kind::kBox)
    return SceneHit{Box::hit_record(ray, best.t, int(best.u), best.v, shape), best.index};
  if (slots_[slot].kind == Kind::kSphere)
    return SceneHit{Sphere::hit_record(ray, best.t, spheres_[slots_[slot].analytic].center, shape), best.index};
  const Interval around{best.t_min, best.search_limit()};
  std::optional<Hit> hit = shape->intersect(ray, around);
  if (!hit) return std::nullopt;  // cannot happen: the same code found it a moment ago
  return SceneHit{*hit, best.index};
}

}  // namespace raycast
