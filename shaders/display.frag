#version 330 core
// The texture's row 0 is the image's top row, so v is flipped: the top of the viewport (uv.y = 1)
// reads row 0. With GL_NEAREST and a viewport of the image's size, each fragment centre lands
// on a texel centre, so the screen shows the CPU image exactly.
in vec2 uv;
out vec4 colour;

uniform sampler2D image;

void main() {
  colour = vec4(texture(image, vec2(uv.x, 1.0 - uv.y)).rgb, 1.0);
}
