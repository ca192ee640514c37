#include "scene/distinct_vertices.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace raycast {

DistinctVertices distinct_vertices(const float* positions, const float* normals, std::uint32_t vertex_count) {
  // Bytes, not values: -0 and 0 stay apart and a NaN equals itself, so the order below is a
  // strict weak order whatever the file holds, and equal means the same bits.
  const auto compare = [&](std::uint32_t x, std::uint32_t y) {
    const int by_position =
        std::memcmp(positions + 3 * std::size_t(x), positions + 3 * std::size_t(y), 3 * sizeof(float));
    if (by_position != 0 || normals == nullptr) return by_position;
    return std::memcmp(normals + 3 * std::size_t(x), normals + 3 * std::size_t(y), 3 * sizeof(float));
  };

  // Sorted, equal vertices lie together, the first appearance first: 8 bytes a vertex, where a
  // hash table would take several times that.
  DistinctVertices out;
  out.index.resize(vertex_count);
  {
    std::vector<std::uint32_t> order(vertex_count);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
      const int c = compare(x, y);
      return c != 0 ? c < 0 : x < y;
    });
    std::uint32_t first = 0;  // the first appearance of the current run of equal vertices
    for (std::size_t i = 0; i < order.size(); ++i) {
      if (i == 0 || compare(order[i - 1], order[i]) != 0) first = order[i];
      out.index[order[i]] = first;
    }
  }
  // Now index[v] is the first appearance of v's vertex, never later than v: numbering in file
  // order turns the first appearances into 0, 1, 2, ... and each later one into its first's number.
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    out.index[v] = out.index[v] == v ? out.count++ : out.index[out.index[v]];
  }
  return out;
}

}  // namespace raycast
