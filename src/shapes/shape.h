// The geometry interface every shape implements: intersection and bounds, nothing else.
#pragma once

#include <optional>
#include <typeinfo>

#include "core/hit.h"
#include "core/ray.h"

namespace raycast {

class Shape {
 public:
  virtual ~Shape() = default;

  // The nearest hit with interval.min < t < interval.max, or nothing. A ray that starts
  // inside a solid finds its far side. hit.shape is set to this shape.
  virtual std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const = 0;

  // A box containing every point of the shape (world space).
  virtual Box3 bounds() const = 0;
};

// The shape's bounds rounded outwards to float: the boxes of Eigen's KdBVH<float, 3, ...>.
Eigen::AlignedBox3f bounding_box(const Shape* shape);

// The shape as a T when it is exactly a T, else null. Every shape class is final, so comparing
// type_info is enough: far cheaper than dynamic_cast when the accelerators sort a million triangles.
template <typename T>
const T* exactly(const Shape* shape) {
  return typeid(*shape) == typeid(T) ? static_cast<const T*>(shape) : nullptr;
}

}  // namespace raycast
