// write_images and print_timing, called as main calls them for --write and --time: what they
// put in the folder and on stdout and stderr, and the exit status. stdout and stderr are caught
// in files (not terminals, so no progress bar is drawn).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/batch.h"
#include "core/image_io.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"
#include "test_scenes.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

struct Printed {
  int status = -1;
  std::string out, err;
};

// fd redirected to path for as long as it lives.
class Redirected {
 public:
  Redirected(int fd, const fs::path& path) : fd_(fd), saved_(::dup(fd)) {
    std::fflush(nullptr);
    const int file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(file, fd_);
    ::close(file);
  }
  ~Redirected() {
    std::fflush(nullptr);
    ::dup2(saved_, fd_);
    ::close(saved_);
  }
  Redirected(const Redirected&) = delete;
  Redirected& operator=(const Redirected&) = delete;

 private:
  int fd_, saved_;
};

// What run() returned and printed, through files in dir.
template <typename Run>
Printed printed(const fs::path& dir, Run run) {
  Printed result;
  {
    const Redirected out(STDOUT_FILENO, dir / "out.txt");
    const Redirected err(STDERR_FILENO, dir / "err.txt");
    result.status = run();
  }
  result.out = read_text(dir / "out.txt");
  result.err = read_text(dir / "err.txt");
  return result;
}

Options small_options(const fs::path& write_dir) {
  Options options;
  options.accel = AccelKind::kLinear;
  options.width = 20;
  options.height = 10;
  options.threads = 1;
  options.quiet = true;
  options.write_dir = write_dir.string();
  return options;
}

}  // namespace

TEST_CASE("Batch: --write renders once into the folder at --size: the images, the cost pass and render.json",
          "[app][batch]") {
  const fs::path dir = fresh_temp_dir("raycast_batch", "write");
  const Scene scene = load_text("batch_write", kSmallScene);
  const Printed run = printed(dir, [&] { return write_images(scene, small_options(dir / "out")); });
  CHECK(run.status == 0);
  CHECK(run.out.empty());  // quiet
  CHECK(run.err.empty());
  CHECK(visible_names_in(dir / "out") == std::set<std::string>{"diffuse.png", "depth.png", "normal.png", "id.png",
                                                               "diffuse.pfm", "depth.pfm", "normal.pfm", "id.pfm",
                                                               "cost.png", "cost.pfm", "render.json"});
  const FloatImage depth = read_pfm((dir / "out" / "depth.pfm").string());
  CHECK((depth.width == 20 && depth.height == 10));  // --size, not the scene's 64 x 48
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "out" / "render.json"));
  CHECK(json.at("accel") == "linear");
  CHECK(json.at("shapes") == 3);
  CHECK(json.at("shape_tests_per_ray") == 3.0);  // the linear list tests every shape on every ray
  fs::remove_all(dir);
}

TEST_CASE("Batch: --write without --quiet says in one line what it rendered and where it went", "[app][batch]") {
  const fs::path dir = fresh_temp_dir("raycast_batch", "summary");
  const Scene scene = load_text("batch_summary", kSmallScene);
  Options options = small_options(dir / "out");
  options.quiet = false;
  options.width.reset();  // the scene's own size
  options.height.reset();
  const Printed run = printed(dir, [&] { return write_images(scene, options); });
  CHECK(run.status == 0);
  CHECK_THAT(run.out, Catch::StartsWith(scene.path + ": 64x48, 3 shapes, linear, build "));
  CHECK_THAT(run.out, Catch::Contains(" on 1 thread ("));
  CHECK_THAT(run.out, Catch::EndsWith(" -> " + (dir / "out").string() + "\n"));
  CHECK(run.out.find('\n') == run.out.size() - 1);
  CHECK(run.err.empty());  // not a terminal: no progress bar
  fs::remove_all(dir);
}

