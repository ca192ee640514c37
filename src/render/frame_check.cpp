#include "render/frame_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace raycast {
namespace {

constexpr double kDegreesPerRadian = 57.29577951308232;

// What the student's images say about one pixel.
struct TheirPixel {
  bool hit = false;
  std::optional<double> t;     // from depth.pfm
  std::optional<int> grey;     // from depth.png
  std::optional<Vec3> normal;  // from either normal image; zero where it shows a miss
};

Vec3 normal_from_png(const ByteImage& image, std::size_t top_index) {
  const std::size_t at = top_index * std::size_t(image.channels);
  return Vec3(image.values[at], image.values[at + 1], image.values[at + 2]) * (2.0 / 255.0) - Vec3::Ones();
}

// Grey of a one-channel (or grey-and-alpha) PNG, the red of an RGB one: this program writes R = G = B.
int grey_of(const ByteImage& image, std::size_t top_index) { return image.values[top_index * image.channels]; }

// bottom: the frame's index (bottom row first); top: the same pixel in a PNG's order.
TheirPixel their_pixel(const TheirImages& theirs, std::size_t bottom, std::size_t top, int our_grey,
                       const CheckTolerance& tolerance) {
  TheirPixel pixel;
  if (theirs.depth_grey && !theirs.depth_t) pixel.grey = grey_of(*theirs.depth_grey, top);
  if (theirs.normal) {
    const float* n = &theirs.normal->values[bottom * 3];
    pixel.normal = Vec3(n[0], n[1], n[2]);
  } else if (theirs.normal_rgb) {
    const std::uint8_t* c = &theirs.normal_rgb->values[top * theirs.normal_rgb->channels];
    pixel.normal = (c[0] | c[1] | c[2]) == 0 ? Vec3(Vec3::Zero()) : normal_from_png(*theirs.normal_rgb, top);
  }
  if (theirs.depth_t) {
    const double t = theirs.depth_t->values[bottom];
    pixel.hit = std::isfinite(t) && t > 0;  // 0 (this program's), a negative or no number: a miss
    if (pixel.hit) pixel.t = t;
  } else if (pixel.normal) {
    pixel.hit = !(*pixel.normal == Vec3::Zero());
  } else {
    // Black is a miss or a hit at the near end of the range: it agrees with either where ours is black too.
    pixel.hit = *pixel.grey > tolerance.depth_grey_levels || (our_grey >= 0 && our_grey <= tolerance.depth_grey_levels);
  }
  return pixel;
}

double angle_degrees(const Vec3& theirs, const Vec3& ours) {
  const double length = theirs.norm();
  if (!(length > 0) || !std::isfinite(length)) return 180.0;  // no normal where ours has one
  const double cosine = std::clamp(theirs.dot(ours) / (length * ours.norm()), -1.0, 1.0);
  return std::acos(cosine) * kDegreesPerRadian;
}

ShapeDifferences& differences_of(const Scene& scene, std::size_t shape_index,
                                 std::map<std::size_t, ShapeDifferences>& shapes) {
  const ShapeSource* source = scene.source_of(shape_index);
  const std::size_t key = source ? source->first_shape : shape_index;
  const auto found = shapes.find(key);
  if (found != shapes.end()) return found->second;
  ShapeDifferences& entry = shapes[key];
  entry.first_shape = key;
  if (source) {
    entry.command = source->command;
    entry.line = source->line;
    entry.name = source->command + " line " + std::to_string(source->line);
  } else {
    entry.name = "shape " + std::to_string(shape_index);
  }
  return entry;
}

std::uint8_t dim_grey(const std::vector<std::uint8_t>& rgb, std::size_t top) {
  const std::uint8_t* c = &rgb[top * 3];
  return std::uint8_t((int(c[0]) + c[1] + c[2]) / 3 * 2 / 5);
}

void paint(std::vector<std::uint8_t>& image, std::size_t top, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  image[top * 3] = r;
  image[top * 3 + 1] = g;
  image[top * 3 + 2] = b;
}

// Every image given must be ours's size (the caller says which is not, naming the file).
void require_sizes(const Frame& ours, const TheirImages& theirs) {
  const auto fits = [&](const auto& image) {
    return !image || (image->width == ours.width && image->height == ours.height);
  };
  if (!fits(theirs.depth_t) || !fits(theirs.depth_grey) || !fits(theirs.normal) || !fits(theirs.normal_rgb))
    throw std::invalid_argument("check_frame: an image is not the frame's size");
  if (!theirs.depth_t && !theirs.depth_grey && !theirs.normal && !theirs.normal_rgb)
    throw std::invalid_argument("check_frame: no image to compare");
}

// The pixel's differences, counted into result and its shape's entry, and drawn.
struct PixelCheck {
  const Scene& scene;
  const Frame& ours;
  const CheckTolerance& tolerance;
  const std::vector<std::uint8_t>& our_depth_rgb;
  double normal_allowed;  // degrees: the PFM's tolerance or the PNG's
  CheckResult& result;
  std::map<std::size_t, ShapeDifferences>& shapes;

