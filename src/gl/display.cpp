#include "gl/display.h"

#include <GL/glew.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

// Header-only with static functions; this file uses only some of them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

#include "core/overlay_font.h"

namespace raycast {
namespace fs = std::filesystem;

namespace {

constexpr std::uint8_t kBackingAlpha = 170;  // dark enough to read white text over any image

// One vertex as stb_easy_font writes it: position in font pixels, y down, and RGBA bytes.
struct OverlayVertex {
  float x, y, z;
  std::uint8_t rgba[4];
};
static_assert(sizeof(OverlayVertex) == 16, "stb_easy_font writes 16-byte vertices");

bool holds_shaders(const fs::path& dir) {
  std::error_code error;
  return fs::is_regular_file(dir / "display.vert", error) && fs::is_regular_file(dir / "display.frag", error);
}

std::string read_shader_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DisplayError("cannot read shader " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Deletes a shader object however compiling and linking end.
struct ShaderObject {
  GLuint name = 0;
  ~ShaderObject() {
    if (name != 0) glDeleteShader(name);
  }
};

void compile_shader(ShaderObject& shader, GLenum type, const fs::path& path) {
  const std::string source = read_shader_file(path);
  shader.name = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader.name, 1, &text, nullptr);
  glCompileShader(shader.name);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.name, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return;
  GLint log_length = 0;
  glGetShaderiv(shader.name, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(std::max(log_length, 1), '\0');
  glGetShaderInfoLog(shader.name, GLsizei(log.size()), nullptr, log.data());
  throw DisplayError("shader " + path.string() + " does not compile:\n" + log.c_str());
}

// Compiles dir/<stem>.vert and dir/<stem>.frag into a program.
GLuint build_program(const fs::path& dir, const std::string& stem) {
  ShaderObject vertex, fragment;
  compile_shader(vertex, GL_VERTEX_SHADER, dir / (stem + ".vert"));
  compile_shader(fragment, GL_FRAGMENT_SHADER, dir / (stem + ".frag"));
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex.name);
  glAttachShader(program, fragment.name);
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  GLint log_length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &log_length);
  std::string log(std::max(log_length, 1), '\0');
  glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
  glDeleteProgram(program);
  throw DisplayError("shaders " + (dir / stem).string() + ".{vert,frag} do not link:\n" + log.c_str());
}

void add_rectangle(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1,
                   const std::array<std::uint8_t, 4>& rgba) {
  const OverlayVertex corners[4] = {{x0, y0, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}},
                                    {x1, y0, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}},
                                    {x1, y1, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}},
                                    {x0, y1, 0, {rgba[0], rgba[1], rgba[2], rgba[3]}}};
  for (int i : {0, 1, 2, 0, 2, 3}) out.push_back(corners[i]);
}

// One line of white text with its top-left corner at (x, y), in font pixels.
void add_text(std::vector<OverlayVertex>& triangles, float x, float y, const std::string& line) {
  unsigned char white[4] = {255, 255, 255, 255};
  std::string text = overlay_printable(line);
  // Each glyph is a few quads of four vertices; ~270 bytes a character, so 512 is ample.
  std::vector<OverlayVertex> quads(text.size() * 512 / sizeof(OverlayVertex) + 4);
  const int quad_count =
      stb_easy_font_print(x, y, text.data(), white, quads.data(), int(quads.size() * sizeof(OverlayVertex)));
  for (int q = 0; q < quad_count; ++q)
    for (int corner : {0, 1, 2, 0, 2, 3}) triangles.push_back(quads[std::size_t(q) * 4 + corner]);
}

