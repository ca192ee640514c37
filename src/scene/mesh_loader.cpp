#include "scene/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

#include "shapes/triangle.h"

namespace raycast {

namespace {

// Triangulate splits polygons; GenSmoothNormals adds normals only to meshes that have none;
// JoinIdenticalVertices lets those normals average across faces that share a position;
// ValidateDataStructure rejects files whose indices point outside their vertex arrays.
// No PreTransformVertices: the node hierarchy is walked below, so each node's transform is ours.
constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                                  aiProcess_ValidateDataStructure;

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
// under non-uniform scales. A zero or non-finite result falls back to the face normal.
Vec3 world_normal(const Eigen::Matrix3d& normal_from_file, const aiVector3D& normal, const Vec3& face) {
  const Vec3 n = normal_from_file * to_eigen(normal);
  const double length = n.norm();
  if (!(length > 0) || !std::isfinite(length)) return face;
  return n / length;
}

void add_triangles(const aiMesh& mesh, const Eigen::Affine3d& world_from_mesh, LoadedMesh& out) {
  // A singular transform (scale 0) has no inverse; its faces are all degenerate anyway.
  const double determinant = world_from_mesh.linear().determinant();
  const bool invertible = determinant != 0 && std::isfinite(determinant);
  Eigen::Matrix3d normal_from_file = Eigen::Matrix3d::Zero();
  if (invertible) normal_from_file = world_from_mesh.linear().inverse().transpose();
  const bool has_normals = mesh.mNormals != nullptr && invertible;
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
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = world_from_mesh * to_eigen(mesh.mVertices[index[k]]);
    // A vertex at infinity or NaN spans no usable area either.
    if (!(p[0].allFinite() && p[1].allFinite() && p[2].allFinite()) || Triangle::is_degenerate(p[0], p[1], p[2])) {
      ++out.degenerate_skipped;
      continue;
    }
    const Vec3 face_normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    Vec3 n[3] = {face_normal, face_normal, face_normal};
    if (has_normals) {
      for (int k = 0; k < 3; ++k) {
        n[k] = world_normal(normal_from_file, mesh.mNormals[index[k]], face_normal);
      }
    }
    out.triangles.push_back(std::make_unique<Triangle>(p[0], p[1], p[2], n[0], n[1], n[2]));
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

}  // namespace

LoadedMesh load_mesh(const std::string& file_path, const Eigen::Affine3d& world_from_file) {
  check_readable(file_path);
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file_path, kImportFlags);
  } catch (const std::exception& error) {
    throw MeshError("cannot read mesh '" + file_path + "': " + error.what());
  }
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const std::string reason = importer.GetErrorString();
    throw MeshError("cannot read mesh '" + file_path +
                    "': " + (reason.empty() ? std::string("not a mesh file Assimp can read") : reason));
  }

  // Depth first with an explicit stack, so a deeply nested file cannot exhaust the call stack.
  LoadedMesh out;
  std::vector<std::pair<const aiNode*, Eigen::Affine3d>> pending = {
      {scene->mRootNode, world_from_file * to_eigen(scene->mRootNode->mTransformation)}};
  while (!pending.empty()) {
    const auto [node, world_from_node] = pending.back();
    pending.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      if (node->mMeshes[i] >= scene->mNumMeshes) continue;
      add_triangles(*scene->mMeshes[node->mMeshes[i]], world_from_node, out);
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) {
      const aiNode* child = node->mChildren[i];
      pending.emplace_back(child, world_from_node * to_eigen(child->mTransformation));
    }
  }
  if (out.triangles.empty() && out.degenerate_skipped == 0) {
    throw MeshError("'" + file_path + "' holds no triangles (only points, lines or nothing)");
  }
  return out;
}

}  // namespace raycast