  void run(std::size_t bottom, std::size_t top, const TheirPixel& theirs) const;
  void mark_hit_mismatch(std::size_t top, bool ours_hit) const;
  // How far off a pixel both hit is, when beyond the tolerance: t or grey levels, degrees.
  std::optional<double> depth_off(std::size_t bottom, std::size_t top, const TheirPixel& theirs) const;
  std::optional<double> normal_off(std::size_t bottom, const TheirPixel& theirs) const;
};

void PixelCheck::mark_hit_mismatch(std::size_t top, bool ours_hit) const {
  for (std::vector<std::uint8_t>* image : {&result.depth_image, &result.normal_image})
    if (!image->empty()) paint(*image, top, 255, ours_hit ? 255 : 0, ours_hit ? 0 : 255);
}

std::optional<double> PixelCheck::depth_off(std::size_t bottom, std::size_t top, const TheirPixel& theirs) const {
  if (theirs.t) {
    const double off = std::abs(*theirs.t - ours.depth[bottom]);
    if (off > tolerance.depth_relative * std::max(1.0, double(ours.depth[bottom]))) return off;
  } else if (theirs.grey) {
    const int off = std::abs(*theirs.grey - int(our_depth_rgb[top * 3]));
    if (off > tolerance.depth_grey_levels) return double(off);
  }
  return std::nullopt;
}

std::optional<double> PixelCheck::normal_off(std::size_t bottom, const TheirPixel& theirs) const {
  if (!theirs.normal) return std::nullopt;
  const double angle = angle_degrees(*theirs.normal, ours.normal[bottom].cast<double>());
  return angle > normal_allowed ? std::optional<double>(angle) : std::nullopt;
}

void PixelCheck::run(std::size_t bottom, std::size_t top, const TheirPixel& theirs) const {
  const bool ours_hit = ours.hit[bottom] != 0;
  if (ours_hit != theirs.hit) {
    mark_hit_mismatch(top, ours_hit);
    if (ours_hit) ++differences_of(scene, std::size_t(ours.shape[bottom]), shapes).missed;
    ++(ours_hit ? result.missed : result.extra);
    return;
  }
  if (!ours_hit) return;
  const std::optional<double> depth = depth_off(bottom, top, theirs);
  const std::optional<double> normal = normal_off(bottom, theirs);
  if (!depth && !normal) return;
  ShapeDifferences& shape = differences_of(scene, std::size_t(ours.shape[bottom]), shapes);
  if (depth) {
    ++result.depth;
    ++shape.depth;
    result.depth_off_max = std::max(result.depth_off_max, *depth);
    shape.depth_off_max = std::max(shape.depth_off_max, *depth);
    paint(result.depth_image, top, 255, 0, 0);
  }
  if (normal) {
    ++result.normal;
    ++shape.normal;
    result.normal_off_max = std::max(result.normal_off_max, *normal);
    shape.normal_off_max = std::max(shape.normal_off_max, *normal);
    paint(result.normal_image, top, 255, 0, 0);
  }
}

std::vector<std::uint8_t> dimmed(const std::vector<std::uint8_t>& rgb) {
  std::vector<std::uint8_t> image(rgb.size());
  for (std::size_t top = 0; top < rgb.size() / 3; ++top) {
    const std::uint8_t grey = dim_grey(rgb, top);
    paint(image, top, grey, grey, grey);
  }
  return image;
}

}  // namespace

CheckResult check_frame(const Scene& scene, const Frame& ours, const DepthRange& depth_range, const TheirImages& theirs,
                        const CheckTolerance& tolerance) {
  require_sizes(ours, theirs);
  CheckResult result;
  result.width = ours.width;
  result.height = ours.height;
  result.depth_in_grey = !theirs.depth_t && theirs.depth_grey;
  result.normal_in_png = !theirs.normal && theirs.normal_rgb;
  if (theirs.depth_t) result.compared.push_back("depth.pfm");
  if (result.depth_in_grey) result.compared.push_back("depth.png");
  if (theirs.normal) result.compared.push_back("normal.pfm");
  if (!theirs.normal && theirs.normal_rgb) result.compared.push_back("normal.png");
  const std::vector<std::uint8_t> our_depth = to_rgb8(ours, ImageMode::kDepth, depth_range);
  const std::vector<std::uint8_t> our_normal = to_rgb8(ours, ImageMode::kNormal, depth_range);
  if (theirs.depth_t || theirs.depth_grey) result.depth_image = dimmed(our_depth);
  if (theirs.normal || theirs.normal_rgb) result.normal_image = dimmed(our_normal);

  std::map<std::size_t, ShapeDifferences> shapes;
  const double normal_allowed = theirs.normal ? tolerance.normal_degrees : tolerance.normal_png_degrees;
  const PixelCheck check{scene, ours, tolerance, our_depth, normal_allowed, result, shapes};
  for (int y = 0; y < ours.height; ++y) {
    for (int x = 0; x < ours.width; ++x) {
      const std::size_t bottom = ours.index(x, y);
      const std::size_t top = std::size_t(ours.height - 1 - y) * ours.width + x;
      const int our_grey = ours.hit[bottom] ? int(our_depth[top * 3]) : -1;
      check.run(bottom, top, their_pixel(theirs, bottom, top, our_grey, tolerance));
    }
  }
  for (auto& [key, entry] : shapes) result.shapes.push_back(entry);
  std::stable_sort(result.shapes.begin(), result.shapes.end(),
                   [](const ShapeDifferences& a, const ShapeDifferences& b) { return a.total() > b.total(); });
  return result;
}

}  // namespace raycast
