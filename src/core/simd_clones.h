// The functions built three times, for AVX-512 (x86-64-v4: its 32 vector registers hold a packet's
// rays without spilling), for AVX2 and for plain x86-64, the best one the CPU can run being picked
// when the program is loaded (GCC's target_clones, on the definition only).
//
// With clang they are built once, for the build's own target (plain x86-64): Debian 12's clang 14
// wants the attribute on every declaration, and then builds clones of these member functions that
// miss hits the single builds find (the accelerator tests fail). clang only compiles the test
// command's sanitizer builds.
#pragma once

#if defined(__clang__)
#define RAYCAST_SIMD_CLONES
#else
#define RAYCAST_SIMD_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#endif
