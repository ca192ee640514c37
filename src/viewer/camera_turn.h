// Turning the view with the mouse: a drag yaws about the world's up and pitches about the
// camera's own right axis, so the horizon stays level however long the drag goes on.
#pragma once

#include "core/math.h"
#include "scene/camera.h"

namespace raycast {

// The orientation after turning yaw radians about world +z (the scenes are z-up; positive
// turns the view to the left) and pitch radians about the camera's right axis (positive looks
// up). Both are unit rotations, so an unnormalised orientation keeps its norm.
Quat turned_orientation(const Quat& orientation, double yaw_radians, double pitch_radians);

// The radians one window pixel of a left drag turns the view: a drag across the window's
// height turns it by the camera's vertical field of view (2 atan ry), so that what is under the
// cursor stays about under it, in a small window as in a large one (a fixed rate a pixel would turn
// a large window's view half round for a drag across it).
double turn_per_pixel(double ry, int window_height);

// The right drag: the same yaw and pitch turn the eye around centre too, so the camera swings
// round it like a satellite: centre keeps its distance and its place in the picture.
Camera orbited_camera(const Camera& camera, const Vec3& centre, double yaw_radians, double pitch_radians);

}  // namespace raycast
