// Viewer::view() for known states, the viewer driven as the window drives it (keys and ticks of
// a stepped clock): the title, the overlay's lines in their order, the picture of a sphere seen
// head-on in each mode, v's boxes, the cost image's colour bar, and the first load's warnings.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "render/colour_map.h"
#include "render/shape_colour.h"
#include "session_support.h"
#include "viewer/key_table.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;

namespace {

const std::string kDash = " \xe2\x80\x94 ";  // the title's separator, an em dash between spaces

// A sphere of radius 3 at the origin, seen from z = 10 in an odd-sized window, so that the
// centre pixel's ray runs along the axis and meets the sphere at t = 7: the middle of the
// default depth range [5, 9].
constexpr const char* kSphereScene = "screen 33 25\ncamera 0 0 10 0.5\nbrdf 0.2 0.4 0.6 0 0 0 1\nsphere 0 0 0 3\n";

struct SphereViewer {
  explicit SphereViewer(const std::string& name, bool auto_depth = false)
      : auto_depth_range(auto_depth), folder{fresh_temp_dir("raycast_viewer_view", name)}, v(load(), settings()) {}
  Scene load() const {
    std::ofstream(folder.path / "sphere.scn") << kSphereScene;
    return load_file(folder.path / "sphere.scn");
  }
  ViewerSettings settings() const {
    ViewerSettings settings = small_settings(folder.path / "out");
    settings.width = 33;
    settings.height = 25;
    settings.depth_range.automatic = auto_depth_range;
    return settings;
  }
  bool auto_depth_range;
  RemovedAtEnd folder;
  Viewer v;
  Clock::time_point now{};
};

// The RGB of pixel (x, y) of a picture stored top row first, y counted from the bottom.
std::vector<int> pixel(const ByteImage& image, int x, int y) {
  const std::size_t i = (std::size_t(image.height - 1 - y) * image.width + x) * 3;
  return {image.values[i], image.values[i + 1], image.values[i + 2]};
}

std::string render_line(const RenderStats& stats) {
  char text[96];
  std::snprintf(text, sizeof text, "render %.1f ms (%.0f fps), %.2f Mrays/s", stats.render_ms, 1000.0 / stats.render_ms,
                rays_per_second(stats) / 1e6);
  return text;
}

}  // namespace

TEST_CASE("Viewer view: the title names the scene, mode and accelerator, then the frame's time once it ends",
          "[viewer][viewer_view]") {
  SmallViewer session("title");
  Viewer& v = session.v;
  const ViewerView first = v.view();
  CHECK(first.title == "raycast" + kDash + "small.scn" + kDash + "diffuse" + kDash + "kdbvh" + kDash + "rendering 0%");
  CHECK(first.image == nullptr);  // nothing to show before the first pass has started
  CHECK((first.width == 64 && first.height == 48));
  CHECK(first.drawable);

  tick_until_idle(v, session.now);
  REQUIRE(v.last_full_pass());
  const double ms = v.last_full_pass()->stats.render_ms;
  REQUIRE(ms > 0);
  char tail[64];
  std::snprintf(tail, sizeof tail, "%.0f ms, %.0f fps", ms, 1000.0 / ms);
  CHECK(v.view().title == "raycast" + kDash + "small.scn" + kDash + "diffuse" + kDash + "kdbvh" + kDash + tail);
  v.key('2');
  CHECK(v.view().title == "raycast" + kDash + "small.scn" + kDash + "depth" + kDash + "kdbvh" + kDash + tail);
}

