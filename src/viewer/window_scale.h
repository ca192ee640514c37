// How many window pixels show one image pixel: the course's scenes are 400x300, a fifth of a
// 1920x1080 screen, so the window opens at an integer multiple of the scene's size.
#pragma once

#include "core/image_size.h"

namespace raycast {

constexpr int kComfortableWindowWidth = 800;  // the window opens at least about this wide...
constexpr double kScreenShare = 0.9;          // ... but no larger than this share of the screen
constexpr int kMaxWindowScale = 16;           // --scale's largest

// The least integer scale that makes image at least kComfortableWindowWidth wide, made smaller
// (down to 1) while the window would not fit in kScreenShare of screen. screen 0x0: not known,
// no limit.
int window_scale(ImageSize image, ImageSize screen);

}  // namespace raycast
