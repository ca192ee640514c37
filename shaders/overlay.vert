#version 330 core
// Overlay vertices are in pixels, x right and y down from the viewport's top-left corner (as
// stb_easy_font writes them), scaled by `scale`; colours are bytes normalised to 0..1.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 vertex_colour;
out vec4 fill;

uniform vec2 viewport;  // width, height in pixels
uniform float scale;    // font pixels per screen pixel

void main() {
  vec2 pixel = position * scale;
  gl_Position = vec4(2.0 * pixel.x / viewport.x - 1.0, 1.0 - 2.0 * pixel.y / viewport.y, 0.0, 1.0);
  fill = vertex_colour;
}
