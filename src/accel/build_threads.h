// The cores the accelerators' builds use, and a loop shared among them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace raycast {

inline int build_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }

// How many pieces in_pieces cuts count into: one per core, none smaller than min_piece (a thread
// costs some tens of microseconds to start).
inline std::size_t piece_count(std::size_t count, std::size_t min_piece) {
  return std::max<std::size_t>(1, std::min(std::size_t(build_threads()), count / min_piece));
}

// work(piece, begin, end) for each of pieces pieces of [0, count), each on a thread of its own; the
// calling thread takes the first piece. The same count and pieces always give the same pieces.
// They must share nothing they write. What a piece throws is thrown here once all have ended.
template <typename Work>
void in_pieces(std::size_t count, std::size_t pieces, const Work& work) {
  std::vector<std::exception_ptr> failed(pieces);
  const auto run = [&](std::size_t piece) {
    try {
      work(piece, count * piece / pieces, count * (piece + 1) / pieces);
    } catch (...) {
      failed[piece] = std::current_exception();
    }
  };
  std::vector<std::thread> helpers;
  for (std::size_t piece = 1; piece < pieces; ++piece) helpers.emplace_back(run, piece);
  run(0);
  for (std::thread& helper : helpers) helper.join();
  for (const std::exception_ptr& failure : failed)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace raycast
