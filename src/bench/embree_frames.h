// The yardstick's Embree frames: a frame of primary rays through Embree the way a user of it
// writes one, each ray generated in float from the frame's camera axes, traced with a coherent
// context, and its raw hit (t, geometry, primitive) stored. One ray at a time (rtcIntersect1) or
// in packets of a tile's rays (rtcIntersect8: 4x2 pixels, rtcIntersect16: 4x4).
#pragma once

#include <cstdint>
#include <vector>

#include "accel/embree_scene.h"
#include "scene/camera.h"

namespace raycast {

struct EmbreeRawHit {
  float t = 0;
  unsigned geom_id = RTC_INVALID_GEOMETRY_ID;  // RTC_INVALID_GEOMETRY_ID: missed
  unsigned prim_id = 0;
};

// Rays per call: 1, 8 or 16 (any other is std::invalid_argument).
void embree_frame(const EmbreeScene& scene, const ImageRays& rays, int packet, std::vector<EmbreeRawHit>& out);

// Whether this CPU's Embree traces packets of 16 natively (AVX-512), not as two of 8.
bool embree_native_ray16(const EmbreeScene& scene);

}  // namespace raycast
