// raycast --check DIR, --depth-range auto and id.pfm through the real binary: a student's folder
// checked against this program's own images (agrees, exit 0) and against a render with one
// sphere moved (the report names that sphere's line, exit 1); bad input exits 2 naming the file;
// and nothing in the folder but raycast's check files is touched.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/image_io.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

// Lines 4 and 5 the spheres (5 is the one the moved scene shifts), 6 the box behind them, which
// fills the lower part of the view so that the image has misses above it.
const char* const kStudentScene =
    "screen 40 30\ncamera 0 0 10 0.4\nbrdf 0.7 0.5 0.3 0 0 0 1\n"
    "sphere -1.6 0.3 0 1\n"
    "sphere 1.4 0.1 0 1.2\n"
    "box -6 -6 -3 12 5 1\n";

std::string with_sphere_moved(std::string text) {
  text.replace(text.find("sphere 1.4 0.1"), 14, "sphere 0.9 0.4");
  return text;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// A scratch folder holding the scene as student.scn.
fs::path student_folder(const std::string& name) {
  const fs::path dir = fresh_temp_dir("raycast_check_e2e", name);
  write_text(dir / "student.scn", kStudentScene);
  return dir;
}

// Renders text with --write into dir/folder: the student's images, as this program writes them.
void write_images_of(const fs::path& dir, const std::string& text, const std::string& folder) {
  write_text(dir / "images.scn", text);
  const RunResult run = run_raycast(quoted(dir / "images.scn") + " --quiet --write " + quoted(dir / folder), dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
}

RunResult check(const fs::path& dir, const std::string& folder, const std::string& more = "") {
  return run_raycast(quoted(dir / "student.scn") + " --quiet --check " + quoted(dir / folder) + more, dir);
}

std::string bytes_of(const fs::path& path) { return read_text(path); }

}  // namespace

TEST_CASE("raycast --check: this program's own images agree, exit 0, and the folder keeps them", "[e2e][check]") {
  const fs::path dir = student_folder("own");
  write_images_of(dir, kStudentScene, "mine");
  const std::string depth_before = bytes_of(dir / "mine" / "depth.pfm");
  const RunResult run = check(dir, "mine");
  INFO(run.out << run.err);
  CHECK(run.status == 0);
  CHECK(run.out.find("everything agrees") != std::string::npos);
  CHECK(run.out.find("depth.pfm, normal.pfm") != std::string::npos);
  for (const char* name : {"check-depth.png", "check-normal.png", "check.json", "depth.pfm", "id.pfm", "render.json"})
    CHECK(fs::exists(dir / "mine" / name));
  CHECK(bytes_of(dir / "mine" / "depth.pfm") == depth_before);
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "mine" / "check.json"));
  CHECK(json.at("agrees") == true);
  CHECK(json.at("shapes").empty());

  // The PNGs alone agree too.
  fs::create_directories(dir / "png");
  fs::copy_file(dir / "mine" / "depth.png", dir / "png" / "depth.png");
  fs::copy_file(dir / "mine" / "normal.png", dir / "png" / "normal.png");
  const RunResult png = check(dir, "png");
  INFO(png.out << png.err);
  CHECK(png.status == 0);
  CHECK(png.out.find("depth.png, normal.png") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("raycast --check: a render with one sphere moved is reported on that sphere's line, exit 1", "[e2e][check]") {
  const fs::path dir = student_folder("moved");
  write_images_of(dir, with_sphere_moved(kStudentScene), "moved");
  const RunResult run = check(dir, "moved");
  INFO(run.out << run.err);
  CHECK(run.status == 1);
  CHECK(run.out.find("yours hit nothing where sphere line 5 is hit") != std::string::npos);
  CHECK(run.out.find("on sphere line 5") != std::string::npos);
  CHECK(run.out.find("yours hit something where this program hits nothing") != std::string::npos);
  CHECK(run.out.find("sphere line 4") == std::string::npos);  // the sphere that stayed agrees
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "moved" / "check.json"));
  CHECK(json.at("agrees") == false);
  bool named = false;
  for (const nlohmann::json& shape : json.at("shapes"))
    named = named || (shape.at("line") == 5 && shape.at("command") == "sphere" && shape.at("missed_pixels") > 0);
  CHECK(named);
  const ByteImage difference = read_png((dir / "moved" / "check-depth.png").string());
  CHECK(difference.width == 40);
  CHECK(difference.height == 30);
  fs::remove_all(dir);
}

