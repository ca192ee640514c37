// The display module in every headless context this build has: what the shaders draw must be
// the CPU image, pixel for pixel; plus the overlay, the shader search and shader errors, and
// the real binary's --headless output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include "accel/accel_kinds.h"
#include "core/image_io.h"
#include "gl/display.h"
#include "gl/headless_context.h"
#include "render/cost_image.h"
#include "render/frame.h"
#include "render/renderer.h"
#include "run_raycast.h"
#include "scene/scene_file.h"
#include "temp_dir.h"
#include "viewer/overlay_layout.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) { return fresh_temp_dir("raycast_display", name); }

// A sphere high on the left and a box low on the right: nothing is symmetric, so an image drawn
// upside down or mirrored cannot pass for the right one. Depths span the default range 5..9.
constexpr const char* kTinyScene =
    "screen 64 48\n"
    "camera 0 0 0 0.3\n"
    "brdf 0.8 0.4 0.2 0 0 0 1\n"
    "sphere -0.7 0.5 -6 1.0\n"
    "brdf 0.2 0.6 0.9 0 0 0 1\n"
    "box 0.2 -1.6 -8.5 1.8 1.3 1.0\n";

Frame render_tiny_scene(const fs::path& dir) {
  write_text(dir / "tiny.scn", kTinyScene);
  std::vector<std::string> warnings;
  const Scene scene = load_scene((dir / "tiny.scn").string(), warnings);
  const std::unique_ptr<Accelerator> accelerator = make_accelerator(AccelKind::kLinear, scene.shapes);
  Frame frame;
  render(scene, scene.camera, *accelerator, scene.width, scene.height, frame);
  return frame;
}

int largest_channel_difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(int(a[i]) - int(b[i])));
  return largest;
}

// Shader files copied from the source tree, so a test can break one of them.
void copy_shaders(const fs::path& to) {
  for (const char* name : {"display.vert", "display.frag", "overlay.vert", "overlay.frag"})
    fs::copy_file(fs::path(RAYCAST_SHADER_DIR) / name, to / name, fs::copy_options::overwrite_existing);
}

}  // namespace

TEST_CASE("Display: every backend is listed, and an unknown one is refused by name", "[display]") {
  const std::vector<std::string> backends = headless_backends();
  REQUIRE(!backends.empty());
#ifdef RAYCAST_HAVE_OSMESA
  CHECK(backends.front() == "osmesa");  // OSMesa is the default where it exists
#endif
  REQUIRE_THROWS_WITH(make_headless_context("vulkan", 8, 8), Catch::Contains("vulkan"));
}

TEST_CASE("Display: a synthetic image comes back pixel for pixel, top row first", "[display]") {
  // Pixel (x, y), y counted from the top, is (4x, 5y, 77): every pixel differs from its
  // neighbours, so a flip, a shift or filtering across texels changes some value.
  const int width = 37, height = 23;  // odd sizes: rows of 111 bytes are not 4-byte aligned
  std::vector<std::uint8_t> image;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.insert(image.end(), {std::uint8_t(4 * x), std::uint8_t(5 * y), 77});
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, width, height);
    CHECK(context->name() == backend);
    Display display(RAYCAST_SHADER_DIR);
    display.set_image(width, height, image);
    display.draw(width, height, height, {});
    CHECK(Display::read_pixels(width, height) == image);
  }
}

