#include "scene/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <utility>

#include "scene/distinct_vertices.h"
#include "scene/isolated_call.h"
#include "scene/mesh_file_check.h"
#include "scene/mesh_transfer.h"
#include "shapes/triangle.h"

namespace raycast {

namespace {

// Triangulate splits polygons; GenSmoothNormals adds normals only to meshes that have none
// (averaged across faces that share a position, which it finds itself); ValidateDataStructure
// rejects files whose indices point outside their vertex arrays. No JoinIdenticalVertices: its
// working copy was the load's peak of memory, and distinct_vertices does the sharing instead.
// No PreTransformVertices: the node hierarchy is walked below, so each node's transform is ours.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_ValidateDataStructure;

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  // aiMatrix4x4 is row-major and acts on column vectors (translation in a4, b4, c4).
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) transform.matrix()(row, col) = m[row][col];
  }
  return transform;
}

Vec3 to_eigen(const aiVector3D& v) { return Vec3(v.x, v.y, v.z); }

// A normal carried by a transform: the inverse transpose keeps it perpendicular to the face
// under non-uniform scales. A zero or non-finite result is stored as zero: each face that uses
// the vertex then takes its own face normal (TriangleMesh's contract).
Vec3 world_normal(const Eigen::Matrix3d& normal_from_file, const aiVector3D& normal) {
  const Vec3 n = normal_from_file * to_eigen(normal);
  const double length = n.norm();
  if (!(length > 0) || !std::isfinite(length)) return Vec3::Zero();
  return n / length;
}

// One use of an Assimp mesh by a node: the same aiMesh may hang under several nodes.
struct MeshInstance {
  const aiMesh* mesh;
  Eigen::Affine3d world_from_mesh;
  DistinctVertices distinct;  // which of its vertices are one (filled in after the walk)
};

static_assert(sizeof(aiVector3D) == 3 * sizeof(float), "distinct_vertices reads Assimp's vectors as float x y z");

DistinctVertices distinct_vertices_of(const aiMesh& mesh) {
  const auto* positions = reinterpret_cast<const float*>(mesh.mVertices);
  const auto* normals = reinterpret_cast<const float*>(mesh.mNormals);
  return distinct_vertices(positions, normals, mesh.mNumVertices);
}

// Depth first with an explicit stack, so a deeply nested file cannot exhaust the call stack.
std::vector<MeshInstance> mesh_instances(const aiScene& scene, const Eigen::Affine3d& world_from_file) {
  std::vector<MeshInstance> instances;
  std::vector<std::pair<const aiNode*, Eigen::Affine3d>> pending = {
      {scene.mRootNode, world_from_file * to_eigen(scene.mRootNode->mTransformation)}};
  while (!pending.empty()) {
    const auto [node, world_from_node] = pending.back();
    pending.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      if (node->mMeshes[i] >= scene.mNumMeshes) continue;
      instances.push_back({scene.mMeshes[node->mMeshes[i]], world_from_node, {}});
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      const aiNode* child = node->mChildren[i];
      pending.emplace_back(child, world_from_node * to_eigen(child->mTransformation));
    }
  }
  return instances;
}

// Appends each distinct vertex of the instance, carried to world space, and each face that has area.
void add_instance(const MeshInstance& instance, TriangleMesh& out, std::size_t& degenerate_skipped) {
  const aiMesh& mesh = *instance.mesh;
  const Eigen::Affine3d& world_from_mesh = instance.world_from_mesh;
  // A singular transform (scale 0) has no inverse; its faces are all degenerate anyway.
  const double determinant = world_from_mesh.linear().determinant();
  const bool invertible = determinant != 0 && std::isfinite(determinant);
  Eigen::Matrix3d normal_from_file = Eigen::Matrix3d::Zero();
  if (invertible) normal_from_file = world_from_mesh.linear().inverse().transpose();
  const bool has_normals = mesh.mNormals != nullptr && invertible;
  const auto first = std::uint32_t(out.positions.size());
  const std::vector<std::uint32_t>& distinct = instance.distinct.index;
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    if (distinct[v] != out.positions.size() - first) continue;  // a copy of an earlier vertex
    out.positions.push_back(world_from_mesh * to_eigen(mesh.mVertices[v]));
    out.normals.push_back(has_normals ? world_normal(normal_from_file, mesh.mNormals[v]) : Vec3::Zero());
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    // Points and lines survive triangulation; they have no area to hit.
    if (face.mNumIndices != 3) continue;
    const unsigned* index = face.mIndices;
    // Validation has checked the indices already; this keeps a bad file from reading memory
    // even if an importer slips past it.
    if (index[0] >= mesh.mNumVertices || index[1] >= mesh.mNumVertices || index[2] >= mesh.mNumVertices) {
      continue;
    }
    const TriangleMesh::Face corners = {first + distinct[index[0]], first + distinct[index[1]],
                                        first + distinct[index[2]]};
    const Vec3& a = out.positions[corners[0]];
    const Vec3& b = out.positions[corners[1]];
    const Vec3& c = out.positions[corners[2]];
    // A vertex at infinity or NaN spans no usable area either.
    if (!(a.allFinite() && b.allFinite() && c.allFinite()) || Triangle::is_degenerate(a, b, c)) {
      ++degenerate_skipped;
      continue;
    }
    out.faces.push_back(corners);
  }
}

