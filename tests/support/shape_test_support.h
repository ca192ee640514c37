// Comparisons the shape tests share: hand-computed values are exact up to rounding.
#pragma once

#include <catch2/catch.hpp>

#include "core/math.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

inline Approx exactly(double x) { return Approx(x).epsilon(1e-12).margin(1e-12); }

inline void check_vec(const Vec3& actual, const Vec3& expected) {
  INFO("actual " << actual.transpose() << ", expected " << expected.transpose());
  for (int i = 0; i < 3; ++i) CHECK(actual[i] == exactly(expected[i]));
}

// Stops the test unless actual is within tolerance of expected (their distance).
inline void require_near(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12) {
  CAPTURE(actual.transpose(), expected.transpose());
  REQUIRE((actual - expected).norm() < tolerance);
}

// A mesh of one face over three vertices of its own: a test's triangle that shares nothing is
// Triangle(mesh, 0) over it, with the mesh kept alive beside it.
inline TriangleMesh one_face_mesh(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal_a,
                                  const Vec3& normal_b, const Vec3& normal_c) {
  TriangleMesh mesh;
  mesh.add_face(a, b, c, normal_a, normal_b, normal_c);
  return mesh;
}

}  // namespace raycast
