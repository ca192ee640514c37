#include "bench/memory_report.h"

#include <cstdio>

namespace raycast {
namespace {

double per_shape(long long bytes, std::size_t shapes) { return shapes ? double(bytes) / double(shapes) : 0; }

std::string cell(const MemoryUse& use, std::size_t shapes) {
  char text[48];
  std::snprintf(text, sizeof text, "%.0f / %.0f", per_shape(use.heap_bytes, shapes),
                per_shape(use.resident_bytes, shapes));
  return text;
}

}  // namespace

const char* const kMemoryNote =
    "bytes_per_shape is the larger of the heap growth (mallinfo2: exact for everything allocated "
    "through malloc/new, which is all of linear, kdbvh and bvh) and the resident-set growth "
    "(/proc/self/statm, after malloc_trim: also sees what Embree maps itself, but counts whole "
    "4 KiB pages, so it is noise at small N); trust it at large N";

Json memory_json(const MemoryUse& use, std::size_t shapes) {
  Json json;
  json["heap_bytes"] = use.heap_bytes;
  json["resident_bytes"] = use.resident_bytes;
  json["heap_bytes_per_shape"] = per_shape(use.heap_bytes, shapes);
  json["resident_bytes_per_shape"] = per_shape(use.resident_bytes, shapes);
  json["bytes_per_shape"] = per_shape(use.trusted_bytes(), shapes);
  json["trusted"] = use.trusted_source();
  return json;
}

std::string memory_table(SweepKind kind, const std::vector<SweepPoint>& points) {
  std::string text = sweep_kind_name(kind) + ": memory in bytes per shape, heap / resident growth\n";
  char line[64];
  std::snprintf(line, sizeof line, "%9s %15s", "N", "shapes");
  text += line;
  for (const AccelInfo& info : accel_table()) {
    std::snprintf(line, sizeof line, " %15s", info.name);
    text += line;
  }
  text += "\n";
  for (const SweepPoint& p : points) {
    std::snprintf(line, sizeof line, "%9zu %15s", p.n, cell(p.scene_memory, p.n).c_str());
    text += line;
    for (const SweepAccel& a : p.accels) {
      std::snprintf(line, sizeof line, " %15s", cell(a.memory, p.n).c_str());
      text += line;
    }
    text += "\n";
  }
  return text +
         "heap: malloc's bytes in use, exact but blind to memory Embree maps itself; resident: pages\n"
         "touched, which sees everything but in whole pages (noise at small N). The larger is trusted.\n";
}

}  // namespace raycast