// The file must be a readable regular file before Assimp sees it, so that its own "unable
// to open" message is never the only clue.
void check_readable(const std::string& file_path) {
  std::error_code error;
  const std::filesystem::path path(file_path);
  if (!std::filesystem::exists(path, error)) {
    throw MeshError("cannot read mesh '" + file_path + "': no such file");
  }
  if (!std::filesystem::is_regular_file(path, error)) {
    throw MeshError("cannot read mesh '" + file_path + "': not a regular file");
  }
  if (!std::ifstream(path, std::ios::binary)) {
    throw MeshError("cannot read mesh '" + file_path + "': permission denied or unreadable");
  }
}

// Assimp's part, run in the child process: the file into one TriangleMesh.
void read_with_assimp(const std::string& file_path, const Eigen::Affine3d& world_from_file, TriangleMesh& mesh,
                      std::size_t& degenerate_skipped) {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file_path, kImportFlags);
  } catch (const std::bad_alloc&) {
    throw;  // the memory limit: call_isolated says so in its own words
  } catch (const std::exception& error) {
    throw MeshError(error.what());
  }
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const std::string reason = importer.GetErrorString();
    // Assimp catches its own allocation failures and reports them as this text: the memory limit.
    if (reason == std::bad_alloc().what()) throw std::bad_alloc();
    throw MeshError(reason.empty() ? std::string("not a mesh file Assimp can read") : reason);
  }

  // Every instance's vertices go into one TriangleMesh, sized up front, so that no vector
  // holds twice its size while it grows.
  std::vector<MeshInstance> instances = mesh_instances(*scene, world_from_file);
  std::size_t vertex_count = 0, face_count = 0;
  for (MeshInstance& instance : instances) {
    instance.distinct = distinct_vertices_of(*instance.mesh);
    vertex_count += instance.distinct.count;
    face_count += instance.mesh->mNumFaces;
  }
  if (vertex_count > std::numeric_limits<std::uint32_t>::max())
    throw MeshError("more vertices than 32-bit indices can address");
  mesh.positions.reserve(vertex_count);
  mesh.normals.reserve(vertex_count);
  mesh.faces.reserve(face_count);
  for (const MeshInstance& instance : instances) add_instance(instance, mesh, degenerate_skipped);
}

// How long and how much memory Assimp may take for a file of this size: far more than a good
// file needs (the 70,000-triangle bunny takes a third of a second and a few tens of MB), far
// less than a hang or a runaway allocation would go on to take.
IsolationLimits limits_for(std::uintmax_t file_bytes) {
  IsolationLimits limits;
  limits.seconds = 5 + double(file_bytes) / 10e6;
  limits.address_space_bytes = (2ull << 30) + 40 * std::uint64_t(file_bytes);
  return limits;
}

}  // namespace

LoadedMesh load_mesh(const std::string& file_path, const Eigen::Affine3d& world_from_file) {
  check_readable(file_path);
  const std::uintmax_t file_bytes = check_mesh_file(file_path);
  // Assimp reads in a child process: a file it hangs, crashes or aborts on, or that asks it for
  // more memory than the machine has, costs that child and not raycast (see scenes/README.md).
  std::string answer;
  try {
    answer = call_isolated(
        [&](std::string& out) {
          TriangleMesh read;
          std::size_t skipped = 0;
          read_with_assimp(file_path, world_from_file, read, skipped);
          encode_mesh(read, skipped, out);
        },
        limits_for(file_bytes));
  } catch (const IsolatedCallError& error) {
    throw MeshError("cannot read mesh '" + file_path + "': the reader (Assimp) failed: " + error.what());
  }
  LoadedMesh out;
  out.mesh = std::make_unique<TriangleMesh>();
  TriangleMesh& mesh = *out.mesh;
  if (!decode_mesh(answer, mesh, out.degenerate_skipped))
    throw MeshError("cannot read mesh '" + file_path + "': the reader's answer was cut short");

  out.triangles.reserve(mesh.faces.size());
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) out.triangles.push_back(std::make_unique<Triangle>(mesh, f));
  if (out.triangles.empty() && out.degenerate_skipped == 0) {
    throw MeshError("'" + file_path + "' holds no triangles (only points, lines or nothing)");
  }
  return out;
}

}  // namespace raycast
