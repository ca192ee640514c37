// Draws the ray caster's image as a texture on a full-screen triangle, plus a text overlay.
// All of raycast's GL code lives in src/gl (this, the headless contexts, GLEW's set-up); the
// GLUT window and the headless path both draw through this class, so they show the same pixels.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/line_set.h"
#include "core/overlay_layout.h"

namespace raycast {

class DisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The folder holding display.vert and display.frag (and the overlay's shaders): next to the
// executable (shaders/ beside it or one level up), then the source tree's shaders/. Throws
// DisplayError naming every path tried.
std::string find_shader_dir(const std::string& executable_path);

// The first of candidate_dirs that holds display.vert and display.frag; throws DisplayError
// listing every candidate. find_shader_dir's search, apart so tests can make it fail.
std::string first_shader_dir(const std::vector<std::string>& candidate_dirs);

class Display {
 public:
  // Needs a current OpenGL 3.3 core context with GLEW initialised. Reads and compiles the
  // shaders in shader_dir; throws DisplayError with the compile or link log.
  explicit Display(const std::string& shader_dir);
  ~Display();
  Display(const Display&) = delete;
  Display& operator=(const Display&) = delete;

  // Uploads an 8-bit RGB image, top row first (as to_rgb8 gives it).
  void set_image(int width, int height, const std::vector<std::uint8_t>& rgb);

  // Clears the viewport and draws the image over its top picture_height rows (a strip under
  // them, if any, is left to the overlay), its colours times picture_brightness (1: exactly the
  // image; less dims it under lines drawn over it), then each line set in order, each in its
  // own colour, over the image, then the overlay as laid out (core/overlay_layout.h) over all.
  void draw(int viewport_width, int viewport_height, int picture_height, const OverlayLayout& overlay,
            const std::vector<const LineSet*>& lines = {}, float picture_brightness = 1);

  // The current framebuffer as 8-bit RGB, top row first (for headless output and tests).
  static std::vector<std::uint8_t> read_pixels(int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // GL object names, kept out of this header
};

}  // namespace raycast
