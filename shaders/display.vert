#version 330 core
// A full-screen triangle from gl_VertexID alone (no vertex buffer): corners (-1,-1), (3,-1) and
// (-1,3) cover the whole viewport, and uv runs 0..1 across the visible part.
out vec2 uv;

void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  uv = (corner + 1.0) * 0.5;
  gl_Position = vec4(corner, 0.0, 1.0);
}