TEST_CASE("raycast --check: no images, a wrong size or a malformed PFM exit 2 naming the file", "[e2e][check]") {
  const fs::path dir = student_folder("bad");
  fs::create_directories(dir / "empty");
  const RunResult empty = check(dir, "empty");
  CHECK(empty.status == 2);
  CHECK(empty.err.find("empty: holds none of depth.pfm, depth.png, normal.pfm, normal.png") != std::string::npos);

  write_images_of(dir, kStudentScene, "mine");
  const RunResult sized = check(dir, "mine", " --size 20x15");
  CHECK(sized.status == 2);
  CHECK(sized.err.find("depth.pfm: 40x30 pixels, expected 20x15 (--size)") != std::string::npos);

  fs::create_directories(dir / "broken");
  write_text(dir / "broken" / "depth.pfm", "Pf\n40 30\n-1\nnot enough floats");
  const RunResult broken = check(dir, "broken");
  CHECK(broken.status == 2);
  CHECK(broken.err.find("broken/depth.pfm: holds 17 bytes of floats, expected 4800") != std::string::npos);

  fs::copy_file(dir / "mine" / "normal.pfm", dir / "broken" / "depth.pfm", fs::copy_options::overwrite_existing);
  const RunResult channels = check(dir, "broken");
  CHECK(channels.status == 2);
  CHECK(channels.err.find("broken/depth.pfm: a three-channel PFM (PF), expected one channel (Pf)") !=
        std::string::npos);

  write_text(dir / "broken" / "depth.pfm", "P6\n40 30\n255\n");
  const RunResult magic = check(dir, "broken");
  CHECK(magic.status == 2);
  CHECK(magic.err.find("broken/depth.pfm: starts with 'P6', not PF or Pf") != std::string::npos);
  fs::remove(dir / "broken" / "depth.pfm");
  write_text(dir / "broken" / "normal.png", "not a PNG at all");
  const RunResult png = check(dir, "broken");
  CHECK(png.status == 2);
  CHECK(png.err.find("broken/normal.png: cannot read PNG") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "broken" / "check.json"));  // bad input writes nothing
  fs::remove_all(dir);
}

TEST_CASE("raycast --check: a check.json of the student's own is kept, and --write takes the results elsewhere",
          "[e2e][check]") {
  const fs::path dir = student_folder("kept");
  write_images_of(dir, kStudentScene, "mine");
  write_text(dir / "mine" / "check.json", "my own notes\n");
  const RunResult refused = check(dir, "mine");
  INFO(refused.out << refused.err);
  CHECK(refused.status == 2);
  CHECK(refused.err.find("check.json: is not a file raycast wrote there") != std::string::npos);
  CHECK(read_text(dir / "mine" / "check.json") == "my own notes\n");
  CHECK_FALSE(fs::exists(dir / "mine" / "check-depth.png"));  // the set is whole or not there

  const RunResult elsewhere = check(dir, "mine", " --write " + quoted(dir / "results"));
  INFO(elsewhere.out << elsewhere.err);
  CHECK(elsewhere.status == 0);
  for (const char* name : {"check-depth.png", "check-normal.png", "check.json", "depth.png", "id.pfm", "render.json"})
    CHECK(fs::exists(dir / "results" / name));
  CHECK(read_text(dir / "mine" / "check.json") == "my own notes\n");
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: --depth-range auto's render.json gives the sphere's nearest t, distance - radius",
          "[e2e][depth]") {
  const fs::path dir = fresh_temp_dir("raycast_check_e2e", "auto");
  // The camera on the axis of an odd-sized image: the centre pixel's ray hits at 10 - 2 = 8.
  write_text(dir / "one.scn", "screen 21 21\ncamera 0 0 10 0.3\nsphere 0 0 0 2\n");
  const RunResult run =
      run_raycast(quoted(dir / "one.scn") + " --quiet --depth-range auto --write " + quoted(dir / "out"), dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "out" / "render.json"));
  CHECK(json.at("hit_t_min") == 8.0);
  CHECK(json.at("hit_t_max").get<double>() > 8.0);
  CHECK(json.at("depth_png_near") == 8.0);
  CHECK(json.at("depth_png_far") == json.at("hit_t_max"));
  CHECK(json.at("depth_range_auto") == true);
  const ByteImage depth = read_png((dir / "out" / "depth.png").string());
  CHECK(int(depth.values[(10 * 21 + 10) * 3]) == 0);  // the nearest hit black

  write_text(dir / "none.scn", "screen 8 8\ncamera 0 0 10 0.3\nsphere 0 50 0 1\n");
  const RunResult none =
      run_raycast(quoted(dir / "none.scn") + " --quiet --depth-range auto --write " + quoted(dir / "none"), dir);
  REQUIRE(none.status == 0);
  const nlohmann::json empty = nlohmann::json::parse(read_text(dir / "none" / "render.json"));
  CHECK(empty.at("hit_t_min").is_null());
  CHECK(empty.at("hit_t_max").is_null());
  CHECK(empty.at("depth_png_near") == 5.0);
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: id.pfm is the same with every accelerator, -1 where nothing is hit", "[e2e][id][accel]") {
  const fs::path dir = student_folder("id");
  write_text(dir / "student.scn", kStudentScene);
  std::string reference;
  for (const char* accel : {"linear", "kdbvh", "bvh", "embree"}) {
    INFO(accel);
    const RunResult run =
        run_raycast(quoted(dir / "student.scn") + " --quiet --accel " + accel + " --write " + quoted(dir / accel), dir);
    if (run.status == 2 && run.err.find("not built in") != std::string::npos) continue;
    REQUIRE(run.status == 0);
    const std::string bytes = bytes_of(dir / accel / "id.pfm");
    if (reference.empty()) reference = bytes;
    CHECK(bytes == reference);
  }
  const FloatImage id = read_pfm((dir / "linear" / "id.pfm").string());
  REQUIRE(id.channels == 1);
  CHECK(id.values[std::size_t(29) * 40 + 0] == -1.0f);  // the top-left corner, above the box: a miss
  CHECK(id.values[std::size_t(0) * 40 + 20] == 2.0f);   // the bottom row's middle: the box, the third shape
  fs::remove_all(dir);
}
