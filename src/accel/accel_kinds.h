// The accelerator kinds: one table that the factory, --accel and its help, the `b` key, the
// overlay and the timing all read. Adding a kind is one row here plus its own files.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "accel/accelerator.h"

namespace raycast {

enum class AccelKind { kLinear, kKdBvh, kBvh, kEmbree };

struct AccelInfo {
  AccelKind kind;
  const char* name;         // as typed after --accel and shown in the title, overlay and tables
  const char* description;  // one line, for --help and the README
  // True: the linear list's answer bit for bit (same shape, same t, ties to the earlier shape).
  // False (Embree): the same shape on nearly every ray and t within float rounding.
  bool exact;
  // Builds the structure over shapes (which must outlive it), in scene order.
  std::unique_ptr<Accelerator> (*make)(const std::vector<std::unique_ptr<Shape>>& shapes);
};

// Every kind built in, in the order `b` cycles through them and the timing table lists them.
// The first is the linear list: the reference the others are checked and timed against.
const std::vector<AccelInfo>& accel_table();

// The row of kind; std::invalid_argument for a kind this build lacks.
const AccelInfo& accel_info(AccelKind kind);
std::string accel_name(AccelKind kind);
std::optional<AccelKind> parse_accel_name(const std::string& name);
std::string accel_names(const std::string& separator);  // "linear|kdbvh" for separator "|"
AccelKind next_accel(AccelKind kind);                   // the next row, wrapping around
// Kinds raycast knows but this build lacks (embree when libembree-dev was not found), so that
// asking for one gets "not built in" rather than "unknown".
std::vector<std::string> accels_not_built_in();

std::unique_ptr<Accelerator> make_accelerator(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes);

// A structure and how long building it took: build time is always reported apart from tracing.
struct BuiltAccelerator {
  std::unique_ptr<Accelerator> structure;
  double build_ms = 0;  // wall clock, the whole constructor
};
BuiltAccelerator build_accelerator(AccelKind kind, const std::vector<std::unique_ptr<Shape>>& shapes);

}  // namespace raycast
