// distinct_vertices: one number per vertex that is the same bit for bit, in order of first
// appearance, with hand-written vertex lists as the truth.
#include "scene/distinct_vertices.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using raycast::distinct_vertices;
using raycast::DistinctVertices;

TEST_CASE("Distinct vertices: equal positions and normals are one vertex, numbered by first appearance",
          "[scene][mesh]") {
  // Vertices 0 and 2 are equal, 1 and 3 are equal, 4 has 0's position with another normal.
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0};
  const std::vector<float> normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 1, 0};
  const DistinctVertices distinct = distinct_vertices(positions.data(), normals.data(), 5);
  CHECK(distinct.count == 3);
  CHECK(distinct.index == std::vector<std::uint32_t>{0, 1, 0, 1, 2});
}

TEST_CASE("Distinct vertices: without normals the positions alone decide", "[scene][mesh]") {
  const std::vector<float> positions = {2, 0, 0, 1, 0, 0, 2, 0, 0};
  const DistinctVertices distinct = distinct_vertices(positions.data(), nullptr, 3);
  CHECK(distinct.count == 2);
  CHECK(distinct.index == std::vector<std::uint32_t>{0, 1, 0});
}

TEST_CASE("Distinct vertices: bits decide, not values (0 and -0 apart, a NaN equals itself)", "[scene][mesh]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> positions = {0, 0, 0, -0.0f, 0, 0, nan, 0, 0, nan, 0, 0, 1, 0, 0};
  const DistinctVertices distinct = distinct_vertices(positions.data(), nullptr, 5);
  CHECK(distinct.count == 4);
  CHECK(distinct.index == std::vector<std::uint32_t>{0, 1, 2, 2, 3});
}

TEST_CASE("Distinct vertices: an empty mesh has none", "[scene][mesh]") {
  const DistinctVertices distinct = distinct_vertices(nullptr, nullptr, 0);
  CHECK(distinct.count == 0);
  CHECK(distinct.index.empty());
}