TEST_CASE("Display: a brightness dims the picture, and each line set is drawn in its own colour, undimmed",
          "[display][inspect]") {
  const int width = 37, height = 23;
  const std::vector<std::uint8_t> image = [&] {
    std::vector<std::uint8_t> rgb;
    for (int i = 0; i < width * height; ++i) rgb.insert(rgb.end(), {200, 100, 50});
    return rgb;
  }();
  // Lines given in clip space (the identity projection): a red one across at y = 0.1, which
  // lands in window row (1 - 0.1) / 2 * 23 = 10.35 from the top, and a green one down at
  // x = 0.1, in column (1 + 0.1) / 2 * 37 = 20.35.
  LineSet across, down;
  across.world_xyz = {-1, 0.1f, 0, 1, 0.1f, 0};
  down.world_xyz = {0.1f, -1, 0, 0.1f, 1, 0};
  for (LineSet* set : {&across, &down}) set->clip_from_world = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  across.colour = {1, 0, 0};
  down.colour = {0, 1, 0};
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, width, height);
    Display display(RAYCAST_SHADER_DIR);
    display.set_image(width, height, image);
    display.draw(width, height, height, {}, {&across, &down}, 0.4f);
    const std::vector<std::uint8_t> drawn = Display::read_pixels(width, height);
    const auto at = [&](int x, int y) { return &drawn[(std::size_t(y) * width + x) * 3]; };
    const std::uint8_t* corner = at(2, 2);  // far from both lines: the picture at 40%
    CHECK(std::abs(corner[0] - 80) <= 1);
    CHECK(std::abs(corner[1] - 40) <= 1);
    CHECK(std::abs(corner[2] - 20) <= 1);
    int red = 0, green = 0;
    for (int x = 0; x < width; ++x) red += at(x, 10)[0] == 255 && at(x, 10)[1] == 0 && at(x, 10)[2] == 0;
    for (int y = 0; y < height; ++y) green += at(20, y)[0] == 0 && at(20, y)[1] == 255 && at(20, y)[2] == 0;
    CHECK(red >= width - 2);     // all along the row but where the green line crosses it
    CHECK(green >= height - 1);  // drawn after the red one: over it where they cross
    // Brightness 1 draws the picture exactly, as before.
    display.draw(width, height, height, {});
    CHECK(Display::read_pixels(width, height) == image);
  }
}

TEST_CASE("Display: each image mode drawn through the shaders equals the CPU image within 1", "[display]") {
  const fs::path dir = fresh_dir("modes");
  const Frame frame = render_tiny_scene(dir);
  for (const std::string& backend : headless_backends()) {
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, frame.width, frame.height);
    Display display(RAYCAST_SHADER_DIR);
    for (ImageMode mode : kImageModes) {
      INFO("backend " << backend << ", mode " << image_mode_name(mode));
      const std::vector<std::uint8_t> expected = to_rgb8(frame, mode, DepthRange{});
      // The image must have content, or matching it would prove nothing.
      REQUIRE(std::count(expected.begin(), expected.end(), 0) < long(expected.size()) * 3 / 4);
      display.set_image(frame.width, frame.height, expected);
      display.draw(frame.width, frame.height, frame.height, {});
      const std::vector<std::uint8_t> drawn = Display::read_pixels(frame.width, frame.height);
      REQUIRE(drawn.size() == expected.size());
      REQUIRE(largest_channel_difference(drawn, expected) <= 1);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("Display: the cost strip is drawn under the picture, its bar's colours in order, the picture untouched",
          "[display][overlay][cost]") {
  const int width = 400, picture_height = 200;
  const int height = picture_height + cost_strip_height(width);
  const std::vector<std::uint8_t> grey(std::size_t(width) * picture_height * 3, 128);
  OverlayContent content;
  content.strip_lines = {"cost: tests per ray", "tests per ray: mean 82.1, max 423"};
  content.bar = ScaleBar{};
  content.bar->colours = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};  // three steps: red, green, blue
  content.bar->ticks = {{0.0f, "1"}, {1.0f, "100k"}};
  const OverlayLayout layout = lay_out_overlay(content, width, picture_height).layout;
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, width, height);
    Display display(RAYCAST_SHADER_DIR);
    display.set_image(width, picture_height, grey);
    display.draw(width, height, picture_height, layout);
    const std::vector<std::uint8_t> drawn = Display::read_pixels(width, height);
    // Every pixel of the picture is the image's: the strip covers none of it.
    CHECK(std::all_of(drawn.begin(), drawn.begin() + std::ptrdiff_t(grey.size()), [](int v) { return v == 128; }));
    // The row through the bar, in the strip: pure red, then green, then blue, each a run, in that order.
    int bar_row = -1;
    for (int y = 0; y < height && bar_row < 0; ++y)
      for (int x = 0; x < 100 && bar_row < 0; ++x) {
        const std::uint8_t* p = &drawn[(std::size_t(y) * width + x) * 3];
        if (p[0] == 255 && p[1] == 0 && p[2] == 0) bar_row = y;
      }
    REQUIRE(bar_row >= picture_height);
    std::string order;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = &drawn[(std::size_t(bar_row) * width + x) * 3];
      const char colour = p[0] == 255 && p[1] + p[2] == 0   ? 'r'
                          : p[1] == 255 && p[0] + p[2] == 0 ? 'g'
                          : p[2] == 255 && p[0] + p[1] == 0 ? 'b'
                                                            : '.';
      if (colour != '.' && (order.empty() || order.back() != colour)) order += colour;
    }
    CHECK(order == "rgb");
    // The strip is opaque black where there is no bar or text, and its text is white.
    int white = 0;
    for (int y = bar_row + 12; y < height; ++y)
      for (int x = 0; x < width; ++x) white += drawn[(std::size_t(y) * width + x) * 3] > 200;
    CHECK(white > 20);
    CHECK(drawn[(std::size_t(height - 1) * width + width - 1) * 3] == 0);
  }
}

