// How much memory something allocated, measured two ways around it, like a Stopwatch for bytes:
// the heap in use (glibc's mallinfo2: every malloc and operator new, to the byte, but blind to
// memory a library maps itself) and the resident set (/proc/self/statm: every page touched,
// mmap'd or not, but in whole pages and disturbed by whatever else the process frees).
#pragma once

#include <cstddef>
#include <string>

namespace raycast {

struct MemoryUse {
  long long heap_bytes = 0;      // growth of malloc's bytes in use (uordblks + hblkhd)
  long long resident_bytes = 0;  // growth of the resident set

  // The larger of the two: what the structure certainly costs. The heap figure misses memory
  // mapped outside malloc (Embree's own allocator); the resident figure misses nothing the
  // structure touched, once free memory has been given back to the system before each reading.
  long long trusted_bytes() const { return heap_bytes > resident_bytes ? heap_bytes : resident_bytes; }
  std::string trusted_source() const { return heap_bytes >= resident_bytes ? "heap" : "resident"; }
};

class MemoryMeter {
 public:
  MemoryMeter();           // reads both figures now
  MemoryUse used() const;  // their growth since the constructor

 private:
  struct Reading {
    long long heap_bytes = 0;
    long long resident_bytes = 0;
  };
  // malloc_trim first, so that freed memory is not counted as resident and what the measured
  // code allocates again shows up as new pages.
  static Reading read_now();
  Reading start_;
};

}  // namespace raycast
