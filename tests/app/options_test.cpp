// raycast's command line: what each option sets, where the scene file may stand, and the exact
// message of every kind of mistake. The expectations are written out by hand, not captured.
#include <catch2/catch.hpp>

#include <sstream>

#include "app/options.h"
#include "fake_argv.h"

using namespace raycast;

namespace {

const std::string kDefaultScene = "/scenes/default.scn";

Options parse(const std::vector<std::string>& words) {
  FakeArgv command_line("raycast", words);
  return parse_options(command_line.argc(), command_line.argv(), kDefaultScene);
}

// The UsageError's message, or "(accepted)" when the words parse.
std::string usage_error(const std::vector<std::string>& words) {
  try {
    parse(words);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("Options: no arguments give the default scene and every default", "[options]") {
  const Options options = parse({});
  CHECK(options.scene_path == kDefaultScene);
  CHECK(options.accel == AccelKind::kKdBvh);
  CHECK_FALSE(options.width);
  CHECK_FALSE(options.height);
  CHECK(options.threads == 0);
  CHECK(options.depth_range.near_t == 5.0);
  CHECK(options.depth_range.far_t == 9.0);
  CHECK_FALSE(options.quiet);
  CHECK_FALSE(options.strict);
  CHECK_FALSE(options.help);
  CHECK_FALSE(options.write_dir);
  CHECK_FALSE(options.time_passes);
  CHECK_FALSE(options.json);
  CHECK_FALSE(options.headless);
  CHECK(options.keys.empty());
  CHECK_FALSE(options.overlay);
}

TEST_CASE("Options: every option sets its own field", "[options]") {
  const Options options =
      parse({"--accel", "linear",    "--size",  "640x480",  "--threads", "3",      "--depth-range",  "1.5",
             "20",      "--write",   "out/dir", "--time",   "4",         "--json", "--headless=egl", "--keys",
             "2b",      "--overlay", "--quiet", "--strict", "--help"});
  CHECK(options.scene_path == kDefaultScene);
  CHECK(options.accel == AccelKind::kLinear);
  CHECK(options.width == 640);
  CHECK(options.height == 480);
  CHECK(options.threads == 3);
  CHECK(options.depth_range.near_t == 1.5);
  CHECK(options.depth_range.far_t == 20.0);
  CHECK(options.write_dir == std::string("out/dir"));
  CHECK(options.time_passes == 4);
  CHECK(options.json);
  CHECK(options.headless == std::string("egl"));
  CHECK(options.keys == "2b");
  CHECK(options.overlay);
  CHECK(options.quiet);
  CHECK(options.strict);
  CHECK(options.help);
  CHECK(parse({"--accel", "kdbvh"}).accel == AccelKind::kKdBvh);
  CHECK(parse({"--accel", "bvh"}).accel == AccelKind::kBvh);
#ifdef RAYCAST_HAVE_EMBREE
  CHECK(parse({"--accel", "embree"}).accel == AccelKind::kEmbree);
#endif
}

TEST_CASE("Options: the scene file is the one word that is no option, wherever it stands", "[options]") {
  CHECK(parse({"my.scn"}).scene_path == "my.scn");
  CHECK(parse({"my.scn", "--quiet"}).scene_path == "my.scn");
  CHECK(parse({"--threads", "2", "my.scn", "--quiet"}).scene_path == "my.scn");
  CHECK(parse({"--quiet", "--size", "4x3", "my.scn"}).scene_path == "my.scn");
  CHECK(parse({"-odd.scn"}).scene_path == "-odd.scn");          // one dash: a file name, as before CLI11
  CHECK(parse({"--", "--odd.scn"}).scene_path == "--odd.scn");  // after "--", no word is an option
  CHECK(parse({"--quiet", "--", "--odd.scn"}).quiet);
  CHECK(usage_error({"a.scn", "--", "--quiet"}) == "expected one scene file, found a second: '--quiet'");
}

TEST_CASE("Options: --headless takes a backend only after '=' and never eats the scene file", "[options][headless]") {
  const Options bare = parse({"--headless", "my.scn"});
  CHECK(bare.headless == std::string());
  CHECK(bare.scene_path == "my.scn");
  const Options after = parse({"my.scn", "--headless"});
  CHECK(after.headless == std::string());
  CHECK(after.scene_path == "my.scn");
  CHECK(parse({"--headless=osmesa", "my.scn"}).headless == std::string("osmesa"));
  CHECK(parse({"--headless=egl"}).headless == std::string("egl"));
  CHECK(parse({"--headless=egl"}).scene_path == kDefaultScene);
  CHECK(usage_error({"--headless=bogus"}) == "--headless: expected osmesa or egl after '=', found 'bogus'");
  CHECK(usage_error({"--headless=OSMesa"}) == "--headless: expected osmesa or egl after '=', found 'OSMesa'");
}

TEST_CASE("Options: --camera reads a scene file's camera values, and a bad one names what it expected",
          "[options][camera]") {
  const Options options = parse({"--camera", "camera 1 2 3 0.25 q 0.5 0.5 0.5 0.5"});
  REQUIRE(options.camera);
  CHECK(options.camera->eye == Vec3(1, 2, 3));
  CHECK(options.camera->ry == 0.25);
  CHECK(options.camera->orientation.coeffs() == Eigen::Vector4d(0.5, 0.5, 0.5, 0.5));  // as written
  CHECK_FALSE(parse({}).camera);
  CHECK(usage_error({"--camera", "1 2"}) ==
        "--camera: expected at least 4 numbers (eye x y z, ry), found 2: eye z, ry missing (expected \"X Y Z RY "
        "ORIENT...\", as a scene file's camera line)");
  CHECK(usage_error({"--camera"}) == "--camera: expected \"X Y Z RY ORIENT...\" after it");
}

TEST_CASE("Options: an option takes its arguments even when they start with a dash", "[options]") {
  const Options negative = parse({"--depth-range", "-2", "-0.5"});
  CHECK(negative.depth_range.near_t == -2.0);
  CHECK(negative.depth_range.far_t == -0.5);
  CHECK(parse({"--write", "--odd-dir"}).write_dir == std::string("--odd-dir"));
  CHECK(parse({"--keys", "-x", "--headless"}).keys == "-x");
  CHECK(parse({"--camera", "-1 -2 3 0.5"}).camera->eye == Vec3(-1, -2, 3));
  CHECK(usage_error({"--time", "--json"}) == "--time: expected a whole number from 1 to 1000, found '--json'");
}

TEST_CASE("Options: NAME=VALUE is the same as NAME VALUE, and the last of a repeated option wins", "[options]") {
  const Options equals = parse({"--size=64x48", "--accel=linear", "--threads=2"});
  CHECK(equals.width == 64);
  CHECK(equals.height == 48);
  CHECK(equals.accel == AccelKind::kLinear);
  CHECK(equals.threads == 2);
  const Options repeated = parse({"--size", "10x10", "--threads", "2", "--size", "30x20", "--quiet", "--quiet"});
  CHECK(repeated.width == 30);
  CHECK(repeated.height == 20);
  CHECK(repeated.quiet);
  CHECK(parse({"--headless=egl", "--headless"}).headless == std::string());
}

TEST_CASE("Options: numbers are read whole, with the same digits in every locale", "[options]") {
  CHECK(parse({"--threads", "+4"}).threads == 4);  // strtol took a '+', and so do we
  CHECK(parse({"--depth-range", "1e-1", "2.5E1"}).depth_range.far_t == 25.0);
  CHECK(parse({"--threads", "1024"}).threads == 1024);
  CHECK(parse({"--size", "16384x1"}).width == 16384);
}

TEST_CASE("Options: a bad number names the option, the range and the word", "[options][errors]") {
  CHECK(usage_error({"--threads", "zero"}) == "--threads: expected a whole number from 1 to 1024, found 'zero'");
  CHECK(usage_error({"--threads", "2.5"}) == "--threads: expected a whole number from 1 to 1024, found '2.5'");
  CHECK(usage_error({"--threads", "4k"}) == "--threads: expected a whole number from 1 to 1024, found '4k'");
  CHECK(usage_error({"--threads", ""}) == "--threads: expected a whole number from 1 to 1024, found ''");
  CHECK(usage_error({"--time", "x"}) == "--time: expected a whole number from 1 to 1000, found 'x'");
  CHECK(usage_error({"--depth-range", "near", "9"}) == "--depth-range: expected a number, found 'near'");
  CHECK(usage_error({"--depth-range", "5", "9,5"}) == "--depth-range: expected a number, found '9,5'");
  CHECK(usage_error({"--depth-range", "5", "inf"}) == "--depth-range: expected a number, found 'inf'");
#ifdef RAYCAST_HAVE_EMBREE
  CHECK(usage_error({"--accel", "octree"}) == "--accel: expected one of linear, kdbvh, bvh, embree, found 'octree'");
#else
  CHECK(usage_error({"--accel", "octree"}) == "--accel: expected one of linear, kdbvh, bvh, found 'octree'");
  CHECK(usage_error({"--accel", "embree"}) ==
        "--accel: embree is not built in (its library was not found when raycast was configured; scripts/setup "
        "installs it)");
#endif
}

TEST_CASE("Options: a number out of range names the range", "[options][errors]") {
  CHECK(usage_error({"--threads", "0"}) == "--threads: expected a whole number from 1 to 1024, found '0'");
  CHECK(usage_error({"--threads", "1025"}) == "--threads: expected a whole number from 1 to 1024, found '1025'");
  CHECK(usage_error({"--threads", "-1"}) == "--threads: expected a whole number from 1 to 1024, found '-1'");
  CHECK(usage_error({"--time", "1001"}) == "--time: expected a whole number from 1 to 1000, found '1001'");
  CHECK(usage_error({"--time", "99999999999999999999"}) ==
        "--time: expected a whole number from 1 to 1000, found '99999999999999999999'");
  CHECK(usage_error({"--size", "16385x10"}) == "--size: expected a whole number from 1 to 16384, found '16385'");
  CHECK(usage_error({"--size", "0x300"}) == "--size: expected a whole number from 1 to 16384, found '0'");
}

TEST_CASE("Options: a malformed WxH says what a size looks like", "[options][errors]") {
  CHECK(usage_error({"--size", "400"}) == "--size: expected WxH (e.g. 400x300), found '400'");
  CHECK(usage_error({"--size", "400X300"}) == "--size: expected WxH (e.g. 400x300), found '400X300'");
  CHECK(usage_error({"--size", "400x"}) == "--size: expected a whole number from 1 to 16384, found ''");
  CHECK(usage_error({"--size", "x300"}) == "--size: expected a whole number from 1 to 16384, found ''");
  CHECK(usage_error({"--size", "400x300x2"}) == "--size: expected a whole number from 1 to 16384, found '300x2'");
}

TEST_CASE("Options: an option at the end without its arguments says what it expects", "[options][errors]") {
  CHECK(usage_error({"--size"}) == "--size: expected WxH after it");
#ifdef RAYCAST_HAVE_EMBREE
  CHECK(usage_error({"--accel"}) == "--accel: expected linear|kdbvh|bvh|embree after it");
#else
  CHECK(usage_error({"--accel"}) == "--accel: expected linear|kdbvh|bvh after it");
#endif
  CHECK(usage_error({"--threads"}) == "--threads: expected N after it");
  CHECK(usage_error({"--depth-range", "5"}) == "--depth-range: expected NEAR FAR|auto after it");
  CHECK(usage_error({"--write"}) == "--write: expected DIR after it");
  CHECK(usage_error({"--quiet", "--time"}) == "--time: expected P after it");
  CHECK(usage_error({"--keys"}) == "--keys: expected SEQUENCE after it");
}

TEST_CASE("Options: a misspelt option is answered with the nearest one", "[options][errors]") {
  CHECK(usage_error({"--acel", "kdbvh"}) == "unknown option '--acel' (did you mean --accel? see --help)");
  CHECK(usage_error({"--treads", "2"}) == "unknown option '--treads' (did you mean --threads? see --help)");
  CHECK(usage_error({"--qiuet"}) == "unknown option '--qiuet' (did you mean --quiet? see --help)");
  CHECK(usage_error({"--depthrange", "5", "9"}) ==
        "unknown option '--depthrange' (did you mean --depth-range? see --help)");
  CHECK(usage_error({"--sise=4x3"}) == "unknown option '--sise=4x3' (did you mean --size? see --help)");
  CHECK(usage_error({"--quiet=yes"}) == "unknown option '--quiet=yes' (did you mean --quiet? see --help)");
}

TEST_CASE("Options: an option far from every known one only points at --help", "[options][errors]") {
  CHECK(usage_error({"--frobnicate"}) == "unknown option '--frobnicate' (see --help)");
  CHECK(usage_error({"--x"}) == "unknown option '--x' (see --help)");
  CHECK(usage_error({"my.scn", "--verbose"}) == "unknown option '--verbose' (see --help)");
}

TEST_CASE("Options: of several mistakes, the first on the command line is reported", "[options][errors]") {
  CHECK(usage_error({"--frobnicate", "--size", "400"}) == "unknown option '--frobnicate' (see --help)");
  CHECK(usage_error({"--size", "400", "--frobnicate"}) == "--size: expected WxH (e.g. 400x300), found '400'");
  CHECK(usage_error({"--threads", "0", "--size", "400"}) ==
        "--threads: expected a whole number from 1 to 1024, found '0'");
  CHECK(usage_error({"--size", "400", "--threads", "0"}) == "--size: expected WxH (e.g. 400x300), found '400'");
  CHECK(usage_error({"a.scn", "b.scn", "--time", "0"}) == "expected one scene file, found a second: 'b.scn'");
  CHECK(usage_error({"--acel", "--time"}) == "unknown option '--acel' (did you mean --accel? see --help)");
  CHECK(usage_error({"--json", "--time", "x"}) == "--time: expected a whole number from 1 to 1000, found 'x'");
}

TEST_CASE("Options: a second scene file is an error that names it", "[options][errors]") {
  CHECK(usage_error({"a.scn", "b.scn"}) == "expected one scene file, found a second: 'b.scn'");
  CHECK(usage_error({"a.scn", "--quiet", "b.scn"}) == "expected one scene file, found a second: 'b.scn'");
  CHECK(usage_error({"--headless", "a.scn", "b.scn"}) == "expected one scene file, found a second: 'b.scn'");
}

TEST_CASE("Options: options that only go with another say which", "[options][errors]") {
  CHECK(usage_error({"--json"}) == "--json: only goes with --time P or --fly N");
  CHECK(usage_error({"--json", "--write", "out"}) == "--json: only goes with --time P or --fly N");
  CHECK(usage_error({"--keys", "2b"}) == "--keys: only goes with --headless");
  CHECK(usage_error({"--overlay"}) == "--overlay: only goes with --headless");
  CHECK(usage_error({"--time", "2", "--json"}) == "(accepted)");
  CHECK(usage_error({"--markdown"}) == "--markdown: only goes with --time P");
  CHECK(usage_error({"--markdown", "--fly", "3"}) == "--markdown: only goes with --time P");
  CHECK(usage_error({"--markdown", "--time", "2", "--json"}) == "--markdown: does not go with --json (choose one)");
  CHECK(usage_error({"--time", "2", "--markdown"}) == "(accepted)");
  CHECK(usage_error({"--keys", "2b", "--overlay", "--headless"}) == "(accepted)");
}

TEST_CASE("Options: --depth-range needs NEAR below FAR", "[options][errors]") {
  CHECK(usage_error({"--depth-range", "9", "5"}) == "--depth-range: expected NEAR < FAR, found 9 5");
  CHECK(usage_error({"--depth-range", "5", "5"}) == "--depth-range: expected NEAR < FAR, found 5 5");
}

TEST_CASE("Options: --size overrides the scene's screen, which is the size otherwise", "[options]") {
  Scene scene;
  scene.width = 320;
  scene.height = 200;
  const ImageSize from_scene = image_size(parse({}), scene);
  CHECK((from_scene.width == 320 && from_scene.height == 200));
  const ImageSize from_option = image_size(parse({"--size", "64x48"}), scene);
  CHECK((from_option.width == 64 && from_option.height == 48));
}

TEST_CASE("Options: usage_text lists every option of the table, one per line", "[options][help]") {
  const std::string text = usage_text("raycast", kDefaultScene);
  CHECK(text.rfind("usage: raycast [SCENE] [options]\n", 0) == 0);
  CHECK(text.find("(default " + kDefaultScene + ")") != std::string::npos);
  CHECK(text.find("  --size WxH              image size in pixels, overriding the scene's screen\n") !=
        std::string::npos);
  const std::vector<std::string> expected = {
#ifdef RAYCAST_HAVE_EMBREE
      "--accel linear|kdbvh|bvh|embree",
#else
      "--accel linear|kdbvh|bvh",
#endif
      "--size WxH",
      "--threads N",
      "--depth-range NEAR FAR|auto",
      "--camera \"X Y Z RY ORIENT...\"",
      "--scale N",
      "--no-watch",
      "--write DIR",
      "--check DIR",
      "--time P",
      "--fly N",
      "--json",
      "--markdown",
      "--headless[=osmesa|egl]",
      "--keys SEQUENCE",
      "--overlay",
      "--inspect X,Y",
      "--quiet",
      "--strict",
      "--help"};
  std::vector<std::string> listed;  // each option line's option and arguments, in order
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  --", 0) != 0) continue;
    const std::size_t gap = line.find("  ", 2);
    REQUIRE(gap != std::string::npos);
    listed.push_back(line.substr(2, gap - 2));
  }
  CHECK(listed == expected);
  // And every option listed is one that parses (the arguments here are examples).
  CHECK(usage_error({"--accel",  "linear", "--size",     "1x1",       "--threads", "1",         "--depth-range",
                     "0",        "1",      "--camera",   "0 0 1 0.5", "--write",   "d",         "--time",
                     "1",        "--json", "--headless", "--keys",    "k",         "--overlay", "--quiet",
                     "--strict", "--help"}) == "(accepted)");
  CHECK(usage_error({"--inspect", "0,0", "--write", "d"}) == "(accepted)");  // not with --time, above
}

TEST_CASE("Options: --scale takes a whole factor from 1 to 16, --no-watch turns the watch off", "[options][window]") {
  CHECK_FALSE(parse({}).scale);
  CHECK(parse({}).watch);
  CHECK(parse({"--scale", "3"}).scale == 3);
  CHECK_FALSE(parse({"--no-watch"}).watch);
  CHECK(usage_error({"--scale", "0"}) == "--scale: expected a whole number from 1 to 16, found '0'");
  CHECK(usage_error({"--scale", "2.5"}) == "--scale: expected a whole number from 1 to 16, found '2.5'");
}

TEST_CASE("Options: --depth-range auto takes one word, and NEAR FAR still two", "[options][depth]") {
  const Options automatic = parse({"--depth-range", "auto", "my.scn"});
  CHECK(automatic.depth_range.automatic);
  CHECK(automatic.scene_path == "my.scn");  // not taken as a second word of the range
  CHECK(parse({"--depth-range=auto"}).depth_range.automatic);
  CHECK_FALSE(parse({}).depth_range.automatic);  // the course's 5 9 stays the default
  const Options fixed = parse({"--depth-range", "auto", "--depth-range", "2", "3"});
  CHECK_FALSE(fixed.depth_range.automatic);  // the last one given counts
  CHECK(fixed.depth_range.near_t == 2.0);
  CHECK(fixed.depth_range.far_t == 3.0);
  // "auto" as another option's value, or after "--", is left alone.
  CHECK(parse({"--keys", "--depth-range", "--headless", "auto"}).scene_path == "auto");
  CHECK(parse({"--", "--depth-range=auto"}).scene_path == "--depth-range=auto");
  CHECK(usage_error({"--depth-range", "far", "9"}) == "--depth-range: expected a number, found 'far'");
}

TEST_CASE("Options: --check takes a folder, and says so when it is empty", "[options][check]") {
  CHECK(parse({"--check", "mine"}).check_dir == std::string("mine"));
  CHECK_FALSE(parse({}).check_dir);
  CHECK(usage_error({"--check", ""}) == "--check: expected a folder, found an empty name");
  CHECK(usage_error({"--check"}) == "--check: expected DIR after it");
}

TEST_CASE("Options: --accel takes a list with --time, each name once, in the order typed", "[options][accel]") {
  const Options both = parse({"--time", "1", "--accel", "bvh,kdbvh"});
  CHECK(both.accel_list == std::vector<AccelKind>{AccelKind::kBvh, AccelKind::kKdBvh});
  CHECK(parse({"--time", "1"}).accel_list.empty());  // every structure, the course's table
  const Options one = parse({"--accel", "bvh"});
  CHECK(one.accel == AccelKind::kBvh);  // one name: the window's, --write's, ... structure
  CHECK(one.accel_list == std::vector<AccelKind>{AccelKind::kBvh});
  CHECK(parse({"--accel=linear,bvh", "--time", "3"}).accel_list ==
        std::vector<AccelKind>{AccelKind::kLinear, AccelKind::kBvh});
}

TEST_CASE("Options: a list of structures anywhere but --time, a repeated or unknown name, an empty one: errors",
          "[options][accel][errors]") {
  const std::string only_time = " only goes with --time P; the window, --write, --headless and --fly take one";
  CHECK(usage_error({"--accel", "bvh,kdbvh"}) == "--accel: a list of structures (bvh,kdbvh)" + only_time);
  CHECK(usage_error({"--accel", "bvh,kdbvh", "--write", "out"}) ==
        "--accel: a list of structures (bvh,kdbvh)" + only_time);
  CHECK(usage_error({"--accel", "linear,bvh", "--fly", "3"}) ==
        "--accel: a list of structures (linear,bvh)" + only_time);
  CHECK(usage_error({"--accel", "bvh,kdbvh", "--headless"}) == "--accel: a list of structures (bvh,kdbvh)" + only_time);
  CHECK(usage_error({"--time", "1", "--accel", "bvh,kdbvh,bvh"}) == "--accel: bvh is named twice in 'bvh,kdbvh,bvh'");
#ifdef RAYCAST_HAVE_EMBREE
  CHECK(usage_error({"--time", "1", "--accel", "bvh,octree"}) ==
        "--accel: expected one of linear, kdbvh, bvh, embree, found 'octree'");
#else
  CHECK(usage_error({"--time", "1", "--accel", "bvh,octree"}) ==
        "--accel: expected one of linear, kdbvh, bvh, found 'octree'");
#endif
  for (const char* list : {"bvh,", ",bvh", "bvh,,kdbvh", ","})
    CHECK(usage_error({"--time", "1", "--accel", list}) ==
          "--accel: expected a structure's name before and after each comma, found '" + std::string(list) + "'");
#ifdef RAYCAST_HAVE_EMBREE
  CHECK(usage_error({"--time", "1", "--accel", ""}) == "--accel: expected one of linear, kdbvh, bvh, embree, found ''");
#endif
}

TEST_CASE("Options: --inspect takes the pixel X,Y, counted from the top left, with --write or --headless",
          "[options][inspect]") {
  CHECK_FALSE(parse({}).inspect);
  const Options written = parse({"--inspect", "12,7", "--write", "out"});
  REQUIRE(written.inspect);
  CHECK(written.inspect->x == 12);
  CHECK(written.inspect->y == 7);
  const Options headless = parse({"--headless", "--inspect=0,0"});
  REQUIRE(headless.inspect);
  CHECK((headless.inspect->x == 0 && headless.inspect->y == 0));
  CHECK(parse({"--inspect", "1,2", "--headless", "--check", "mine"}).inspect);  // --headless runs, not --check
  CHECK(parse({"--inspect", "1,2", "--inspect", "3,4", "--write", "out"}).inspect->x == 3);  // the last one counts
}

TEST_CASE("Options: a malformed --inspect pixel names the option and what a pixel looks like",
          "[options][inspect][errors]") {
  const std::string expected =
      "--inspect: expected the pixel as X,Y, two whole numbers counted from the top left "
      "(such as 200,150), not '";
  for (const char* bad : {"", "12", "12,", ",7", "12;7", "12x7", "1.5,2", "-1,2", "2,-1", "a,b", "12,7,3", "12, 7"}) {
    INFO(bad);
    CHECK(usage_error({"--inspect", bad, "--write", "out"}) == expected + bad + "'");
  }
  CHECK(usage_error({"--write", "out", "--inspect"}) == "--inspect: expected X,Y after it");
}

TEST_CASE("Options: --inspect alone, or with a run that writes no folder, says what it goes with",
          "[options][inspect][errors]") {
  const std::string goes_with = "--inspect: only goes with --write DIR or --headless";
  CHECK(usage_error({"--inspect", "1,2"}) == goes_with + " (it writes inspect.json into that folder)");
  CHECK(usage_error({"--inspect", "1,2", "--keys", "b"}) == "--keys: only goes with --headless");
  CHECK(usage_error({"--inspect", "1,2", "--time", "2", "--write", "out"}) == goes_with + ", not with --time P");
  CHECK(usage_error({"--inspect", "1,2", "--time", "2", "--headless"}) == goes_with + ", not with --time P");
  CHECK(usage_error({"--inspect", "1,2", "--fly", "3", "--write", "out"}) == goes_with + ", not with --fly N");
  CHECK(usage_error({"--inspect", "1,2", "--check", "mine"}) == goes_with + ", not with --check DIR");
  CHECK(usage_error({"--inspect", "1,2", "--check", "mine", "--write", "out"}) == goes_with + ", not with --check DIR");
}

TEST_CASE("Options: --inspect's pixel lies inside the image rendered, the scene's screen or --size",
          "[options][inspect][errors]") {
  Scene scene;
  scene.width = 40;
  scene.height = 30;
  const auto outside = [&](const std::vector<std::string>& words) {
    const Options options = parse(words);
    return inspect_pixel_outside(options, image_size(options, scene));
  };
  CHECK_FALSE(outside({"--write", "out"}));  // no pixel asked for
  CHECK_FALSE(outside({"--inspect", "0,0", "--write", "out"}));
  CHECK_FALSE(outside({"--inspect", "39,29", "--write", "out"}));
  CHECK(outside({"--inspect", "40,0", "--write", "out"}) ==
        std::string("--inspect: pixel 40,0 is outside the 40x30 image (x from 0 to 39, y from 0 to 29); the size is "
                    "the scene's screen line"));
  CHECK(outside({"--inspect", "0,30", "--headless"}) ==
        std::string("--inspect: pixel 0,30 is outside the 40x30 image (x from 0 to 39, y from 0 to 29); the size is "
                    "the scene's screen line"));
  CHECK(outside({"--size", "20x10", "--inspect", "25,5", "--write", "out"}) ==
        std::string("--inspect: pixel 25,5 is outside the 20x10 image (x from 0 to 19, y from 0 to 9); the size is "
                    "--size's"));
  CHECK(outside({"--size", "20x10", "--inspect", "19,10", "--write", "out"}) ==
        std::string("--inspect: pixel 19,10 is outside the 20x10 image (x from 0 to 19, y from 0 to 9); the size is "
                    "--size's"));
  CHECK_FALSE(outside({"--size", "20x10", "--inspect", "19,9", "--write", "out"}));
  CHECK_FALSE(
      outside({"--size", "80x60", "--inspect", "70,50", "--write", "out"}));  // beyond the screen, inside --size
  CHECK(outside({"--inspect", "1000000000,0", "--write", "out"}));
}
