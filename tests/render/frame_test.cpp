// Frame: resize zeroes every image at the new size (and gives back buffers far too big), y = 0
// is the bottom row, and to_rgb8 turns each image into 8-bit RGB, top row first, with the
// depth, normal and miss mappings worked out by hand.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "render/frame.h"

using namespace raycast;

namespace {

// The RGB of pixel (x, row) of an image written top row first.
std::vector<int> rgb_at(const std::vector<std::uint8_t>& rgb, int width, int x, int row_from_top) {
  const std::size_t i = (std::size_t(row_from_top) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

// A 1 x 1 frame whose one pixel hit something at t, with normal n and colour kd.
Frame one_pixel(float t, const Vec3f& n, const Vec3f& kd) {
  Frame frame;
  frame.resize(1, 1);
  frame.hit[0] = 1;
  frame.depth[0] = t;
  frame.normal[0] = n;
  frame.diffuse[0] = kd;
  return frame;
}

}  // namespace

TEST_CASE("Frame: resize zeroes every image at the new size, and sizes the cost only when asked", "[render][frame]") {
  Frame frame;
  frame.resize(4, 3, /*with_cost=*/true);
  frame.hit.assign(12, 1);
  frame.depth.assign(12, 7.0f);
  frame.normal.assign(12, Vec3f(0, 0, 1));
  frame.diffuse.assign(12, Vec3f(1, 1, 1));
  frame.cost.assign(12, RayCost{3, 4, 5.0f});
  frame.cost_counted = true;

  frame.resize(5, 2);
  CHECK(frame.width == 5);
  CHECK(frame.height == 2);
  CHECK(frame.hit == std::vector<std::uint8_t>(10, 0));
  CHECK(frame.depth == std::vector<float>(10, 0.0f));
  CHECK(frame.normal == std::vector<Vec3f>(10, Vec3f::Zero()));
  CHECK(frame.diffuse == std::vector<Vec3f>(10, Vec3f::Zero()));
  CHECK(frame.cost.empty());
  CHECK_FALSE(frame.cost_counted);

  frame.resize(2, 2, /*with_cost=*/true);
  REQUIRE(frame.cost.size() == 4);
  for (const RayCost& cost : frame.cost) CHECK((cost.box_tests == 0 && cost.shape_tests == 0 && cost.ns == 0));
  CHECK_FALSE(frame.cost_counted);  // a new pass says again whether it counted
}

TEST_CASE("Frame: a buffer at least twice too big is given back, a slightly bigger one is kept", "[render][frame]") {
  Frame frame;
  frame.resize(200, 100);
  const std::size_t big = frame.depth.capacity();
  REQUIRE(big >= 20000);
  frame.resize(190, 100);  // 19000 pixels: the buffer is less than twice that, and stays
  CHECK(frame.depth.capacity() == big);
  CHECK(frame.depth.size() == 19000);
  frame.resize(10, 10);  // 100 pixels: a window once made huge does not hold its memory
  CHECK(frame.depth.capacity() <= 2 * 100 + 1);
  CHECK(frame.normal.capacity() <= 2 * 100 + 1);
  CHECK(frame.diffuse.capacity() <= 2 * 100 + 1);
  CHECK(frame.hit.capacity() <= 2 * 100 + 1);
  CHECK(frame.depth.size() == 100);
}

TEST_CASE("Frame: index counts rows from the bottom, and to_rgb8 writes the bottom row last", "[render][frame]") {
  Frame frame;
  frame.resize(3, 2);
  CHECK(frame.index(0, 0) == 0);
  CHECK(frame.index(2, 0) == 2);
  CHECK(frame.index(0, 1) == 3);
  CHECK(frame.index(2, 1) == 5);
  // A white pixel at the bottom left (x 0, y 0), a red one at the top right (x 2, y 1).
  frame.hit[frame.index(0, 0)] = 1;
  frame.diffuse[frame.index(0, 0)] = Vec3f(1, 1, 1);
  frame.hit[frame.index(2, 1)] = 1;
  frame.diffuse[frame.index(2, 1)] = Vec3f(1, 0, 0);
  const std::vector<std::uint8_t> rgb = to_rgb8(frame, ImageMode::kDiffuse, DepthRange{});
  REQUIRE(rgb.size() == 3 * 2 * 3);
  CHECK(rgb_at(rgb, 3, 0, 1) == std::vector<int>{255, 255, 255});  // bottom row: the image's second
  CHECK(rgb_at(rgb, 3, 2, 0) == std::vector<int>{255, 0, 0});      // top row: the image's first
  CHECK(rgb_at(rgb, 3, 0, 0) == std::vector<int>{0, 0, 0});
  CHECK(rgb_at(rgb, 3, 2, 1) == std::vector<int>{0, 0, 0});
}

TEST_CASE("Frame: depth is grey (t - near) / (far - near), clamped, rounded to the nearest byte", "[render][frame]") {
  const DepthRange range{5.0, 9.0};
  const auto grey = [&](float t) {
    return int(to_rgb8(one_pixel(t, Vec3f(0, 0, 1), Vec3f(1, 0, 0)), ImageMode::kDepth, range)[0]);
  };
  CHECK(grey(5.0f) == 0);
  CHECK(grey(9.0f) == 255);
  CHECK(grey(7.0f) == 128);  // 0.5 * 255 = 127.5, rounded away from zero
  CHECK(grey(6.0f) == 64);   // 63.75
  CHECK(grey(1.0f) == 0);    // nearer than near
  CHECK(grey(100.0f) == 255);
  const std::vector<std::uint8_t> rgb =
      to_rgb8(one_pixel(6.0f, Vec3f(0, 0, 1), Vec3f(1, 0, 0)), ImageMode::kDepth, range);
  CHECK((rgb[0] == rgb[1] && rgb[1] == rgb[2]));  // grey: all three channels alike
  // Another range moves the grey: 6 is the middle of [4, 8].
  CHECK(int(to_rgb8(one_pixel(6.0f, Vec3f(0, 0, 1), Vec3f(1, 0, 0)), ImageMode::kDepth, DepthRange{4.0, 8.0})[0]) ==
        128);
}

TEST_CASE("Frame: a normal N shows as (N + 1) / 2, a colour as itself clamped to [0, 1]", "[render][frame]") {
  const auto normal_rgb = [](const Vec3f& n) {
    const std::vector<std::uint8_t> rgb = to_rgb8(one_pixel(7, n, Vec3f::Zero()), ImageMode::kNormal, DepthRange{});
    return std::vector<int>{rgb[0], rgb[1], rgb[2]};
  };
  CHECK(normal_rgb(Vec3f(0, 0, 1)) == std::vector<int>{128, 128, 255});  // facing the camera: the usual blue
  CHECK(normal_rgb(Vec3f(1, 0, 0)) == std::vector<int>{255, 128, 128});
  CHECK(normal_rgb(Vec3f(0, -1, 0)) == std::vector<int>{128, 0, 128});
  CHECK(normal_rgb(Vec3f(-1, 0, 0)) == std::vector<int>{0, 128, 128});

  const auto diffuse_rgb = [](const Vec3f& kd) {
    const std::vector<std::uint8_t> rgb = to_rgb8(one_pixel(7, Vec3f(0, 0, 1), kd), ImageMode::kDiffuse, DepthRange{});
    return std::vector<int>{rgb[0], rgb[1], rgb[2]};
  };
  CHECK(diffuse_rgb(Vec3f(0.2f, 0.4f, 0.6f)) == std::vector<int>{51, 102, 153});
  CHECK(diffuse_rgb(Vec3f(1.5f, -0.5f, 0.5f)) == std::vector<int>{255, 0, 128});
}

TEST_CASE("Frame: a pixel whose ray hit nothing is black in every mode, whatever its buffers hold", "[render][frame]") {
  Frame frame = one_pixel(7.0f, Vec3f(1, 0, 0), Vec3f(1, 1, 1));
  frame.hit[0] = 0;  // stale values in the other buffers must not show
  for (const ImageMode mode : kImageModes) {
    INFO(image_mode_name(mode));
    CHECK(to_rgb8(frame, mode, DepthRange{}) == std::vector<std::uint8_t>{0, 0, 0});
  }
  Frame empty;
  empty.resize(0, 0);
  CHECK(to_rgb8(empty, ImageMode::kDepth, DepthRange{}).empty());
}