// The laid-out overlay as triangles in font pixels (window pixels / scale): the backings first,
// then the bar's colours as opaque steps, then every glyph quad split in two.
std::vector<OverlayVertex> overlay_triangles(const OverlayLayout& overlay) {
  const float s = overlay.scale;
  std::vector<OverlayVertex> triangles;
  for (const OverlayBox& box : overlay.boxes)
    add_rectangle(triangles, box.x / s, box.y / s, (box.x + box.width) / s, (box.y + box.height) / s,
                  {0, 0, 0, box.opaque ? std::uint8_t(255) : kBackingAlpha});
  if (overlay.bar) {
    const OverlayBar& bar = *overlay.bar;
    const float steps = float(bar.bar.colours.size());
    for (std::size_t i = 0; i < bar.bar.colours.size(); ++i) {
      const std::array<std::uint8_t, 3>& c = bar.bar.colours[i];
      add_rectangle(triangles, (bar.x + bar.width * float(i) / steps) / s, bar.y / s,
                    (bar.x + bar.width * float(i + 1) / steps) / s, (bar.y + bar.height) / s, {c[0], c[1], c[2], 255});
    }
  }
  for (const OverlayText& text : overlay.texts) add_text(triangles, text.x / s, text.y / s, text.text);
  return triangles;
}

}  // namespace

std::string first_shader_dir(const std::vector<std::string>& candidate_dirs) {
  std::string tried;
  for (const std::string& dir : candidate_dirs) {
    if (holds_shaders(dir)) return dir;
    tried += "\n  " + dir;
  }
  throw DisplayError("cannot find display.vert and display.frag; tried:" + tried);
}

std::string find_shader_dir(const std::string& executable_path) {
  fs::path exe_dir = fs::path(executable_path).parent_path();
  if (exe_dir.empty()) {
    // Started through PATH: argv[0] names no folder, but the kernel knows where the file is.
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    exe_dir = error ? fs::current_path() : self.parent_path();
  }
  std::vector<std::string> candidates;
  for (const char* relative : {"shaders", "../shaders", "../../shaders"})
    candidates.push_back((exe_dir / relative).lexically_normal().string());
  candidates.push_back(RAYCAST_SHADER_SOURCE_DIR);
  return first_shader_dir(candidates);
}

struct Display::Impl {
  GLuint image_program = 0;    // display.vert + display.frag
  GLuint overlay_program = 0;  // overlay.vert + overlay.frag
  GLuint line_program = 0;     // lines.vert + lines.frag
  GLuint line_vao = 0;
  GLuint line_vbo = 0;  // LineSet::world_xyz, refilled every draw
  GLint clip_from_world_uniform = -1;
  GLint line_colour_uniform = -1;
  GLuint empty_vao = 0;  // the full-screen triangle needs no buffers, but core GL needs a VAO
  GLuint texture = 0;    // the image, GL_RGB8, row 0 = top row
  GLuint overlay_vao = 0;
  GLuint overlay_vbo = 0;  // OverlayVertex triangles, refilled every draw
  int image_width = 0;     // pixels; 0 until set_image
  int image_height = 0;
  GLint viewport_uniform = -1;
  GLint scale_uniform = -1;

  ~Impl() {
    glDeleteBuffers(1, &line_vbo);
    glDeleteVertexArrays(1, &line_vao);
    glDeleteProgram(line_program);
    glDeleteBuffers(1, &overlay_vbo);
    glDeleteVertexArrays(1, &overlay_vao);
    glDeleteTextures(1, &texture);
    glDeleteVertexArrays(1, &empty_vao);
    glDeleteProgram(overlay_program);
    glDeleteProgram(image_program);
  }

  void draw_overlay(int viewport_width, int viewport_height, const OverlayLayout& overlay);
  void draw_lines(const LineSet& lines);
};

