#include "render/shape_colour.h"

namespace raycast {

Rgb8 shape_colour(std::uint32_t key) {
  // The 32-bit finaliser of MurmurHash3 (Austin Appleby, public domain): neighbouring keys, such
  // as the spheres of one row of a scene file, get unrelated colours.
  std::uint32_t h = key + 0x9e3779b9u;  // key 0 would otherwise hash to 0
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  const auto channel = [&](int shift) { return std::uint8_t(64 + ((h >> shift) & 0xffu) * 191 / 255); };
  return Rgb8{channel(0), channel(8), channel(16)};
}

}  // namespace raycast
