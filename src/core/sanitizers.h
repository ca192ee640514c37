// Which sanitizer this file is compiled under, as one macro for GCC and clang alike: GCC defines
// __SANITIZE_ADDRESS__ and __SANITIZE_THREAD__, clang 14 answers __has_feature instead.
// RAYCAST_UNDER_SANITIZER is either of them.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define RAYCAST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAYCAST_UNDER_ASAN 1
#endif
#endif

#if defined(__SANITIZE_THREAD__)
#define RAYCAST_UNDER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RAYCAST_UNDER_TSAN 1
#endif
#endif

#if defined(RAYCAST_UNDER_ASAN) || defined(RAYCAST_UNDER_TSAN)
#define RAYCAST_UNDER_SANITIZER 1
#endif