TEST_CASE("Viewer view: the overlay gives the scene, each setting beside its keys, the time and the help hint",
          "[viewer][viewer_view]") {
  SmallViewer session("overlay");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  REQUIRE(v.last_full_pass());
  const std::vector<std::string> lines = v.view().overlay;
  REQUIRE(lines.size() == 6);  // nothing running, so no status line
  CHECK(lines[0] == "small.scn");
  CHECK(lines[1] == "mode  diffuse  [" + keys_for(KeyTopic::kMode) + "]");
  CHECK(lines[2] == "accel kdbvh  [" + keys_for(KeyTopic::kAccel) + "]");
  // The small scene's box: unit spheres at (+-1.5, 0, 0) and a 6 x 1 x 1 box from (-3, -3, -2),
  // so from (-3, -3, -2) to (3, 1, 1): the first step is a hundredth of its diagonal.
  CHECK(v.state().move_step == Approx(0.01 * std::sqrt(6.0 * 6.0 + 4.0 * 4.0 + 3.0 * 3.0)));
  const double first_step = v.state().move_step;
  // Three digits are enough to see a step change: sqrt(61) / 100 = 0.078102...
  const auto step_line = [](const std::string& step) {
    return "step  " + step + " per " + keys_for(KeyTopic::kCamera) + "  [" + keys_for(KeyTopic::kStep) + "]";
  };
  CHECK(lines[3] == step_line("0.0781"));
  CHECK(lines[4] == render_line(v.last_full_pass()->stats));
  CHECK(lines[5] == keys_for(KeyTopic::kHelp) + ": list the keys");

  const std::string printed = printed_by(session.folder.path, [&] { v.key('h'); });  // h also prints the keys
  const std::vector<std::string> help = key_help_lines();
  const std::vector<std::string> with_help = v.view().overlay;
  REQUIRE(with_help.size() == lines.size() + help.size());
  CHECK(with_help[5] == keys_for(KeyTopic::kHelp) + ": hide the keys");
  CHECK(std::equal(help.begin(), help.end(), with_help.begin() + 6));  // the key list last
  CHECK_FALSE(printed.empty());

  v.key('+');  // the step doubles, and the overlay says so
  CHECK(v.state().move_step == 2 * first_step);
  CHECK(v.view().overlay[3] == step_line("0.156"));
}

TEST_CASE("Viewer view: o hides the whole overlay but not the picture or the title", "[viewer][viewer_view]") {
  SmallViewer session("overlay_off");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  const std::string title = v.view().title;
  v.key('o');
  const ViewerView hidden = v.view();
  CHECK(hidden.overlay.empty());
  CHECK_FALSE(hidden.bar);
  CHECK(hidden.image != nullptr);
  CHECK(hidden.title == title);
  v.key('o');
  CHECK_FALSE(v.view().overlay.empty());
}

TEST_CASE("Viewer view: the picture is a sphere seen head-on, in the mode shown", "[viewer][viewer_view]") {
  SphereViewer session("sphere");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  const ViewerView diffuse = v.view();
  REQUIRE(diffuse.image);
  REQUIRE(diffuse.image->width == 33);
  REQUIRE(diffuse.image->height == 25);
  REQUIRE(diffuse.image->channels == 3);
  CHECK(pixel(*diffuse.image, 16, 12) == std::vector<int>{51, 102, 153});  // KD (0.2, 0.4, 0.6)
  CHECK(pixel(*diffuse.image, 0, 0) == std::vector<int>{0, 0, 0});         // the corners miss
  CHECK(pixel(*diffuse.image, 32, 24) == std::vector<int>{0, 0, 0});
  const std::uint64_t diffuse_version = diffuse.image_version;
  CHECK(v.view().image_version == diffuse_version);  // nothing changed: nothing to upload again

  v.key('2');
  const ViewerView depth = v.view();
  REQUIRE(depth.image);
  CHECK(depth.image_version != diffuse_version);
  // t = 10 - 3 = 7, half-way between the range's 5 and 9: 127.5, rounded up.
  CHECK(pixel(*depth.image, 16, 12) == std::vector<int>{128, 128, 128});
  CHECK(pixel(*depth.image, 0, 0) == std::vector<int>{0, 0, 0});

  v.key('3');
  const ViewerView normal = v.view();
  REQUIRE(normal.image);
  CHECK(pixel(*normal.image, 16, 12) == std::vector<int>{128, 128, 255});  // (0, 0, 1): facing the camera
  // Left of the centre the normal leans to -x, right of it to +x.
  CHECK(pixel(*normal.image, 12, 12)[0] < 128);
  CHECK(pixel(*normal.image, 20, 12)[0] > 128);
}

