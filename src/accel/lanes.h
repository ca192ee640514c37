// Four doubles side by side, and the mask their comparisons give (GCC's vector extensions):
// the compiler uses whatever SIMD the function is built for, AVX-512, AVX2 or SSE2, with lane by lane
// IEEE arithmetic, so every path computes the same bits.
#pragma once

#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace raycast {

constexpr int kLanes = 4;
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
typedef long LaneMask __attribute__((vector_size(kLanes * sizeof(long))));

// Inline and by reference, so that each target clone keeps the vectors in its own registers.
inline void load(Lanes& lanes, const double* from) {
  std::memcpy(&lanes, from, sizeof lanes);  // unaligned: a leaf may start at any slot
}

// One bit per lane that is set in mask. SSE2's movemask on each half: SSE2 is part of every
// x86-64, so every build of a target-cloned function may use it (the lane by lane version is
// three times the instructions).
inline unsigned lane_bits(const LaneMask& mask) {
#if defined(__SSE2__)
  __m128d halves[2];
  std::memcpy(halves, &mask, sizeof halves);
  return unsigned(_mm_movemask_pd(halves[0])) | unsigned(_mm_movemask_pd(halves[1])) << 2;
#else
  return unsigned(mask[0] & 1) | unsigned(mask[1] & 2) | unsigned(mask[2] & 4) | unsigned(mask[3] & 8);
#endif
}

}  // namespace raycast
