// Draws a ViewerView through the display: the one drawing path of the GLUT window and of
// --headless, so that what a headless run writes is what the window shows.
#pragma once

#include <cstdint>
#include <string>

#include "gl/display.h"
#include "viewer/viewer.h"

namespace raycast {

class ViewPainter {
 public:
  // Needs a current OpenGL 3.3 core context with GLEW initialised (Display's shaders).
  explicit ViewPainter(const std::string& shader_dir) : display_(shader_dir) {}

  // Uploads the picture if it changed since the last call, then draws the whole view into the
  // current framebuffer. Nothing is drawn for a view that is not drawable.
  void paint(const ViewerView& view);

 private:
  Display display_;
  std::uint64_t uploaded_version_ = 0;
  bool uploaded_ = false;
};

}  // namespace raycast