TEST_CASE("Display: the overlay darkens and writes in the top-left corner and leaves the rest alone",
          "[display][overlay]") {
  const int width = 200, height = 150;
  const std::vector<std::uint8_t> grey(std::size_t(width) * height * 3, 128);
  OverlayContent content;
  content.lines = {"scene.scn", "mode depth"};
  const OverlayLayout layout = lay_out_overlay(content, width, height).layout;
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, width, height);
    Display display(RAYCAST_SHADER_DIR);
    display.set_image(width, height, grey);
    display.draw(width, height, height, layout);
    const std::vector<std::uint8_t> drawn = Display::read_pixels(width, height);
    auto at = [&](int x, int y) { return drawn[(std::size_t(y) * width + x) * 3]; };

    // The backing's corner is darker than the grey; some text pixel inside it is near white.
    CHECK(at(1, 1) < 100);
    int white = 0;
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 80; ++x) white += at(x, y) > 200;
    CHECK(white > 20);
    // Two short lines with their backing take about 70 x 32 font pixels:
    // everything right of x = 150 or below y = 70 is untouched.
    int changed = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        if (x >= 150 || y >= 70) changed += at(x, y) != 128;
    CHECK(changed == 0);
  }
}

TEST_CASE("Display: find_shader_dir prefers shaders/ beside the executable, then one level up, then the source",
          "[display][shaders]") {
  const fs::path dir = fresh_dir("search");
  fs::create_directories(dir / "bin" / "shaders");
  copy_shaders(dir / "bin" / "shaders");
  CHECK(fs::equivalent(find_shader_dir((dir / "bin" / "raycast").string()), dir / "bin" / "shaders"));

  fs::create_directories(dir / "build" / "src");
  fs::create_directories(dir / "build" / "shaders");
  copy_shaders(dir / "build" / "shaders");
  CHECK(fs::equivalent(find_shader_dir((dir / "build" / "src" / "raycast").string()), dir / "build" / "shaders"));

  // Nothing near the executable: the source tree's folder.
  CHECK(fs::equivalent(find_shader_dir((dir / "nowhere" / "raycast").string()), RAYCAST_SHADER_DIR));
  fs::remove_all(dir);
}

TEST_CASE("Display: with no shader folder anywhere, the error names every path tried", "[display][shaders]") {
  const fs::path dir = fresh_dir("missing");
  fs::create_directories(dir / "empty");
  write_text(dir / "display.vert", "");  // display.vert without display.frag does not count
  const std::vector<std::string> candidates = {(dir / "empty").string(), dir.string(), "/no/such/folder"};
  try {
    first_shader_dir(candidates);
    FAIL("first_shader_dir found a folder among three that hold no shaders");
  } catch (const DisplayError& error) {
    for (const std::string& candidate : candidates) CHECK_THAT(error.what(), Catch::Contains(candidate));
  }
  fs::remove_all(dir);
}

