// End to end: the real raycast binary on real scene files, checked against analytic images, and both
// binaries' answers to bad command lines.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include "core/image_io.h"
#include "core/math.h"
#include "render/colour_map.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) { return fresh_temp_dir("raycast_e2e", name); }

}  // namespace

TEST_CASE("raycast --write: the depth of a one-sphere scene is the analytic distance at every pixel", "[e2e]") {
  const fs::path dir = fresh_dir("sphere");
  write_text(dir / "sphere.scn",
             "screen 64 48\n"
             "camera 0.3 -0.2 0 0.4 q 1 0 0 0\n"
             "brdf 0.8 0.4 0.2 0 0 0 1\n"
             "sphere 0 0 -7 1.5\n");
  const RunResult run =
      run_raycast("'" + (dir / "sphere.scn").string() + "' --write '" + (dir / "out").string() + "' --threads 2", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);

  const FloatImage depth = read_pfm((dir / "out" / "depth.pfm").string());
  REQUIRE((depth.width == 64 && depth.height == 48 && depth.channels == 1));
  const ByteImage diffuse = read_png((dir / "out" / "diffuse.png").string());
  const Vec3 eye(0.3, -0.2, 0), centre(0, 0, -7);
  const double radius = 1.5, ry = 0.4, rx = ry * 64 / 48;
  int hits = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      // The course's ray through the pixel centre, then |o + t d - c| = r solved for the near t.
      const double dx = 2 * (x + 0.5) / 64 - 1, dy = 2 * (y + 0.5) / 48 - 1;
      const Vec3 d = Vec3(dx * rx, dy * ry, -1).normalized();
      const Vec3 oc = eye - centre;
      const double b = d.dot(oc), disc = b * b - (oc.squaredNorm() - radius * radius);
      if (std::abs(disc) < 1e-6) continue;  // grazing pixels could round either way
      const float t = depth.values[std::size_t(y) * 64 + x];
      const std::uint8_t* png = &diffuse.values[(std::size_t(47 - y) * 64 + x) * 3];  // PNG is top row first
      if (disc < 0) {
        CHECK(t == 0.0f);
        CHECK(png[0] + png[1] + png[2] == 0);
      } else {
        CHECK(std::abs(t - (-b - std::sqrt(disc))) < 1e-4);
        CHECK((png[0] == 204 && png[1] == 102 && png[2] == 51));  // KD * 255, rounded
        ++hits;
      }
    }
  }
  REQUIRE(hits > 200);
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: the PNGs are the 8-bit mappings of the PFMs", "[e2e]") {
  const fs::path dir = fresh_dir("mapping");
  const fs::path out = dir / "out";
  const RunResult run = run_raycast("--size 80x60 --quiet --write '" + out.string() + "'", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const FloatImage depth = read_pfm((out / "depth.pfm").string());
  const FloatImage normal = read_pfm((out / "normal.pfm").string());
  const ByteImage depth_png = read_png((out / "depth.png").string());
  const ByteImage normal_png = read_png((out / "normal.png").string());
  REQUIRE((depth.width == 80 && depth.height == 60 && depth_png.width == 80 && depth_png.height == 60));
  int hits = 0;
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      const std::size_t i = std::size_t(y) * 80 + x, p = (std::size_t(59 - y) * 80 + x) * 3;
      const float t = depth.values[i];
      if (t == 0.0f) continue;
      ++hits;
      const double grey = std::clamp((t - 5.0) / 4.0, 0.0, 1.0) * 255;
      CHECK(std::abs(depth_png.values[p] - grey) <= 0.51);
      const Eigen::Vector3f n(normal.values[3 * i], normal.values[3 * i + 1], normal.values[3 * i + 2]);
      CHECK(std::abs(n.norm() - 1.0f) < 1e-4);
      for (int c = 0; c < 3; ++c) CHECK(std::abs(normal_png.values[p + c] - (n[c] + 1) / 2 * 255) <= 0.51);
    }
  }
  REQUIRE(hits > 80 * 60 / 2);
  const std::string text = read_text(out / "render.json");
  CHECK(text.back() == '\n');
  const nlohmann::json json = nlohmann::json::parse(text);
  const std::string scene = json.at("scene");
  CHECK(fs::path(scene).filename() == "testscene.scn");  // the default scene
  CHECK(json.at("width") == 80);
  CHECK(json.at("height") == 60);
  CHECK(json.at("accel") == "kdbvh");
  CHECK(json.at("threads") >= 1);
  CHECK(json.at("shapes") > 0);
  CHECK(json.at("triangles") <= json.at("shapes"));
  CHECK(json.at("build_ms") >= 0);
  const double render_ms = json.at("render_ms");
  CHECK(render_ms > 0);
  CHECK(json.at("rays_per_s").get<double>() == Approx(80 * 60 / (render_ms / 1000)));  // one ray per pixel
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: --depth-range -1e308 1e308 shows every hit mid-grey, not black", "[e2e]") {
  // FAR - NEAR = 2e308 overflows a double; the grey of any small t is 1e308 / 2e308 = 0.5, and
  // 0.5 * 255 = 127.5 rounds to 128.
  const fs::path dir = fresh_dir("wide_depth");
  write_text(dir / "sphere.scn", "screen 16 12\ncamera 0 0 0 0.4\nbrdf 1 1 1 0 0 0 1\nsphere 0 0 -7 1.5\n");
  const RunResult run = run_raycast("'" + (dir / "sphere.scn").string() +
                                        "' --depth-range -1e308 1e308 --quiet --write '" + (dir / "out").string() + "'",
                                    dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const FloatImage depth = read_pfm((dir / "out" / "depth.pfm").string());
  const ByteImage png = read_png((dir / "out" / "depth.png").string());
  int hits = 0;
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 16; ++x) {
      if (depth.values[std::size_t(y) * 16 + x] == 0.0f) continue;
      ++hits;
      CHECK(png.values[(std::size_t(11 - y) * 16 + x) * 3] == 128);
    }
  }
  CHECK(hits > 0);
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: linear and kdbvh, one thread or three, give identical images", "[e2e][accel]") {
  const fs::path dir = fresh_dir("agree");
  const std::vector<std::string> runs = {"--accel kdbvh --threads 1", "--accel kdbvh --threads 3",
                                         "--accel linear --threads 2"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult run =
        run_raycast("--size 40x30 --quiet " + runs[i] + " --write '" + (dir / std::to_string(i)).string() + "'", dir);
    INFO(runs[i] << ": " << run.err);
    REQUIRE(run.status == 0);
  }
  for (const char* name : {"diffuse.pfm", "depth.pfm", "normal.pfm"}) {
    const FloatImage reference = read_pfm((dir / "0" / name).string());
    for (std::size_t i = 1; i < runs.size(); ++i) {
      INFO(name << " of '" << runs[i] << "'");
      CHECK(read_pfm((dir / std::to_string(i) / name).string()).values == reference.values);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: a broken scene exits 2, names the line, and writes nothing", "[e2e][errors]") {
  const fs::path dir = fresh_dir("broken");
  write_text(dir / "broken.scn", "screen 64 48\ncamera 0 0 0 0.4 q 1 0 0 0\nsphere 0 0 -7 abc\n");
  fs::create_directories(dir / "out");
  write_text(dir / "out" / "keep.txt", "an earlier file");
  const RunResult run =
      run_raycast("'" + (dir / "broken.scn").string() + "' --write '" + (dir / "out").string() + "'", dir);
  CHECK(run.status == 2);
  CHECK(run.err.find("broken.scn:3:") != std::string::npos);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir / "out")) left.push_back(entry.path().filename().string());
  CHECK(left == std::vector<std::string>{"keep.txt"});
  CHECK(read_text(dir / "out" / "keep.txt") == "an earlier file");

  const RunResult missing =
      run_raycast("'" + (dir / "nothing.scn").string() + "' --write '" + (dir / "new").string() + "'", dir);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("nothing.scn") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "new"));
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: a mesh file Assimp aborts on exits 2 naming the scene line, and writes nothing",
          "[e2e][errors][isolation]") {
  const fs::path dir = fresh_dir("broken_mesh");
  write_text(dir / "scene.scn",
             "screen 8 6\ncamera 0 0 5 0.5\nmesh " RAYCAST_TEST_DATA_DIR "/broken/triangulate-assert.ply 0 0 0 1\n");
  const RunResult run =
      run_raycast("'" + (dir / "scene.scn").string() + "' --write '" + (dir / "out").string() + "'", dir);
  CHECK(run.status == 2);
  CHECK(run.err.find("scene.scn:3: mesh: cannot read mesh") != std::string::npos);
  CHECK(run.err.find("the reader (Assimp) failed: it aborted") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("raycast: a camera quaternion of norm squared 0 or 1e200 exits 2 naming the line or --camera",
          "[e2e][errors]") {
  const fs::path dir = fresh_dir("bad_quaternion");
  for (const std::string q : {"q 0 0 0 0", "q 1e-200 0 0 0", "q 1e100 0 0 0"}) {
    CAPTURE(q);
    const std::string scene = (dir / "turned.scn").string();
    write_text(scene, "screen 8 6\ncamera 0 0 5 0.5 " + q + "\nbrdf 1 1 1 0 0 0 1\nsphere 0 0 0 1\n");
    const RunResult file = run_raycast("'" + scene + "' --write '" + (dir / "out").string() + "'", dir);
    CHECK(file.status == 2);  // an error without --strict
    CHECK_THAT(file.err, Catch::Contains(scene + ":2: camera: expected an orientation whose quaternion"));
    CHECK_FALSE(fs::exists(dir / "out"));
    const RunResult option =
        run_raycast("--camera '0 -6 2 0.3 " + q + "' --write '" + (dir / "out").string() + "'", dir);
    CHECK(option.status == 2);
    CHECK_THAT(option.err, Catch::StartsWith("raycast: --camera: expected an orientation whose quaternion"));
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: --threads beyond the image's rows says what it uses, and render.json records both",
          "[e2e][threads]") {
  // 80x60 pixels are 60 rows, and a thread's smallest share is a row: 60 threads of the 1000.
  const fs::path dir = fresh_dir("threads");
  write_text(dir / "sphere.scn", "screen 80 60\ncamera 0 0 0 0.4\nbrdf 1 1 1 0 0 0 1\nsphere 0 0 -7 1.5\n");
  const RunResult run = run_raycast(
      "'" + (dir / "sphere.scn").string() + "' --threads 1000 --quiet --write '" + (dir / "out").string() + "'", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.err, Catch::StartsWith("raycast: --threads 1000: using 60 threads, one per row of the image"));
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "out" / "render.json"));
  CHECK(json.at("threads") == 60);
  CHECK(json.at("threads_requested") == 1000);
  fs::remove_all(dir);
}

TEST_CASE("raycast: a mesh given as the scene exits 2 at once with one line, no warnings", "[e2e][errors]") {
  // Read as a scene, the bunny drew a warning for each of its 35,339 kinds of line first.
  const fs::path dir = fresh_dir("mesh_as_scene");
  const std::string bunny = RAYCAST_SOURCE_DIR "/scenes/bunny.ply";
  const RunResult run = run_raycast("'" + bunny + "' --write '" + (dir / "out").string() + "'", dir);
  CHECK(run.status == 2);
  CHECK(run.err == "raycast: " + bunny +
                       ": this looks like a mesh file, not a scene: its first line is 'ply', the start "
                       "of a PLY file; to draw it, name it in a scene file after a camera line, as "
                       "in: mesh \"" +
                       bunny + "\" 0 0 0 1\n");
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("raycast: past 20 warnings stderr counts the rest, and the summary line still comes last",
          "[e2e][errors][warnings]") {
  const fs::path dir = fresh_dir("many_warnings");
  std::string text = "screen 8 6\ncamera 0 0 5 0.5\nbrdf 1 1 1 0 0 0 1\nsphere 0 0 0 1\n";
  for (int i = 0; i < 30; ++i) text += "unknown" + std::to_string(i) + " 1\n";  // 30 kinds: a warning each
  write_text(dir / "many.scn", text);
  const RunResult run =
      run_raycast("'" + (dir / "many.scn").string() + "' --quiet --write '" + (dir / "out").string() + "'", dir);
  CHECK(run.status == 0);
  std::vector<std::string> lines;
  std::istringstream err(run.err);
  for (std::string line; std::getline(err, line);) lines.push_back(line);
  REQUIRE(lines.size() == 22);  // 20 warnings, the count of the other 10, the summary of all 30
  CHECK_THAT(lines[19],
             Catch::StartsWith("warning: " + (dir / "many.scn").string() + ":24: unknown command 'unknown19'"));
  CHECK(lines[20] == "warning: ... and 10 more warnings");
  CHECK(lines[21] ==
        "raycast: 30 warnings in " + (dir / "many.scn").string() + ": the picture may not be what the file means");
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: a scene file name that is not UTF-8 can be read back from render.json", "[e2e][json]") {
  const fs::path dir = fresh_dir("latin1_name");
  const std::string name = "sc\xe8ne \\ 1.scn";  // Latin-1 e grave, not UTF-8, and a backslash
  write_text(dir / name, "screen 8 6\ncamera 0 0 5 0.5\nbrdf 1 1 1 0 0 0 1\nsphere 0 0 0 1\n");
  const RunResult run =
      run_raycast("'" + (dir / name).string() + "' --quiet --write '" + (dir / "out").string() + "'", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const std::string scene = nlohmann::json::parse(read_text(dir / "out" / "render.json")).at("scene");
  CHECK(scene == (dir / "sc\\xe8ne \\\\ 1.scn").string());
  // src/app/README.md's rule backwards: "\\" is a backslash, "\xNN" the byte NN.
  std::string bytes;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (scene[i] != '\\') {
      bytes += scene[i];
    } else if (scene[++i] == '\\') {
      bytes += '\\';
    } else {
      bytes += char(std::stoi(scene.substr(i + 1, 2), nullptr, 16));
      i += 2;
    }
  }
  CHECK(bytes == (dir / name).string());
  CHECK(fs::exists(bytes));
  fs::remove_all(dir);
}

TEST_CASE("raycast --help lists every option", "[e2e][options]") {
  const fs::path dir = fresh_dir("help");
  const RunResult help = run_raycast("--help", dir);
  CHECK(help.status == 0);
  for (const char* option : {"--accel", "--size", "--threads", "--depth-range", "--write", "--time", "--fly", "--json",
                             "--headless", "--keys", "--overlay", "--inspect", "--quiet", "--help"})
    CHECK(help.out.find("  " + std::string(option)) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("raycast: bad options exit 2 with a message", "[e2e][options]") {
  const fs::path dir = fresh_dir("options");
  for (const char* bad : {"--accel octree", "--size 400", "--size 0x300", "--threads zero", "--depth-range 9 5",
                          "--frobnicate", "--time"}) {
    const RunResult run = run_raycast(std::string(bad) + " --write '" + (dir / "out").string() + "'", dir);
    INFO(bad << ": " << run.err);
    CHECK(run.status == 2);
    CHECK(run.err.find("raycast: ") == 0);
  }
  CHECK_FALSE(fs::exists(dir / "out"));
  // An empty folder name is a bad option, not an unwritable folder (exit 1).
  const RunResult empty = run_raycast("--size 8x6 --write ''", dir);
  CHECK(empty.status == 2);
  CHECK(empty.err == "raycast: --write: expected a folder, found an empty name\n");
  fs::remove_all(dir);
}

TEST_CASE("raycast: a misspelt option exits 2 and names the nearest option", "[e2e][options]") {
  const fs::path dir = fresh_dir("misspelt");
  const RunResult run = run_raycast("--acel linear --write '" + (dir / "out").string() + "'", dir);
  CHECK(run.status == 2);
  CHECK(run.err == "raycast: unknown option '--acel' (did you mean --accel? see --help)\n");
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless SCENE: the scene file is not taken as the backend", "[e2e][options][headless]") {
  const fs::path dir = fresh_dir("headless_scene");
  const RunResult run = run_raycast("--headless '" + (dir / "missing.scn").string() + "' --quiet", dir);
  CHECK(run.status == 2);  // the scene file was read (and is missing), not taken as --headless's value
  CHECK(run.err.find("missing.scn") != std::string::npos);
  const RunResult bogus = run_raycast("--headless=bogus", dir);
  CHECK(bogus.status == 2);
  CHECK(bogus.err == "raycast: --headless: expected osmesa or egl after '=', found 'bogus'\n");
  fs::remove_all(dir);
}

TEST_CASE("raycast_bench: bad options exit 2 with a message", "[e2e][options][bench]") {
  const fs::path dir = fresh_dir("bench_options");
  const RunResult misspelt = run_program(RAYCAST_BENCH_BINARY, "--max-m 10", dir);
  CHECK(misspelt.status == 2);
  CHECK(misspelt.err == "raycast_bench: unknown option '--max-m' (did you mean --max-n? see --help)\n");
  const RunResult bad_number = run_program(RAYCAST_BENCH_BINARY, "--passes many", dir);
  CHECK(bad_number.status == 2);
  CHECK(bad_number.err == "raycast_bench: --passes expects a whole number from 1 to 1000, not 'many'\n");
  const RunResult missing = run_program(RAYCAST_BENCH_BINARY, "--sweep none --json", dir);
  CHECK(missing.status == 2);
  CHECK(missing.err == "raycast_bench: --json expects FILE\n");
  const RunResult help = run_program(RAYCAST_BENCH_BINARY, "--help", dir);
  CHECK(help.status == 0);
  CHECK(help.out.find("  --max-n N ") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("raycast --time --json: one JSON object with the course table's numbers", "[e2e][timing]") {
  const fs::path dir = fresh_dir("timing");
  write_text(dir / "two.scn", "screen 32 24\ncamera 0 0 0 0.4 q 1 0 0 0\nsphere 0 0 -7 1.5\nsphere 1 0 -9 1\n");
  const RunResult run = run_raycast("'" + (dir / "two.scn").string() + "' --time 2 --json", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out.find('\n') == run.out.size() - 1);  // one object on one line, then a newline
  const nlohmann::json json = nlohmann::json::parse(run.out);
  CHECK(json.at("scene") == (dir / "two.scn").string());
  CHECK(json.at("width") == 32);
  CHECK(json.at("height") == 24);
  CHECK(json.at("threads") == 1);
  CHECK(json.at("passes") == 2);
  for (const char* key : {"linear_ms", "kdbvh_ms"}) {
    INFO(key);
    REQUIRE(json.at(key).is_array());
    REQUIRE(json.at(key).size() == 2);
    for (const nlohmann::json& ms : json.at(key)) CHECK(ms.get<double>() > 0);
  }
  const std::vector<double> linear_ms = json.at("linear_ms");
  const double linear_avg_ms = json.at("linear_avg_ms"), kdbvh_avg_ms = json.at("kdbvh_avg_ms");
  CHECK(linear_avg_ms == Approx((linear_ms[0] + linear_ms[1]) / 2));
  CHECK(json.at("kdbvh_speedup").get<double>() == Approx(linear_avg_ms / kdbvh_avg_ms));
  CHECK(json.at("kdbvh_build_ms") >= 0);
  CHECK(json.at("linear_build_ms").is_number());
  fs::remove_all(dir);
}

// The header row's "NAME ms" cells of a plain --time table: the structures it timed, in order.
std::vector<std::string> timed_names(const std::string& table) {
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("pass ", 0) != 0) continue;
    std::istringstream words(line.substr(5));
    std::vector<std::string> names;
    for (std::string name, unit; words >> name >> unit;) names.push_back(name);
    return names;
  }
  return {};
}

TEST_CASE("raycast --time 1 --accel LIST: rows for exactly the structures listed, at the scene's size",
          "[e2e][timing]") {
  const fs::path dir = fresh_dir("timing_list");
  const std::string scene = "'" RAYCAST_TEST_DATA_DIR "/tetra_scene.scn'";
#ifdef RAYCAST_HAVE_EMBREE
  const std::string list = "bvh,embree";
  const std::vector<std::string> expected = {"bvh", "embree"};
#else
  const std::string list = "bvh,linear";  // the table's order, not the list's
  const std::vector<std::string> expected = {"linear", "bvh"};
#endif
  const RunResult run = run_raycast(scene + " --time 1 --quiet --accel " + list, dir);
  INFO(run.out << run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out.rfind(RAYCAST_TEST_DATA_DIR "/tetra_scene.scn, 64x48, 1 thread\n", 0) == 0);  // its screen line
  CHECK(timed_names(run.out) == expected);
  for (const char* absent : {"kdbvh", "speedup factor"}) CHECK(run.out.find(absent) == std::string::npos);

  const RunResult sized = run_raycast(scene + " --time 1 --quiet --accel kdbvh --size 20x10 --json", dir);
  REQUIRE(sized.status == 0);
  const nlohmann::json json = nlohmann::json::parse(sized.out);
  CHECK(json.at("width") == 20);
  CHECK(json.at("kdbvh_ms").size() == 1);
  CHECK_FALSE(json.contains("linear_ms"));
  CHECK_FALSE(json.contains("bvh_ms"));

  for (const char* bad : {"--accel bvh,kdbvh --write out", "--time 1 --accel bvh,bvh", "--time 1 --accel bvh,oct",
                          "--markdown", "--time 1 --markdown --json"}) {
    const RunResult refused = run_raycast(scene + " " + bad, dir);
    INFO(bad << ": " << refused.err);
    CHECK(refused.status == 2);
    CHECK(refused.err.rfind("raycast: ", 0) == 0);
    CHECK(refused.out.empty());
  }
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("raycast --time --markdown: a GitHub table, its header, separator and rows of one width",
          "[e2e][timing][markdown]") {
  const fs::path dir = fresh_dir("timing_markdown");
  const RunResult run =
      run_raycast("'" RAYCAST_TEST_DATA_DIR "/tetra_scene.scn' --time 2 --quiet --markdown --accel linear,kdbvh", dir);
  INFO(run.out << run.err);
  REQUIRE(run.status == 0);
  std::istringstream lines(run.out);
  std::vector<std::string> table;  // the lines that start with '|', which must be one block
  std::string previous = "(start)";
  for (std::string line; std::getline(lines, line); previous = line) {
    if (line.empty() || line[0] != '|') continue;
    if (table.empty()) CHECK(previous.empty());  // GitHub needs a blank line before a table
    table.push_back(line);
  }
  REQUIRE(table.size() >= 3);
  CHECK(table[0] == "| pass | linear ms | kdbvh ms |");
  CHECK(table[1] == "|---|---:|---:|");
  for (const std::string& row : table) {
    INFO(row);
    CHECK(std::count(row.begin(), row.end(), '|') == 4);  // three cells each
    CHECK(row.back() == '|');
  }
  CHECK(table[2].rfind("| 1 | ", 0) == 0);
  CHECK(table[3].rfind("| 2 | ", 0) == 0);
  CHECK(run.out.find("\n- kdbvh speedup factor ") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("raycast --fly N --json: N frames on the orbit, their times and the median frame rate", "[e2e][fly]") {
  const fs::path dir = fresh_dir("fly");
  write_text(dir / "two.scn", "screen 32 24\ncamera 0 -8 1 0.4 x 90\nsphere 0 0 0 1.5\nsphere 1 0 1 1\n");
  const RunResult run = run_raycast("'" + (dir / "two.scn").string() + "' --fly 6 --json --accel bvh --threads 2", dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const nlohmann::json fly = nlohmann::json::parse(run.out);
  CHECK(fly.at("accel") == "bvh");
  CHECK(fly.at("frames") == 6);
  CHECK(fly.at("threads") == 2);
  CHECK(fly.at("width") == 32);
  const std::vector<double> frame_ms = fly.at("frame_ms").get<std::vector<double>>();
  REQUIRE(frame_ms.size() == 6);
  for (double ms : frame_ms) CHECK(ms > 0);
  std::vector<double> sorted = frame_ms;
  std::sort(sorted.begin(), sorted.end());
  CHECK(fly.at("median_ms").get<double>() == Approx((sorted[2] + sorted[3]) / 2));
  CHECK(fly.at("p95_ms").get<double>() == sorted[5]);
  CHECK(fly.at("median_fps").get<double>() == Approx(1000.0 / fly.at("median_ms").get<double>()));
  fs::remove_all(dir);
}

TEST_CASE("raycast: a scene's warnings end in one summary line, also with --quiet, and --strict makes them errors",
          "[e2e][errors][strict]") {
  const fs::path dir = fresh_dir("strict");
  const std::string scene = (dir / "odd.scn").string();
  write_text(scene, "screen 16 12\ncamera 0 0 5 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nfrobnicate 1 2\nsphere 0 0 0 1\n");
  const RunResult tolerant = run_raycast("'" + scene + "' --quiet --write '" + (dir / "out").string() + "'", dir);
  CHECK(tolerant.status == 0);
  CHECK_THAT(tolerant.err, Catch::Contains("warning: " + scene + ":4: unknown command 'frobnicate' skipped"));
  CHECK_THAT(tolerant.err,
             Catch::EndsWith("raycast: 1 warning in " + scene + ": the picture may not be what the file means\n"));
  CHECK(fs::exists(dir / "out" / "render.json"));

  const RunResult strict = run_raycast("'" + scene + "' --strict --write '" + (dir / "strict_out").string() + "'", dir);
  CHECK(strict.status == 2);
  CHECK_THAT(strict.err, Catch::Contains("raycast: error (--strict): " + scene + ":4: unknown command"));
  CHECK_FALSE(fs::exists(dir / "strict_out"));

  write_text(scene, "screen 16 12\ncamera 0 0 5 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\n");  // clean
  const RunResult clean = run_raycast("'" + scene + "' --strict --quiet --write '" + (dir / "out").string() + "'", dir);
  CHECK(clean.status == 0);
  CHECK(clean.err.empty());
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: cost.pfm holds each pixel's box tests, shape tests and ns, cost.png their colour",
          "[e2e][cost]") {
  const fs::path dir = fresh_dir("cost");
  // Two spheres: the linear list tests both on every ray; KdBVH has a root box around them, and
  // the top row's rays pass far above it.
  write_text(dir / "two.scn",
             "screen 40 30\n"
             "camera 0 0 10 0.5\n"
             "brdf 0.8 0.4 0.2 0 0 0 1\n"
             "sphere -1 0 0 0.8\n"
             "sphere 1 0 0 0.8\n");
  const std::string scene = "'" + (dir / "two.scn").string() + "'";
  for (const char* accel : {"linear", "kdbvh"}) {
    INFO(accel);
    const fs::path out = dir / accel;
    const RunResult run = run_raycast(scene + " --accel " + accel + " --quiet --write '" + out.string() + "'", dir);
    INFO(run.err);
    REQUIRE(run.status == 0);
    const FloatImage cost = read_pfm((out / "cost.pfm").string());
    REQUIRE((cost.width == 40 && cost.height == 30 && cost.channels == 3));
    const nlohmann::json json = nlohmann::json::parse(read_text(out / "render.json"));
    double box_sum = 0, shape_sum = 0;
    for (std::size_t i = 0; i < cost.values.size(); i += 3) {
      box_sum += cost.values[i];
      shape_sum += cost.values[i + 1];
      REQUIRE(cost.values[i + 2] > 0);  // every ray took some time
    }
    CHECK(json.at("box_tests_per_ray").get<double>() == Approx(box_sum / (40 * 30)));
    CHECK(json.at("shape_tests_per_ray").get<double>() == Approx(shape_sum / (40 * 30)));
    CHECK(json.at("ns_per_ray").get<double>() > 0);
    const std::size_t top_left = std::size_t(29) * 40 * 3;  // PFM rows go bottom to top
    if (std::string(accel) == "linear") {
      CHECK(box_sum == 0);
      CHECK(shape_sum == 2 * 40 * 30);
      CHECK(json.at("shape_tests_per_ray_max") == 2);
    } else {
      CHECK(cost.values[top_left] == 1);      // the root's box, missed
      CHECK(cost.values[top_left + 1] == 0);  // and no shape
    }
    // cost.png colours the tests by the shared log scale: 2 tests is log(2) / log(1e5) of it.
    const ByteImage png = read_png((out / "cost.png").string());
    const Rgb8 expected = turbo(std::log(cost.values[top_left] + cost.values[top_left + 1]) / std::log(1e5));
    CHECK((png.values[0] == expected[0] && png.values[1] == expected[1] && png.values[2] == expected[2]));
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --write: the summary line and render.json give the cost pass's time beside the render's",
          "[e2e][cost]") {
  const fs::path dir = fresh_dir("cost_pass_time");
  write_text(dir / "two.scn", "screen 160 120\ncamera 0 0 0 0.4 q 1 0 0 0\nsphere 0 0 -7 1.5\nsphere 1 0 -9 1\n");
  const auto started = std::chrono::steady_clock::now();
  const RunResult run = run_raycast(
      "'" + (dir / "two.scn").string() + "' --accel linear --threads 1 --write '" + (dir / "out").string() + "'", dir);
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  INFO(run.out << run.err);
  REQUIRE(run.status == 0);
  const nlohmann::json render = nlohmann::json::parse(read_text(dir / "out" / "render.json"));
  const double render_ms = render.at("render_ms"), cost_pass_ms = render.at("cost_pass_ms");
  CHECK(cost_pass_ms > 0);
  // Both passes ran inside the process, one after the other: together no longer than its life.
  CHECK(render.at("build_ms").get<double>() + render_ms + cost_pass_ms < wall_ms);
  const std::size_t at = run.out.find(", cost pass ");
  REQUIRE(at != std::string::npos);
  double printed_ms = -1;
  REQUIRE(std::sscanf(run.out.c_str() + at, ", cost pass %lf ms ->", &printed_ms) == 1);
  CHECK(printed_ms == Approx(cost_pass_ms).margin(0.051));  // printed to a tenth of a millisecond
  fs::remove_all(dir);
}
