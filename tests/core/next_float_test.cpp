// The bit-stepping neighbours of a float or double against std::nextafter, the definition.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/next_float.h"

using namespace raycast;

TEST_CASE("Next float: stepping the bits gives std::nextafter's neighbour", "[core][next_float]") {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> values = {0.0f,
                               -0.0f,
                               1.0f,
                               -1.0f,
                               std::numeric_limits<float>::denorm_min(),
                               -std::numeric_limits<float>::denorm_min(),
                               std::numeric_limits<float>::min(),
                               std::numeric_limits<float>::max(),
                               -std::numeric_limits<float>::max(),
                               1e-30f,
                               3.5e7f};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> exponent(-40, 38);
  for (int i = 0; i < 2000; ++i) values.push_back((i % 2 ? 1 : -1) * std::pow(10.0f, exponent(rng)));
  for (float x : values) {
    INFO(x);
    CHECK(next_float_down(x) == std::nextafter(x, -kInf));
    CHECK(next_float_up(x) == std::nextafter(x, kInf));
  }
  CHECK(next_float_down(kInf) == std::numeric_limits<float>::max());
  CHECK(next_float_up(std::numeric_limits<float>::max()) == kInf);
  CHECK(next_float_up(kInf) == kInf);
}

TEST_CASE("Next float: the next double up is std::nextafter's", "[core][next_float]") {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> exponent(-300, 300);
  for (int i = 0; i < 2000; ++i) {
    const double x = (i % 2 ? 1 : -1) * std::pow(10.0, exponent(rng));
    INFO(x);
    CHECK(next_double_up(x) == std::nextafter(x, kInf));
  }
  CHECK(next_double_up(0.0) == std::numeric_limits<double>::denorm_min());
  CHECK(next_double_up(-std::numeric_limits<double>::denorm_min()) == -0.0);
  CHECK(next_double_up(kInf) == kInf);
}

namespace {

// Doubles of every kind a box corner may hold: zeros of both signs, tiny and huge magnitudes,
// infinities, and random ones from 1e-50 to 1e41, either sign.
std::vector<double> corner_values() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                -0.1,
                                1e-50,
                                -1e-50,
                                1e300,
                                -1e300,
                                kInf,
                                -kInf,
                                double(std::numeric_limits<float>::max()),
                                double(std::numeric_limits<float>::denorm_min())};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-50, 40), mantissa(1, 10);
  for (int i = 0; i < 4000; ++i) values.push_back((i % 2 ? 1 : -1) * mantissa(rng) * std::pow(10.0, exponent(rng)));
  return values;
}

}  // namespace

TEST_CASE("Next float: a double rounded to a float outwards is the nearest float on its side", "[core][next_float]") {
  constexpr float kFloatInf = std::numeric_limits<float>::infinity();
  for (double x : corner_values()) {
    INFO(x);
    // The definition, with branches and std::nextafter.
    const float nearest = static_cast<float>(x);
    const float at_most = double(nearest) > x ? std::nextafter(nearest, -kFloatInf) : nearest;
    const float at_least = double(nearest) < x ? std::nextafter(nearest, kFloatInf) : nearest;
    CHECK(float_at_most(x) == at_most);
    CHECK(float_at_least(x) == at_least);
    CHECK(double(float_at_most(x)) <= x);
    CHECK(double(float_at_least(x)) >= x);
  }
  CHECK(std::isnan(float_at_most(std::nan(""))));
  CHECK(std::isnan(float_at_least(std::nan(""))));
}

namespace {

// The bits of a float, so that -0 and +0 (and NaNs) are told apart.
std::uint32_t bits_of(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

}  // namespace

TEST_CASE("Next float: three doubles rounded outwards at once are each rounded alone, bit for bit",
          "[core][next_float]") {
  std::vector<double> values = corner_values();
  values.push_back(std::nan(""));
  values.push_back(-std::nan(""));
  std::mt19937 rng(8);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  for (int i = 0; i < 6000; ++i) {
    // Each value in each lane, with the others drawn at random.
    const double xyz[3] = {i % 3 == 0 ? values[std::size_t(i / 3) % values.size()] : values[pick(rng)],
                           i % 3 == 1 ? values[std::size_t(i / 3) % values.size()] : values[pick(rng)],
                           i % 3 == 2 ? values[std::size_t(i / 3) % values.size()] : values[pick(rng)]};
    float down[4], up[4];
    _mm_storeu_ps(down, floats_outwards(load_xyz(xyz), false));
    _mm_storeu_ps(up, floats_outwards(load_xyz(xyz), true));
    for (int axis = 0; axis < 3; ++axis) {
      INFO(xyz[axis]);
      CHECK(bits_of(down[axis]) == bits_of(float_at_most(xyz[axis])));
      CHECK(bits_of(up[axis]) == bits_of(float_at_least(xyz[axis])));
    }
    CHECK(bits_of(down[3]) == 0);
    CHECK(bits_of(up[3]) == 0);
  }
}
