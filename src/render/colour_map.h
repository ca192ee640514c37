// The colour map of the cost image: Turbo, a perceptual rainbow that stays readable from its
// dark blue low end to its dark red high end.
#pragma once

#include <array>
#include <cstdint>

namespace raycast {

using Rgb8 = std::array<std::uint8_t, 3>;

constexpr int kColourMapSize = 256;

// kTurbo[i] is the colour at i / 255 of the scale, 8 bits per channel (colour_map.cpp says
// where the numbers come from).
extern const std::array<Rgb8, kColourMapSize> kTurbo;

// The colour at position in [0, 1] of the scale (clamped), the nearest of the table's entries.
Rgb8 turbo(double position);

}  // namespace raycast