TEST_CASE("Display: a shader that does not compile throws DisplayError carrying the compiler's log",
          "[display][shaders]") {
  const fs::path dir = fresh_dir("broken");
  copy_shaders(dir);
  // An undeclared name: every GLSL compiler rejects it and names it in the log.
  write_text(dir / "display.frag",
             "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(undeclared_value); }\n");
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, 8, 8);
    try {
      Display display(dir.string());
      FAIL("Display accepted a fragment shader using an undeclared name");
    } catch (const DisplayError& error) {
      CHECK_THAT(error.what(), Catch::Contains("display.frag"));
      CHECK_THAT(error.what(), Catch::Contains("undeclared_value"));  // from the compiler's log
    }
  }
  copy_shaders(dir);
  fs::remove(dir / "overlay.frag");
  for (const std::string& backend : headless_backends()) {
    const std::unique_ptr<HeadlessContext> context = make_headless_context(backend, 8, 8);
    REQUIRE_THROWS_WITH(Display(dir.string()), Catch::Contains("overlay.frag"));
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless: window-<mode>.png equals the renderer's <mode>.png within 1, for every backend",
          "[display][e2e]") {
  const fs::path dir = fresh_dir("e2e");
  write_text(dir / "tiny.scn", kTinyScene);
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const fs::path out = dir / backend;
    const std::string scene = "'" + (dir / "tiny.scn").string() + "'";
    const RunResult run =
        run_raycast(scene + " --headless=" + backend + " --quiet --write '" + out.string() + "'", dir);
    INFO(run.err);
    REQUIRE(run.status == 0);
    for (ImageMode mode : kViewModes) {  // the cost image too: cost.png is its tests view
      INFO("mode " << image_mode_name(mode));
      const ByteImage renderer = read_png((out / (image_mode_name(mode) + ".png")).string());
      const ByteImage window = read_png((out / ("window-" + image_mode_name(mode) + ".png")).string());
      REQUIRE((window.width == 64 && window.height == 48 && window.channels == renderer.channels));
      REQUIRE(largest_channel_difference(window.values, renderer.values) <= 1);
    }
    const nlohmann::json window = nlohmann::json::parse(read_text(out / "window.json"));
    CHECK(window.at("backend") == backend);
    CHECK(window.at("mode") == "diffuse");
    CHECK(window.at("accel") == "kdbvh");
    CHECK(window.at("width") == 64);
    CHECK(window.at("height") == 48);
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --overlay: the cost view's picture is the cost image, its bar in a strip under it",
          "[display][e2e][cost]") {
  const fs::path dir = fresh_dir("cost_strip");
  write_text(dir / "tiny.scn", kTinyScene);
  const fs::path out = dir / "out";
  const int width = 400, height = 300;
  const RunResult run = run_raycast("'" + (dir / "tiny.scn").string() +
                                        "' --size 400x300 --headless --overlay --quiet --write '" + out.string() + "'",
                                    dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const ByteImage renderer = read_png((out / "cost.png").string());
  const ByteImage window = read_png((out / "window-cost.png").string());
  REQUIRE((renderer.width == width && renderer.height == height));
  // The window grew by the strip; the picture kept its size.
  REQUIRE((window.width == width && window.height == height + cost_strip_height(width)));
  // Under the settings in the top-left corner (a few lines), every pixel of the picture is the
  // cost image's own: the bar and the cost lines cover none of it.
  const std::size_t row_bytes = std::size_t(width) * 3, first_row = height / 2;
  CHECK(std::equal(window.values.begin() + std::ptrdiff_t(first_row * row_bytes),
                   window.values.begin() + std::ptrdiff_t(height * row_bytes),
                   renderer.values.begin() + std::ptrdiff_t(first_row * row_bytes)));
  // The strip holds the bar: Turbo's dark red top end, which the picture (a few tests a ray) lacks.
  const std::array<std::uint8_t, 3> top = cost_scale_bar(CostView::kTests).colours.back();
  int top_colour = 0;
  for (std::size_t i = std::size_t(height) * row_bytes; i < window.values.size(); i += 3)
    top_colour += window.values[i] == top[0] && window.values[i + 1] == top[1] && window.values[i + 2] == top[2];
  CHECK(top_colour > 0);
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --accel linear --keys 2b: the key handler picks the depth mode and the KdBVH",
          "[display][e2e]") {
  const fs::path dir = fresh_dir("keys");
  write_text(dir / "tiny.scn", kTinyScene);
  // b steps to the next row of the accelerator table: kdbvh follows linear.
  const std::string scene = "'" + (dir / "tiny.scn").string() + "'";
  const RunResult run =
      run_raycast(scene + " --headless --accel linear --keys 2b --quiet --write '" + (dir / "out").string() + "'", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const nlohmann::json window = nlohmann::json::parse(read_text(dir / "out" / "window.json"));
  CHECK(window.at("mode") == "depth");
  CHECK(window.at("accel") == "kdbvh");
  CHECK(nlohmann::json::parse(read_text(dir / "out" / "render.json")).at("accel") == "kdbvh");
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --keys 2q3: the keys after a quit key are not applied, and it says so",
          "[display][e2e][keys]") {
  const fs::path dir = fresh_dir("keys_quit");
  write_text(dir / "tiny.scn", kTinyScene);
  const std::string scene = "'" + (dir / "tiny.scn").string() + "'";
  const RunResult run =
      run_raycast(scene + " --headless --keys 2q3 --quiet --write '" + (dir / "out").string() + "'", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.err, Catch::Contains("raycast: --keys: 'q' (quit): the 1 keys after it are not applied\n"));
  const nlohmann::json window = nlohmann::json::parse(read_text(dir / "out" / "window.json"));
  CHECK(window.at("mode") == "depth");  // 2's, not 3's
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --keys: l's camera line given back to --camera renders the same images bit for bit",
          "[display][e2e][camera]") {
  const fs::path dir = fresh_dir("camera_round_trip");
  // The default scene: its `x 76` orientation has irrational quaternion parts, and the keys
  // turn nothing but move the eye to places no short decimal names (0.1 steps from -6.6).
  const std::string scene = "'" RAYCAST_SOURCE_DIR "/scenes/testscene.scn'";
  const RunResult moved = run_raycast(
      scene + " --headless --size 96x72 --quiet --keys 'wwd+ea-l' --write '" + (dir / "moved").string() + "'", dir);
  INFO(moved.err);
  REQUIRE(moved.status == 0);
  std::istringstream out(moved.out);
  std::string line, camera, screen;
  while (std::getline(out, line)) {
    if (line.rfind("camera ", 0) == 0) camera = line;
    if (line.rfind("screen ", 0) == 0) screen = line;
  }
  INFO(moved.out);
  REQUIRE(screen == "screen 96 72");
  REQUIRE_FALSE(camera.empty());
  const nlohmann::json render = nlohmann::json::parse(read_text(dir / "moved" / "render.json"));
  CHECK(render.at("camera") == camera);
  CHECK(render.at("screen") == screen);
  CHECK(nlohmann::json::parse(read_text(dir / "moved" / "window.json")).at("camera") == camera);

  const RunResult again = run_raycast(
      scene + " --size 96x72 --quiet --camera '" + camera + "' --write '" + (dir / "again").string() + "'", dir);
  INFO(again.err);
  REQUIRE(again.status == 0);
  for (const char* name : {"diffuse.pfm", "depth.pfm", "normal.pfm"}) {
    INFO(name);
    CHECK(read_text(dir / "again" / name) == read_text(dir / "moved" / name));
  }
  // Not vacuous: the file's own camera gives another picture.
  const RunResult file_view =
      run_raycast(scene + " --size 96x72 --quiet --write '" + (dir / "file").string() + "'", dir);
  REQUIRE(file_view.status == 0);
  CHECK(read_text(dir / "file" / "depth.pfm") != read_text(dir / "moved" / "depth.pfm"));
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --keys v: the root box's edge is drawn on the pixel its point projects to",
          "[display][e2e][boxes]") {
  // Two spheres of radius 0.5 at x = -1 and 1: KdBVH's root box spans [-1.5, 1.5] x [-0.5, 0.5]
  // x [-0.5, 0.5]. The camera at z = 10 looks down -z (rx = 0.5 * 80 / 60): the midpoint
  // (0, 0.5, 0.5) of the front face's top edge is at dx = 0, dy = 0.5 / (0.5 * 9.5), so at pixel
  // column 39.5 and row (1 - dy) / 2 * 60 - 0.5 = 26.3 from the top, between the spheres.
  const fs::path dir = fresh_dir("boxes");
  write_text(dir / "two.scn",
             "screen 80 60\ncamera 0 0 10 0.5\nbrdf 0.2 0.4 0.8 0 0 0 1\nsphere -1 0 0 0.5\nsphere 1 0 0 0.5\n");
  const std::string scene = "'" + (dir / "two.scn").string() + "'";
  const auto yellow_near = [](const ByteImage& image, int cx, int cy, int reach) {
    int count = 0;
    for (int y = cy - reach; y <= cy + reach; ++y)
      for (int x = cx - reach; x <= cx + reach; ++x) {
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
        const std::uint8_t* p = &image.values[(std::size_t(y) * image.width + x) * 3];
        count += p[0] == 255 && p[1] == 255 && p[2] == 0;
      }
    return count;
  };
  for (const std::string& backend : headless_backends()) {
    INFO("backend " << backend);
    const fs::path with = dir / (backend + "_v"), without = dir / backend;
    REQUIRE(run_raycast(scene + " --headless=" + backend + " --quiet --keys v --write '" + with.string() + "'", dir)
                .status == 0);
    REQUIRE(run_raycast(scene + " --headless=" + backend + " --quiet --write '" + without.string() + "'", dir).status ==
            0);
    const ByteImage boxes = read_png((with / "window-diffuse.png").string());
    const ByteImage plain = read_png((without / "window-diffuse.png").string());
    CHECK(yellow_near(boxes, 40, 26, 1) > 0);
    CHECK(yellow_near(plain, 40, 26, 40) == 0);  // nothing yellow anywhere without v
    CHECK(yellow_near(boxes, 5, 5, 3) == 0);     // and nothing far from the box's edges
    // The box's own pixels only: the picture under the lines is the renderer's.
    const ByteImage renderer = read_png((with / "diffuse.png").string());
    CHECK(largest_channel_difference(plain.values, renderer.values) <= 1);
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --keys v: a box around the eye is clipped at the near plane, not smeared",
          "[display][e2e][boxes]") {
  // The eye at the origin inside one box, [-1, 1] x [-1, 1] x [-4, 8], looking down -z at 80x60
  // (ry = 0.5, rx = 0.5 * 80 / 60). The far face at distance 4 projects to the rectangle of
  // dx = +-1 / (4 rx) = +-0.375, dy = +-1 / (4 ry) = +-0.5: pixel columns 24.5 to 54.5, rows 14.5
  // to 44.5. The four edges along z leave its corners outwards at 45 degrees in pixels (rx / ry
  // is the image's 80 / 60), so the top left one reaches the top row at column 24.5 - 14.5 = 10.
  // A small sphere inside gives KdBVH a second shape (with one, it has no box to draw).
  // The back face at z = 8 is behind the eye: projected without clipping (divided by a negative
  // w) it would land inside that rectangle, at columns 32 to 47 and rows 22 to 37, and the z
  // edges would cross it. Clipped, nothing yellow lies inside the far face's rectangle.
  const fs::path dir = fresh_dir("boxes_around_eye");
  write_text(dir / "room.scn",
             "screen 80 60\ncamera 0 0 0 0.5\nbrdf 0.2 0.4 0.8 0 0 0 1\nbox -1 -1 -4 2 2 12\n"
             "sphere 0.5 0.5 -3 0.1\n");
  const std::string scene = "'" + (dir / "room.scn").string() + "'";
  const auto yellow_in = [](const ByteImage& image, int x0, int y0, int x1, int y1) {
    int count = 0;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::uint8_t* p = &image.values[(std::size_t(y) * image.width + x) * 3];
        count += p[0] == 255 && p[1] == 255 && p[2] == 0;
      }
    return count;
  };
  for (const std::string& backend : headless_backends()) {
    for (const char* accel : {"kdbvh", "bvh"}) {
      INFO("backend " << backend << ", " << accel);
      const fs::path out = dir / (backend + "_" + accel);
      REQUIRE(run_raycast(scene + " --headless=" + backend + " --accel " + accel + " --quiet --keys v --write '" +
                              out.string() + "'",
                          dir)
                  .status == 0);
      const ByteImage image = read_png((out / "window-diffuse.png").string());
      REQUIRE(image.width == 80);
      CHECK(yellow_in(image, 39, 13, 40, 16) > 0);   // the far face's top edge, at row 14.5
      CHECK(yellow_in(image, 39, 43, 40, 46) > 0);   // and its bottom edge, at row 44.5
      CHECK(yellow_in(image, 23, 29, 26, 30) > 0);   // its left edge, at column 24.5
      CHECK(yellow_in(image, 27, 17, 52, 42) == 0);  // inside it: nothing, the back face is clipped away
      CHECK(yellow_in(image, 9, 0, 11, 1) > 0);      // a z edge runs out to the top row
    }
  }
  fs::remove_all(dir);
}
