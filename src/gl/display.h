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
#include "core/scale_bar.h"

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

// What the overlay's font, which knows printable ASCII only, draws for line: "…" as "...", any
// other character outside ASCII as one "?", a tab as a blank.
std::string overlay_printable(const std::string& line);

// The width in window pixels of the overlay's dark backing for lines at the font's own size,
// with room for a colour bar's labels if with_bar: a window at least this wide shows them whole.
int overlay_width(const std::vector<std::string>& lines, bool with_bar);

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

  // Clears the viewport and draws the image over all of it, then the overlay lines (none when
  // empty) in the top-left corner on a dark backing, and below them bar (a colour scale), if given.
  // lines, if given, are drawn over the image and under the overlay.
  void draw(int viewport_width, int viewport_height, const std::vector<std::string>& overlay_lines,
            const ScaleBar* bar = nullptr, const LineSet* lines = nullptr);

  // The current framebuffer as 8-bit RGB, top row first (for headless output and tests).
  static std::vector<std::uint8_t> read_pixels(int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // GL object names, kept out of this header
};

}  // namespace raycast
