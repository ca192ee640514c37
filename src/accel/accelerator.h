// The closest-hit query every acceleration structure answers, and the factory that picks one.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/hit.h"
#include "core/ray.h"
#include "shapes/shape.h"

namespace raycast {

// A hit together with the index of its shape in the scene's shape list.
struct SceneHit {
  Hit hit;
  std::size_t shape_index = 0;
};

class Accelerator {
 public:
  virtual ~Accelerator() = default;

  // The hit with the smallest t inside interval; on an exact tie of t, the shape that comes
  // first in the scene. Every accelerator returns the same answer for the same ray.
  virtual std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const = 0;

  virtual std::string name() const = 0;
};

// The accelerators there are, in the order the `b` key cycles through them.
enum class AccelKind { kLinear, kKdBvh };

std::string accel_name(AccelKind kind);  // "linear", "kdbvh"
std::optional<AccelKind> parse_accel_name(const std::string& name);

// Builds the chosen accelerator over shapes (which must outlive it), in scene order.
std::unique_ptr<Accelerator> make_accelerator(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes);

}  // namespace raycast
