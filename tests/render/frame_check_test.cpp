// check_frame: a student's images against this program's frame. The truths: a frame's own images
// agree with it (PFM and PNG alike), and the images of a scene with one sphere moved disagree
// exactly where the two renders do, naming that sphere's line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "accel/accel_kinds.h"
#include "render/frame_check.h"
#include "render/renderer.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// Line 4 is the sphere that the moved scene shifts to the right; line 5 a box behind.
const char* const kCheckScene =
    "screen 40 30\ncamera 0 0 10 0.4\nbrdf 0.7 0.5 0.3 0 0 0 1\n"
    "sphere -0.5 0.1 0 1.5\n"
    "box -6 -6 -4 12 12 1\n";

std::string moved(const std::string& text) {
  std::string moved_text = text;
  moved_text.replace(moved_text.find("sphere -0.5"), 11, "sphere 0.25");
  return moved_text;
}

Frame rendered(const std::string& name, const std::string& text, Scene* keep = nullptr) {
  Scene scene = load_text(name, text);
  const BuiltAccelerator built = build_accelerator(AccelKind::kKdBvh, scene.shapes);
  Frame frame;
  render(scene, scene.camera, *built.structure, scene.width, scene.height, frame);
  if (keep) *keep = std::move(scene);
  return frame;
}

TheirImages pfm_images_of(const Frame& frame) {
  TheirImages images;
  images.depth_t = FloatImage{frame.width, frame.height, 1, frame.depth};
  std::vector<float> normal;
  for (const Vec3f& n : frame.normal) normal.insert(normal.end(), {n.x(), n.y(), n.z()});
  images.normal = FloatImage{frame.width, frame.height, 3, normal};
  return images;
}

TheirImages png_images_of(const Frame& frame) {
  TheirImages images;
  images.depth_grey = ByteImage{frame.width, frame.height, 3, to_rgb8(frame, ImageMode::kDepth, DepthRange{})};
  images.normal_rgb = ByteImage{frame.width, frame.height, 3, to_rgb8(frame, ImageMode::kNormal, DepthRange{})};
  return images;
}

}  // namespace

TEST_CASE("Frame check: a frame's own PFM and PNG images agree with it", "[render][check]") {
  Scene scene;
  const Frame ours = rendered("check_own", kCheckScene, &scene);
  const CheckResult pfm = check_frame(scene, ours, DepthRange{}, pfm_images_of(ours));
  CHECK(pfm.agrees());
  CHECK(pfm.compared == std::vector<std::string>{"depth.pfm", "normal.pfm"});
  CHECK(pfm.shapes.empty());
  const CheckResult png = check_frame(scene, ours, DepthRange{}, png_images_of(ours));
  CHECK(png.agrees());
  CHECK(png.depth_in_grey);
  CHECK(png.compared == std::vector<std::string>{"depth.png", "normal.png"});
}

TEST_CASE("Frame check: a moved sphere's pixels are named by that sphere's line", "[render][check]") {
  Scene scene;
  const Frame ours = rendered("check_original", kCheckScene, &scene);
  const Frame theirs = rendered("check_moved", moved(kCheckScene));
  // The truth, pixel by pixel: where the two renders' depths differ by more than the documented
  // tolerance, 1e-3 x max(1, t).
  long long differing = 0;
  for (std::size_t i = 0; i < ours.depth.size(); ++i)
    differing += std::abs(ours.depth[i] - theirs.depth[i]) > 1e-3 * std::max(1.0f, ours.depth[i]);
  REQUIRE(differing > 20);

  const CheckResult result = check_frame(scene, ours, DepthRange{}, pfm_images_of(theirs));
  CHECK_FALSE(result.agrees());
  CHECK(result.missed == 0);  // the box behind fills the view: every pixel is hit in both
  CHECK(result.extra == 0);
  CHECK(result.depth == differing);
  REQUIRE_FALSE(result.shapes.empty());
  // The sphere (line 4) where ours shows it and theirs the box; the box (line 5) where ours shows it and theirs the
  // sphere.
  std::set<std::size_t> lines;
  for (const ShapeDifferences& shape : result.shapes) lines.insert(shape.line);
  CHECK(lines == std::set<std::size_t>{4, 5});
  const auto sphere = std::find_if(result.shapes.begin(), result.shapes.end(),
                                   [](const ShapeDifferences& shape) { return shape.line == 4; });
  CHECK(sphere->name == "sphere line 4");
  CHECK(sphere->depth_off_max > 1.0);  // the sphere's front (t about 8.5) against the box (t 13)
  // The difference image: red where the depth is off, dim grey elsewhere.
  std::size_t red = 0;
  for (std::size_t i = 0; i < result.depth_image.size(); i += 3)
    red += result.depth_image[i] == 255 && result.depth_image[i + 1] == 0 && result.depth_image[i + 2] == 0;
  CHECK(red == std::size_t(differing));
}

TEST_CASE("Frame check: pixels yours misses or only yours hits are counted apart", "[render][check]") {
  Scene scene;
  const Frame ours = rendered("check_misses", "screen 20 20\ncamera 0 0 10 0.4\nsphere 0 0 0 2\n", &scene);
  TheirImages theirs = pfm_images_of(ours);
  theirs.depth_t->values[ours.index(10, 10)] = 0;  // a hit pixel shown as a miss
  theirs.depth_t->values[ours.index(0, 0)] = 3;    // a miss shown as a hit
  const CheckResult result = check_frame(scene, ours, DepthRange{}, theirs);
  CHECK(result.missed == 1);
  CHECK(result.extra == 1);
  REQUIRE(result.shapes.size() == 1);
  CHECK(result.shapes[0].name == "sphere line 3");
  CHECK(result.shapes[0].missed == 1);
}

TEST_CASE("Frame check: a normal beyond the tolerance is counted, one within it is not", "[render][check]") {
  Scene scene;
  const Frame ours = rendered("check_normals", "screen 20 20\ncamera 0 0 10 0.4\nsphere 0 0 0 2\n", &scene);
  TheirImages theirs = pfm_images_of(ours);
  const std::size_t centre = ours.index(10, 10);
  REQUIRE(ours.hit[centre]);
  const Vec3f n = ours.normal[centre];
  // Turned by 0.5 degrees about an axis across it: agrees; then by 5: differs.
  const Vec3f across = n.unitOrthogonal();
  for (const auto& [degrees, counted] : {std::pair<double, long long>{0.5, 0}, {5.0, 1}}) {
    const Vec3f turned = Eigen::AngleAxisf(float(degrees / 57.29577951308232), across) * n;
    for (int c = 0; c < 3; ++c) theirs.normal->values[centre * 3 + c] = turned[c];
    const CheckResult result = check_frame(scene, ours, DepthRange{}, theirs);
    INFO(degrees << " degrees");
    CHECK(result.normal == counted);
    if (counted) CHECK(result.normal_off_max == Approx(degrees).epsilon(1e-3));
  }
}
