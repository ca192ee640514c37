#include "bench/memory_meter.h"

#include <malloc.h>
#include <unistd.h>

#include <fstream>

namespace raycast {

MemoryMeter::MemoryMeter() : start_(read_now()) {}

MemoryUse MemoryMeter::used() const {
  const Reading now = read_now();
  MemoryUse use;
  use.heap_bytes = now.heap_bytes - start_.heap_bytes;
  use.resident_bytes = now.resident_bytes - start_.resident_bytes;
  return use;
}

MemoryMeter::Reading MemoryMeter::read_now() {
  malloc_trim(0);
  Reading reading;
  const struct mallinfo2 heap = mallinfo2();  // sums every arena, so a build's worker threads count too
  reading.heap_bytes = static_cast<long long>(heap.uordblks + heap.hblkhd);
  // statm: total program size, then resident pages.
  long long total_pages = 0, resident_pages = 0;
  std::ifstream("/proc/self/statm") >> total_pages >> resident_pages;
  reading.resident_bytes = resident_pages * static_cast<long long>(sysconf(_SC_PAGESIZE));
  return reading;
}

}  // namespace raycast