TEST_CASE("Batch: --write into a path that is a file fails with status 1 and says why on stderr", "[app][batch]") {
  const fs::path dir = fresh_temp_dir("raycast_batch", "bad_folder");
  std::ofstream(dir / "file") << "a file, not a folder\n";
  const Scene scene = load_text("batch_bad_folder", kSmallScene);
  const Printed run = printed(dir, [&] { return write_images(scene, small_options(dir / "file")); });
  CHECK(run.status == 1);
  CHECK_THAT(run.err, Catch::StartsWith("raycast: "));
  CHECK_THAT(run.err, Catch::Contains((dir / "file").string()));
  CHECK(run.out.empty());
  CHECK(read_text(dir / "file") == "a file, not a folder\n");
  fs::remove_all(dir);
}

TEST_CASE("Batch: --time --json prints one JSON object with every kind, on one thread unless --threads says",
          "[app][batch][timing]") {
  const fs::path dir = fresh_temp_dir("raycast_batch", "time_json");
  const Scene scene = load_text("batch_time_json", kSmallScene);
  Options options = small_options(dir / "unused");
  options.write_dir.reset();
  options.time_passes = 2;
  options.json = true;
  options.threads = 0;  // the course's table is single-threaded
  const Printed run = printed(dir, [&] { return print_timing(scene, options); });
  CHECK(run.status == 0);
  CHECK(run.err.empty());
  REQUIRE_FALSE(run.out.empty());
  CHECK(run.out.find('\n') == run.out.size() - 1);
  const nlohmann::json json = nlohmann::json::parse(run.out);
  CHECK(json.at("threads") == 1);
  CHECK(json.at("passes") == 2);
  CHECK(json.at("width") == 20);
  CHECK(json.at("height") == 10);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    CHECK(json.at(std::string(info.name) + "_ms").size() == 2);
  }

  options.threads = 2;
  const Printed two = printed(dir, [&] { return print_timing(scene, options); });
  CHECK(nlohmann::json::parse(two.out).at("threads") == 2);
  fs::remove_all(dir);
}

TEST_CASE("Batch: --time prints the table on stdout, and without --quiet the estimate on stderr first",
          "[app][batch][timing]") {
  const fs::path dir = fresh_temp_dir("raycast_batch", "time_table");
  const Scene scene = load_text("batch_time_table", kSmallScene);
  Options options = small_options(dir / "unused");
  options.write_dir.reset();
  options.time_passes = 1;
  options.quiet = false;
  const Printed run = printed(dir, [&] { return print_timing(scene, options); });
  CHECK(run.status == 0);
  for (const AccelInfo& info : accel_table()) CHECK_THAT(run.out, Catch::Contains(info.name));
  CHECK_FALSE(run.out.empty());
  CHECK(run.out.front() != '{');  // the table, not JSON
  CHECK_THAT(run.err, Catch::StartsWith("raycast --time: expected about "));
  CHECK_THAT(run.err, Catch::EndsWith(" (each: build, sample and 1 pass)\n"));
  fs::remove_all(dir);
}

TEST_CASE("Batch: --time --markdown --accel prints the Markdown table of the structures asked for",
          "[app][batch][timing][markdown]") {
  const fs::path dir = fresh_temp_dir("raycast_batch", "time_markdown");
  const Scene scene = load_text("batch_time_markdown", kSmallScene);
  Options options = small_options(dir / "unused");
  options.write_dir.reset();
  options.time_passes = 1;
  options.markdown = true;
  options.accel_list = {AccelKind::kBvh, AccelKind::kLinear};
  const Printed run = printed(dir, [&] { return print_timing(scene, options); });
  CHECK(run.status == 0);
  INFO(run.out);
  CHECK_THAT(run.out, Catch::Contains("\n\n| pass | linear ms | bvh ms |\n|---|---:|---:|\n| 1 | "));
  CHECK_THAT(run.out, Catch::Contains("\n- bvh speedup factor "));
  CHECK_THAT(run.out, !Catch::Contains("kdbvh"));
  fs::remove_all(dir);
}
