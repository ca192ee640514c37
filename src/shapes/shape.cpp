#include "shapes/shape.h"

#include <cmath>
#include <limits>

namespace raycast {

Eigen::AlignedBox3f bounding_box(const Shape* shape) {
  // Rounding a double to the nearest float could move a face inwards by half an ulp and
  // cut off a sliver of the shape, so each bound steps one float further out.
  const Box3 box = shape->bounds();
  Eigen::Vector3f lo, hi;
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::nextafter(static_cast<float>(box.min()[i]), -std::numeric_limits<float>::infinity());
    hi[i] = std::nextafter(static_cast<float>(box.max()[i]), std::numeric_limits<float>::infinity());
  }
  return Eigen::AlignedBox3f(lo, hi);
}

}  // namespace raycast
