// Vector and box types shared by every layer, and the one tolerance of the ray caster.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace raycast {

using Vec3 = Eigen::Vector3d;      // points and directions, world space
using Vec3f = Eigen::Vector3f;     // colours and stored normals
using Box3 = Eigen::AlignedBox3d;  // axis-aligned bounding box, world space
using Quat = Eigen::Quaterniond;   // orientation, used exactly as written (never normalised)

// A hit must lie at least this far along the ray. Without it, a ray leaving a surface
// (or a rounding error at the eye) would find the surface it starts on again at t ~ 1e-15.
// Scene units are metres-like (a room of ~10 units), so 1e-4 is far below any feature size.
constexpr double kRayEpsilon = 1e-4;

}  // namespace raycast
