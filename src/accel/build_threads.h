// The cores the BVH's build uses, and a loop shared among them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace raycast {

inline int build_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }

// work(begin, end) over [0, count) in one piece per core, none smaller than min_piece (a thread
// costs some tens of microseconds to start); the calling thread takes the first piece. The
// pieces must share nothing they write.
template <typename Work>
void in_pieces(std::size_t count, std::size_t min_piece, const Work& work) {
  const std::size_t pieces = std::max<std::size_t>(1, std::min(std::size_t(build_threads()), count / min_piece));
  std::vector<std::thread> helpers;
  for (std::size_t piece = 1; piece < pieces; ++piece)
    helpers.emplace_back([&work, piece, pieces, count] { work(count * piece / pieces, count * (piece + 1) / pieces); });
  work(0, count / pieces);
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace raycast
