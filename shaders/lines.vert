#version 330 core
// A line's end in world space, taken to clip space by the camera's own projection, so that it
// lands on the pixel whose ray passes through it; GL clips what lies nearer than the near plane.
layout(location = 0) in vec3 position;
uniform mat4 clip_from_world;

void main() {
  gl_Position = clip_from_world * vec4(position, 1.0);
}
