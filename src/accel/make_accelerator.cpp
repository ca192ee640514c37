// The one place that maps an accelerator's name to its type.
#include "accel/accelerator.h"
#include "accel/kdbvh.h"
#include "accel/linear_list.h"

namespace raycast {

std::string accel_name(AccelKind kind) {
  switch (kind) {
    case AccelKind::kLinear: return "linear";
    case AccelKind::kKdBvh: return "kdbvh";
  }
  return "unknown";
}

std::optional<AccelKind> parse_accel_name(const std::string& name) {
  if (name == "linear") return AccelKind::kLinear;
  if (name == "kdbvh") return AccelKind::kKdBvh;
  return std::nullopt;
}

std::unique_ptr<Accelerator> make_accelerator(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes) {
  switch (kind) {
    case AccelKind::kLinear: return std::make_unique<LinearList>(shapes);
    case AccelKind::kKdBvh: return std::make_unique<KdBvh>(shapes);
  }
  return nullptr;
}

}  // namespace raycast
