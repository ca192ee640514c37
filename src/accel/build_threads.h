// The cores the accelerators' builds use, and a loop shared among them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

#include "accel/build_pool.h"

namespace raycast {

// Asked once: std::thread::hardware_concurrency reads a file under /sys each time, and the builder
// asks for every node.
inline int build_threads() {
  static const int threads = std::max(1, int(std::thread::hardware_concurrency()));
  return threads;
}

// Shapes or slots too few to be worth a core of their own: handing a piece to another thread
// costs some microseconds, and its first touch of memory more.
constexpr std::size_t kMinPiece = 16384;

// How many pieces a pass over count items is cut into: one per core, none smaller than kMinPiece.
inline std::size_t piece_count(std::size_t count) {
  return std::max<std::size_t>(1, std::min(std::size_t(build_threads()), count / kMinPiece));
}

// Where piece piece of pieces pieces of [0, count) begins (piece == pieces: count).
inline std::size_t piece_start(std::size_t count, std::size_t piece, std::size_t pieces) {
  return count * piece / pieces;
}

// work(piece, begin, end) for each of pieces pieces of [0, count), side by side on the build
// pool's threads (build_pool.h); the calling thread takes the first piece. The same count and
// pieces always give the same pieces. They must share nothing they write. What a piece throws
// is thrown here once all have ended.
template <typename Work>
void in_pieces(std::size_t count, std::size_t pieces, const Work& work) {
  std::vector<std::exception_ptr> failed(pieces);
  BuildPool::shared().run(int(pieces), [&](int part) {
    const std::size_t piece = std::size_t(part);
    try {
      work(piece, piece_start(count, piece, pieces), piece_start(count, piece + 1, pieces));
    } catch (...) {
      failed[piece] = std::current_exception();
    }
  });
  for (const std::exception_ptr& failure : failed)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace raycast