TEST_CASE("Viewer view: the depth mode's overlay names the range, auto's the frame's own",
          "[viewer][viewer_view][depth]") {
  const auto depth_lines = [](const std::vector<std::string>& overlay) {
    std::vector<std::string> lines;
    for (const std::string& line : overlay)
      if (line.rfind("depth: ", 0) == 0) lines.push_back(line);
    return lines;
  };
  SphereViewer fixed("depth_fixed");
  tick_until_idle(fixed.v, fixed.now);
  CHECK(depth_lines(fixed.v.view().overlay).empty());  // only in the depth mode
  fixed.v.key('2');
  CHECK(depth_lines(fixed.v.view().overlay) == std::vector<std::string>{"depth: t 5 to 9"});

  SphereViewer automatic("depth_auto", /*auto_depth=*/true);
  tick_until_idle(automatic.v, automatic.now);
  automatic.v.key('2');
  const ViewerView view = automatic.v.view();
  // The nearest hit, t = 10 - 3 = 7 on the axis, is black; the farthest (the sphere's rim) white.
  REQUIRE(view.image);
  CHECK(pixel(*view.image, 16, 12) == std::vector<int>{0, 0, 0});
  const std::vector<std::string> lines = depth_lines(view.overlay);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("depth: t 7 to ", 0) == 0);
  CHECK(lines[0].find("(auto)") != std::string::npos);
}

TEST_CASE("Viewer view: 5 shows the id image, the sphere in its colour and the misses black",
          "[viewer][viewer_view][id]") {
  SphereViewer session("id");
  tick_until_idle(session.v, session.now);
  session.v.key('5');
  const ViewerView view = session.v.view();
  REQUIRE(view.image);
  const Rgb8 colour = shape_colour(0);  // the scene's one shape, scene index 0
  CHECK(pixel(*view.image, 16, 12) == std::vector<int>{colour[0], colour[1], colour[2]});
  CHECK(pixel(*view.image, 0, 0) == std::vector<int>{0, 0, 0});
  CHECK(view.overlay[1].rfind("mode  id  [", 0) == 0);
}

TEST_CASE("Viewer view: v draws the KdBVH's root box, the scene's bounds, and the overlay names the level",
          "[viewer][viewer_view][boxes]") {
  SmallViewer session("boxes");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  CHECK(v.view().boxes == nullptr);  // v is off
  v.key('v');
  const ViewerView view = v.view();
  REQUIRE(view.boxes);
  const std::vector<float>& xyz = view.boxes->world_xyz;
  REQUIRE(xyz.size() == 12 * 2 * 3);  // one box: twelve edges of two ends
  // kSmallScene's spheres span x -2.5..2.5, y and z -1..1; its box x -3..3, y -3..-2, z -2..-1.
  const float lows[3] = {-3, -3, -2}, highs[3] = {3, 1, 1};
  for (int axis = 0; axis < 3; ++axis) {
    INFO("axis " << axis);
    float low = xyz[std::size_t(axis)], high = low;
    for (std::size_t i = std::size_t(axis); i < xyz.size(); i += 3) {
      low = std::min(low, xyz[i]);
      high = std::max(high, xyz[i]);
    }
    CHECK(low == Approx(lows[axis]).margin(1e-5));
    CHECK(high == Approx(highs[axis]).margin(1e-5));
  }
  const int levels = v.built(AccelKind::kKdBvh)->structure->box_levels();
  CHECK(view.overlay.back() == "boxes: kdbvh level 0 of 0.." + std::to_string(levels) + ", 1 box  [v , .]");

  // Moving the eye keeps the world's lines and projects them anew.
  const std::array<float, 16> before = view.boxes->clip_from_world;
  v.key('w');
  const ViewerView moved = v.view();
  REQUIRE(moved.boxes);
  CHECK(moved.boxes->world_xyz == xyz);
  CHECK(moved.boxes->clip_from_world != before);

  v.key('v');
  const ViewerView off = v.view();
  CHECK(off.boxes == nullptr);
  CHECK(off.overlay.back().rfind("boxes: ", 0) == std::string::npos);
}

TEST_CASE("Viewer view: v over the linear list draws nothing and says it is not a tree",
          "[viewer][viewer_view][boxes]") {
  SmallViewer session("boxes_linear", [](ViewerSettings& settings) { settings.accel = AccelKind::kLinear; });
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.key('v');
  const ViewerView view = v.view();
  REQUIRE(view.boxes);
  CHECK(view.boxes->world_xyz.empty());
  CHECK(view.overlay.back() == "boxes: linear is not a tree (b: kdbvh or bvh)");
}

