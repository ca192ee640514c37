// Which vertices of a mesh file are really one vertex: the same position and the same normal,
// bit for bit. The mesh loader keeps one copy of each, so that faces share their corners.
//
// Assimp's JoinIdenticalVertices does this too, but it holds a working copy of every vertex
// with every attribute Assimp knows (about 300 bytes each) and was the whole load's peak of
// memory; and it merges vertices that are merely within an epsilon, which would move a corner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace raycast {

struct DistinctVertices {
  std::vector<std::uint32_t> index;  // per file vertex: its number among the distinct ones
  std::uint32_t count = 0;           // how many distinct vertices there are
};

// positions and normals hold x y z per vertex (normals may be null: positions alone decide).
// Distinct vertices are numbered in the order of their first appearance.
DistinctVertices distinct_vertices(const float* positions, const float* normals, std::uint32_t vertex_count);

}  // namespace raycast
