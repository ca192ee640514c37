// The ORIENT part of the `camera` and `mesh` commands: rotations composed left to right.
#pragma once

#include "core/math.h"
#include "scene/line_reader.h"

namespace raycast {

// Reads the rest of the line as orientation items and returns their product q = q * item,
// starting from the identity:
//   x A | y A | z A   A degrees about that axis
//   q W X Y Z         the quaternion (w, x, y, z) exactly as written, not normalised
//   a A X Y Z         A degrees about the axis (X, Y, Z), normalised
// Course files carry slightly non-unit quaternions (norm 0.9996) and their images were made
// with them unnormalised, so nothing here normalises the product either. An unknown item
// letter, a missing number, a zero axis, or a product whose norm squared lies outside
// [1e-150, 1e150] (q 0 0 0 0, q 1e-100 0 0 0, q 1e100 0 0 0: it would turn nothing, or its
// rays would overflow) throws SceneError with the reader's FILE:LINE.
Quat parse_orientation(LineReader& reader);

}  // namespace raycast