TEST_CASE("Viewer view: the cost image brings its colour bar, the other modes none", "[viewer][viewer_view][cost]") {
  SmallViewer session("cost_bar");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  CHECK_FALSE(v.view().bar);
  v.key('4');
  tick_until_idle(v, session.now);  // the cost pass
  const ViewerView cost = v.view();
  REQUIRE(cost.bar);
  CHECK(cost.bar->colours.size() == 64);
  CHECK(cost.title.find(kDash + "cost" + kDash) != std::string::npos);
  v.key('1');
  CHECK_FALSE(v.view().bar);
}

TEST_CASE("Viewer view: the first load's warnings are noted under the scene's name until a key",
          "[viewer][viewer_view]") {
  SmallViewer session("warnings", [](ViewerSettings& settings) { settings.warning_count = 2; });
  Viewer& v = session.v;
  const std::vector<std::string> lines = v.view().overlay;
  REQUIRE(lines.size() >= 2);
  CHECK(lines[0] == "small.scn");
  CHECK(lines[1] == "2 warnings (see terminal); any key hides this");
  v.key('1');
  const std::vector<std::string> after = v.view().overlay;
  CHECK(std::none_of(after.begin(), after.end(),
                     [](const std::string& line) { return line.find("warnings") != std::string::npos; }));
}

TEST_CASE("Viewer view: after b the title gives no time until the new accelerator's frame ends",
          "[viewer][viewer_view]") {
  SmallViewer session("title_after_b");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  std::string title;
  printed_by(session.folder.path, [&] {  // b prints the new frame's time when it ends
    v.key('b');
    title = v.view().title;
  });
  const std::string prefix =
      "raycast" + kDash + "small.scn" + kDash + "diffuse" + kDash + accel_name(v.state().accel) + kDash;
  CHECK_THAT(title, Catch::StartsWith(prefix + "rendering "));
  printed_by(session.folder.path, [&] { tick_until_idle(v, session.now); });
  CHECK_THAT(v.view().title, Catch::StartsWith(prefix) && Catch::EndsWith(" fps"));
}

namespace {

// The colour a cost shows at on a log scale from low to high, worked out here from the scale's
// definition (position log(value / low) / log(high / low), clamped to [0, 1]), not by LogScale.
Rgb8 colour_on_log_scale(double value, double low, double high) {
  const double position = value <= low ? 0 : std::min(1.0, std::log(value / low) / std::log(high / low));
  return turbo(position);
}

bool any_line_has(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& line) { return line.find(part) != std::string::npos; });
}

bool pixel_is(const ByteImage& image, std::size_t pixel, const Rgb8& colour) {
  return image.values[pixel * 3] == colour[0] && image.values[pixel * 3 + 1] == colour[1] &&
         image.values[pixel * 3 + 2] == colour[2];
}

}  // namespace

TEST_CASE("Viewer view: f spreads the cost image from the frame's fewest tests to its most, f again fixes it",
          "[viewer][viewer_view][cost]") {
  SmallViewer session("frame_scale");  // kdbvh: the rays' tests differ from pixel to pixel
  Viewer& v = session.v;
  v.key('4');
  tick_until_idle(v, session.now);
  const Frame frame = v.frame();
  REQUIRE(frame.cost.size() == std::size_t(frame.width) * frame.height);
  std::uint32_t fewest = ~0u, most = 0;
  for (const RayCost& cost : frame.cost) {
    fewest = std::min(fewest, cost.box_tests + cost.shape_tests);
    most = std::max(most, cost.box_tests + cost.shape_tests);
  }
  REQUIRE(most > 2 * fewest);  // a spread worth spreading
  for (const bool own : {true, false}) {
    v.key('f');
    REQUIRE(v.state().cost_scale == (own ? CostScaleKind::kFrame : CostScaleKind::kFixed));
    const ViewerView view = v.view();
    REQUIRE(view.image);
    const double low = own ? std::max(1u, fewest) : 1, high = own ? most : 1e5;
    std::size_t wrong = 0;
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width; ++x) {
        const RayCost& cost = frame.cost[frame.index(x, y)];
        const std::size_t shown = std::size_t(frame.height - 1 - y) * frame.width + x;  // top row first
        wrong += !pixel_is(*view.image, shown, colour_on_log_scale(cost.box_tests + cost.shape_tests, low, high));
      }
    CHECK(wrong == 0);
    CHECK(any_line_has(v.cost_lines(), own ? "log " + std::to_string(std::max(1u, fewest)) + " to " +
                                                 std::to_string(most) + ", this frame's"
                                           : "log 1 to 100k, fixed"));
    REQUIRE(view.bar);
    CHECK(view.bar->ticks.front().second == (own ? std::to_string(std::max(1u, fewest)) : "1"));
  }
}

