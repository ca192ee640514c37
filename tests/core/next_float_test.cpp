// The bit-stepping neighbours of a float or double against std::nextafter, the definition.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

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

TEST_CASE("Next float: a double rounded to a float outwards is the nearest float on its side", "[core][next_float]") {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr float kFloatInf = std::numeric_limits<float>::infinity();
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
  for (double x : values) {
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
