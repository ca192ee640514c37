// PNG and PFM files read back exactly as they were written; writes are atomic.
#include <catch2/catch.hpp>

#include <cfloat>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "render/frame.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) { return fresh_temp_dir("raycast_test", name); }

}  // namespace

TEST_CASE("Images: a PNG reads back byte for byte, top row first", "[image]") {
  const fs::path dir = fresh_dir("png");
  const int width = 5, height = 3;
  std::vector<std::uint8_t> rgb(width * height * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i * 37 % 256);
  write_png((dir / "a.png").string(), width, height, rgb);
  const ByteImage back = read_png((dir / "a.png").string());
  REQUIRE(back.width == width);
  REQUIRE(back.height == height);
  REQUIRE(back.channels == 3);
  REQUIRE(back.values == rgb);
  fs::remove_all(dir);
}

TEST_CASE("Images: a PFM reads back bit for bit, grey and colour", "[image]") {
  const fs::path dir = fresh_dir("pfm");
  const std::vector<float> grey = {0.0f, 1.5f, -2.25f, 1e-7f, 3.0e8f, 7.0f};
  write_pfm((dir / "g.pfm").string(), 3, 2, 1, grey);
  const FloatImage g = read_pfm((dir / "g.pfm").string());
  REQUIRE((g.width == 3 && g.height == 2 && g.channels == 1));
  REQUIRE(g.values == grey);

  std::vector<float> colour(2 * 2 * 3);
  for (std::size_t i = 0; i < colour.size(); ++i) colour[i] = float(i) / 7.0f;
  write_pfm((dir / "c.pfm").string(), 2, 2, 3, colour);
  const FloatImage c = read_pfm((dir / "c.pfm").string());
  REQUIRE((c.width == 2 && c.height == 2 && c.channels == 3));
  REQUIRE(c.values == colour);
  fs::remove_all(dir);
}