TEST_CASE("Viewer view: the time view clamps the slowest 0.1% of rays at the frame's 99.9th percentile",
          "[viewer][viewer_view][cost]") {
  SmallViewer session("time_clamp");
  Viewer& v = session.v;
  v.key('4');
  v.key('4');  // time per ray
  tick_until_idle(v, session.now);
  const Frame frame = v.frame();
  std::vector<float> times;
  for (const RayCost& cost : frame.cost) times.push_back(cost.ns);
  std::sort(times.begin(), times.end());
  // The nearest rank: 99.9% of the rays took at most this long.
  const double p999 = times[std::size_t(std::ceil(0.999 * double(times.size()))) - 1];
  for (const bool own : {false, true}) {
    if (own) v.key('f');
    const ViewerView view = v.view();
    REQUIRE(view.image);
    const double low = own ? std::max(1.0, double(times.front())) : 10, high = own ? std::max(p999, 2 * low) : 1e6;
    std::size_t wrong = 0;
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width; ++x) {
        const double ns = std::min(double(frame.cost[frame.index(x, y)].ns), p999);
        wrong += !pixel_is(*view.image, std::size_t(frame.height - 1 - y) * frame.width + x,
                           colour_on_log_scale(ns, low, high));
      }
    CHECK(wrong == 0);
  }
  // Times in ns, us or ms, never as a raw count of nanoseconds.
  const std::string summary = v.cost_lines()[1];
  CHECK_THAT(summary, Catch::StartsWith("time per ray: mean "));
  CHECK((summary.find(" ns") != std::string::npos || summary.find(" us") != std::string::npos));
  if (times.back() > 2 * p999) CHECK_THAT(summary, Catch::Contains(", noisy: clamped at "));
}

TEST_CASE("Viewer view: the cost pass's time is said apart, and the render's own stays in the overlay and title",
          "[viewer][viewer_view][cost]") {
  SmallViewer session("cost_time", [](ViewerSettings& settings) { settings.quiet = false; });
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  REQUIRE(v.last_full_pass());
  REQUIRE_FALSE(v.last_full_pass()->cost);
  const RenderStats plain = v.last_full_pass()->stats;
  const std::string printed = printed_by(session.folder.path, [&] {
    v.key('4');
    tick_until_idle(v, session.now);
  });
  REQUIRE(v.last_full_pass()->cost);
  const double cost_ms = v.last_full_pass()->stats.render_ms;
  CHECK_THAT(printed, Catch::StartsWith("cost pass, kdbvh: 64x48 in "));
  const ViewerView cost = v.view();
  CHECK(std::count(cost.overlay.begin(), cost.overlay.end(), render_line(plain)) ==
        1);  // the plain render's time, not the cost pass's
  char cost_line[32];
  std::snprintf(cost_line, sizeof cost_line, "cost pass %.0f ms (", cost_ms);
  CHECK(any_line_has(cost.overlay, cost_line));
  CHECK(cost.title.find(kDash + "kdbvh" + kDash) != std::string::npos);
  char title_tail[32];
  std::snprintf(title_tail, sizeof title_tail, "%.0f ms, ", plain.render_ms);
  CHECK(cost.title.find(title_tail) != std::string::npos);
  v.key('1');  // the frame is the cost pass's; the time shown stays the render's
  const ViewerView back = v.view();
  CHECK(std::count(back.overlay.begin(), back.overlay.end(), render_line(plain)) == 1);
  CHECK_FALSE(any_line_has(back.overlay, "cost pass"));
}