Display::Display(const std::string& shader_dir) : impl_(std::make_unique<Impl>()) {
  impl_->image_program = build_program(shader_dir, "display");
  impl_->overlay_program = build_program(shader_dir, "overlay");
  impl_->line_program = build_program(shader_dir, "lines");
  impl_->clip_from_world_uniform = glGetUniformLocation(impl_->line_program, "clip_from_world");
  impl_->line_colour_uniform = glGetUniformLocation(impl_->line_program, "line_colour");
  glGenVertexArrays(1, &impl_->line_vao);
  glGenBuffers(1, &impl_->line_vbo);
  glBindVertexArray(impl_->line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->line_vbo);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(impl_->image_program);
  glUniform1i(glGetUniformLocation(impl_->image_program, "image"), 0);
  impl_->viewport_uniform = glGetUniformLocation(impl_->overlay_program, "viewport");
  impl_->scale_uniform = glGetUniformLocation(impl_->overlay_program, "scale");
  glUseProgram(0);

  glGenVertexArrays(1, &impl_->empty_vao);
  glGenTextures(1, &impl_->texture);
  glBindTexture(GL_TEXTURE_2D, impl_->texture);
  // Nearest texels: at the image's own size every pixel shows exactly its CPU value.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenVertexArrays(1, &impl_->overlay_vao);
  glGenBuffers(1, &impl_->overlay_vbo);
  glBindVertexArray(impl_->overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->overlay_vbo);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(OverlayVertex),
                        reinterpret_cast<const void*>(offsetof(OverlayVertex, rgba)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

Display::~Display() = default;

void Display::set_image(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * height * 3)
    throw DisplayError("set_image: " + std::to_string(rgb.size()) + " bytes is not a " + std::to_string(width) + "x" +
                       std::to_string(height) + " RGB image");
  glBindTexture(GL_TEXTURE_2D, impl_->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 3 * width bytes, not padded to 4
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  impl_->image_width = width;
  impl_->image_height = height;
}

void Display::draw(int viewport_width, int viewport_height, int picture_height, const OverlayLayout& overlay,
                   const std::vector<const LineSet*>& lines, float picture_brightness) {
  glViewport(0, 0, viewport_width, viewport_height);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // The picture fills the window's top picture_height rows; a strip under it holds what must
  // not cover it. GL counts rows from the bottom.
  const int picture_rows = std::clamp(picture_height, 0, viewport_height);
  glViewport(0, viewport_height - picture_rows, viewport_width, picture_rows);
  if (impl_->image_width > 0 && picture_rows > 0) {
    glUseProgram(impl_->image_program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, impl_->texture);
    glBindVertexArray(impl_->empty_vao);
    // Dimmed by blending with a constant factor rather than in the shader: at 1, blending is off
    // and the image reaches the screen exactly as the CPU made it.
    const float brightness = std::clamp(picture_brightness, 0.0f, 1.0f);
    if (brightness < 1) {
      glEnable(GL_BLEND);
      glBlendColor(brightness, brightness, brightness, 1);
      glBlendFunc(GL_CONSTANT_COLOR, GL_ZERO);
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_BLEND);
  }
  for (const LineSet* set : lines)
    if (set && !set->world_xyz.empty()) impl_->draw_lines(*set);
  glViewport(0, 0, viewport_width, viewport_height);
  if (!overlay.boxes.empty() || !overlay.texts.empty()) impl_->draw_overlay(viewport_width, viewport_height, overlay);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
}

void Display::Impl::draw_overlay(int viewport_width, int viewport_height, const OverlayLayout& overlay) {
  const std::vector<OverlayVertex> triangles = overlay_triangles(overlay);
  glBindVertexArray(overlay_vao);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(OverlayVertex)), triangles.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(overlay_program);
  glUniform2f(viewport_uniform, float(viewport_width), float(viewport_height));
  glUniform1f(scale_uniform, overlay.scale);
  // Blending only here: the image itself must reach the screen unchanged.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(triangles.size()));
  glDisable(GL_BLEND);
}

void Display::Impl::draw_lines(const LineSet& lines) {
  glBindVertexArray(line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(lines.world_xyz.size() * sizeof(float)), lines.world_xyz.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(line_program);
  glUniformMatrix4fv(clip_from_world_uniform, 1, GL_FALSE, lines.clip_from_world.data());
  glUniform3f(line_colour_uniform, lines.colour[0], lines.colour[1], lines.colour[2]);
  glDrawArrays(GL_LINES, 0, GLsizei(lines.world_xyz.size() / 3));
}

std::vector<std::uint8_t> Display::read_pixels(int width, int height) {
  std::vector<std::uint8_t> bottom_up(std::size_t(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  // glReadPixels gives the bottom row first; images here are top row first.
  std::vector<std::uint8_t> rgb(bottom_up.size());
  const std::size_t row_bytes = std::size_t(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(&rgb[std::size_t(y) * row_bytes], &bottom_up[std::size_t(height - 1 - y) * row_bytes], row_bytes);
  return rgb;
}

}  // namespace raycast
