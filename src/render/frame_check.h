// Comparing a student's own images of a scene with this program's frame of it (--check):
// which pixels differ, how, and on which shapes, each named by its scene file line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "render/frame.h"
#include "scene/scene.h"

namespace raycast {

// The student's images, each at the frame's size; a PNG is used only where no PFM of the same
// image is given (the PFM says more).
struct TheirImages {
  std::optional<FloatImage> depth_t;    // depth.pfm: one channel, t per pixel, bottom row first
  std::optional<ByteImage> depth_grey;  // depth.png: the depth range's grey, top row first
  std::optional<FloatImage> normal;     // normal.pfm: three channels, the unit normal
  std::optional<ByteImage> normal_rgb;  // normal.png: (N + 1) / 2 in 8 bits, top row first
};

// How far the student's values may be from ours and still agree: float against double arithmetic
// and 8-bit rounding, not mistakes.
struct CheckTolerance {
  double depth_relative = 1e-3;   // a PFM t agrees within 1e-3 x max(1, t)
  int depth_grey_levels = 3;      // a PNG grey agrees within 3 of 255 levels
  double normal_degrees = 1.0;    // a PFM normal agrees within 1 degree
  double normal_png_degrees = 3;  // a PNG normal agrees within 3 degrees (8 bits a channel give up to about 0.5)
};

// The differences on one shape command of the scene file (all triangles of a mesh together).
struct ShapeDifferences {
  std::string name;             // "sphere line 12", or "shape 7" for a shape no line names
  std::string command;          // "sphere", "box", "cylinder", "mesh"; "" when no line names it
  std::size_t line = 0;         // in the scene file; 0 when no line names it
  std::size_t first_shape = 0;  // scene index of its first shape
  long long missed = 0;         // pixels where it is hit and yours hit nothing
  long long depth = 0;          // pixels where both hit and the depths differ
  long long normal = 0;         // pixels where both hit and the normals differ
  double depth_off_max = 0;     // the largest depth difference: t, or grey levels for a PNG
  double normal_off_max = 0;    // the largest angle between the normals, degrees
  long long total() const { return missed + depth + normal; }
};

struct CheckResult {
  int width = 0, height = 0;             // pixels
  std::vector<std::string> compared;     // the student's files compared, e.g. depth.pfm, normal.png
  bool depth_in_grey = false;            // depth came from a PNG: its differences are grey levels
  bool normal_in_png = false;            // the normals came from a PNG (its tolerance is wider)
  long long missed = 0;                  // pixels ours hit and yours did not
  long long extra = 0;                   // pixels yours hit and ours did not
  long long depth = 0;                   // pixels both hit, depths differing
  long long normal = 0;                  // pixels both hit, normals differing
  double depth_off_max = 0;              // as ShapeDifferences
  double normal_off_max = 0;             // degrees
  std::vector<ShapeDifferences> shapes;  // the shapes with differences, the most first
  // The difference images, 8-bit RGB, top row first; empty for an image not compared. Agreeing
  // pixels are this program's image in dim grey; a depth or normal beyond the tolerance is red,
  // a pixel yours misses yellow, one only yours hits magenta.
  std::vector<std::uint8_t> depth_image, normal_image;

  bool agrees() const { return missed + extra + depth + normal == 0; }
};

// theirs must hold at least one image, each of ours's size. depth_range: what the depth.png of
// this program shows (a student's depth.png is compared with it).
CheckResult check_frame(const Scene& scene, const Frame& ours, const DepthRange& depth_range, const TheirImages& theirs,
                        const CheckTolerance& tolerance = {});

}  // namespace raycast