TEST_CASE("Images: an atomic write replaces the old file whole and leaves no temporary", "[image]") {
  const fs::path dir = fresh_dir("atomic");
  const std::string path = (dir / "x.txt").string();
  write_file_atomically(path, "old");
  write_file_atomically(path, "new contents");
  REQUIRE(fs::file_size(path) == std::string("new contents").size());
  REQUIRE(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
  REQUIRE_THROWS_AS(write_file_atomically((dir / "missing" / "x.txt").string(), "a"), FileError);
  fs::remove_all(dir);
}

TEST_CASE("Images: the 8-bit mappings of diffuse, depth and normal", "[image][frame]") {
  Frame frame;
  frame.resize(2, 2);
  // Pixel (0, 0) is the bottom-left one and becomes the first pixel of the bottom PNG row.
  const std::size_t i = frame.index(0, 0);
  frame.hit[i] = 1;
  frame.diffuse[i] = Vec3f(1.0f, 0.5f, 0.0f);
  frame.depth[i] = 7.0f;                       // (7 - 5) / (9 - 5) = 0.5 -> 128
  frame.normal[i] = Vec3f(0.0f, -1.0f, 1.0f);  // (N + 1) / 2 = (0.5, 0, 1) -> 128, 0, 255
  const std::size_t far = frame.index(1, 1);   // top right: beyond FAR clamps to white
  frame.hit[far] = 1;
  frame.depth[far] = 20.0f;
  const DepthRange range;  // 5 .. 9
  const std::size_t bottom_left = (1 * 2 + 0) * 3, top_right = (0 * 2 + 1) * 3;
  const auto diffuse = to_rgb8(frame, ImageMode::kDiffuse, range);
  CHECK((diffuse[bottom_left] == 255 && diffuse[bottom_left + 1] == 128 && diffuse[bottom_left + 2] == 0));
  const auto depth = to_rgb8(frame, ImageMode::kDepth, range);
  CHECK(depth[bottom_left] == 128);
  CHECK(depth[top_right] == 255);
  const auto normal = to_rgb8(frame, ImageMode::kNormal, range);
  CHECK((normal[bottom_left] == 128 && normal[bottom_left + 1] == 0 && normal[bottom_left + 2] == 255));
  // Pixels that hit nothing are black in all three.
  const std::size_t top_left = 0;
  for (const auto& image : {diffuse, depth, normal})
    CHECK(image[top_left] + image[top_left + 1] + image[top_left + 2] == 0);
}

TEST_CASE("Images: the depth mapping stays finite for ranges wider than the largest double", "[image][frame]") {
  // -1e308 .. 1e308 is 2e308 wide, past the largest double (1.8e308): the grey is still (t - NEAR)
  // / (FAR - NEAR) as a real number. By hand: for t = 7, 1e308 / 2e308 = 0.5 (the 7 is lost in
  // the rounding), and 0.5 * 255 = 127.5 rounds to 128.
  const DepthRange symmetric{-1e308, 1e308};
  CHECK(symmetric.grey(7) == 0.5);
  CHECK(symmetric.grey(0) == 0.5);
  CHECK(symmetric.grey(1e308) == 1.0);
  CHECK(symmetric.grey(-1e308) == 0.0);
  // -1e308 .. 1.5e308: (0 + 1e308) / 2.5e308 = 0.4; the largest range of all gives 0.5.
  CHECK(DepthRange{-1e308, 1.5e308}.grey(0) == Approx(0.4).epsilon(1e-15));
  CHECK(DepthRange{-DBL_MAX, DBL_MAX}.grey(3) == 0.5);
  // A range that does not overflow keeps the plain formula's bits, down to a subnormal one.
  CHECK(DepthRange{5, 9}.grey(7) == 0.5);
  CHECK(DepthRange{1.5, 20}.grey(3) == (3 - 1.5) / (20 - 1.5));
  CHECK(DepthRange{0, 4e-323}.grey(1e-323) == 0.25);

  Frame frame;
  frame.resize(1, 1);
  frame.hit[0] = 1;
  frame.depth[0] = 7.0f;
  CHECK(to_rgb8(frame, ImageMode::kDepth, symmetric)[0] == 128);
  CHECK(to_rgb8(frame, ImageMode::kDepth, DepthRange{-1e308, 1.5e308})[0] == 102);  // 0.4 * 255 = 102
}

TEST_CASE("Images: a big-endian PFM (positive scale) reads as the same floats", "[image][pfm]") {
  const fs::path dir = fresh_temp_dir("raycast_image_io", "big_endian");
  // 1.5f is 0x3fc00000 and -2.0f 0xc0000000: written here most significant byte first.
  write_text(dir / "be.pfm", std::string("Pf\n2 1\n1.0\n") + std::string("\x3f\xc0\x00\x00\xc0\x00\x00\x00", 8));
  const FloatImage image = read_pfm((dir / "be.pfm").string());
  CHECK(image.channels == 1);
  CHECK(image.values == std::vector<float>{1.5f, -2.0f});
  fs::remove_all(dir);
}

TEST_CASE("Images: a malformed PFM is refused naming the file and what was expected", "[image][pfm]") {
  const fs::path dir = fresh_temp_dir("raycast_image_io", "malformed");
  const auto refusal = [&](const std::string& bytes) {
    write_text(dir / "x.pfm", bytes);
    try {
      read_pfm((dir / "x.pfm").string());
    } catch (const FileError& error) {
      return std::string(error.what());
    }
    return std::string("(accepted)");
  };
  const std::string file = (dir / "x.pfm").string();
  CHECK(refusal("P6\n2 1\n255\n") ==
        file +
            ": starts with 'P6', not PF or Pf; expected a PFM file: PF or Pf, the width, the height and the "
            "scale, then the floats");
  CHECK_THAT(refusal("Pf\n2 x\n-1\n"), Catch::StartsWith(file + ": size '2 x' is not two whole numbers"));
  CHECK_THAT(refusal("Pf\n2 1\n0\n"), Catch::StartsWith(file + ": scale '0' is not a non-zero number"));
  CHECK_THAT(refusal("Pf\n2 1\n-1"), Catch::StartsWith(file + ": ends after its header, before the floats"));
  CHECK(refusal("Pf\n2 1\n-1\nabc") == file + ": holds 3 bytes of floats, expected 8 (2 x 1 x 1 channel x 4 bytes)");
  CHECK_THAT(refusal("PF\n99999999 99999999\n-1\n"), Catch::StartsWith(file + ": size '99999999 99999999'"));
  CHECK_THAT(refusal(""), Catch::StartsWith(file + ": starts with '', not PF or Pf"));
  fs::remove_all(dir);
}

TEST_CASE("Images: a PFM cut short or with bytes changed anywhere is read whole or refused, never half",
          "[image][pfm]") {
  const fs::path dir = fresh_temp_dir("raycast_image_io", "mutated");
  const std::string valid = pfm_bytes(3, 2, 1, {1, 2, 3, 4, 5, 6});
  std::mt19937 random(20261217);  // seeded: the same inputs every run
  int read = 0, refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string bytes = valid;
    if (trial % 2 == 0) {
      bytes.resize(random() % (valid.size() + 1));
    } else {
      const char alphabet[] = "PFf0123456789 -.e\n\t+xX";
      for (int change = 0; change < 1 + int(random() % 3); ++change)
        bytes[random() % bytes.size()] = alphabet[random() % (sizeof alphabet - 1)];
    }
    write_text(dir / "m.pfm", bytes);
    try {
      const FloatImage image = read_pfm((dir / "m.pfm").string());
      CHECK(image.values.size() == std::size_t(image.width) * image.height * image.channels);
      ++read;
    } catch (const FileError& error) {
      CHECK_THAT(error.what(), Catch::StartsWith((dir / "m.pfm").string() + ": "));
      ++refused;
    }
  }
  CHECK(read > 0);
  CHECK(refused > 0);
  fs::remove_all(dir);
}
