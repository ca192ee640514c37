// The real raycast --write on a full disk and under SIGKILL at random moments: the output
// folder always holds one complete render, the old or the new, never a mix.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <random>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/image_io.h"
#include "run_raycast.h"
#include "temp_dir.h"
#include "test_scenes.h"

using namespace raycast;
namespace fs = std::filesystem;

extern char** environ;

namespace {

const std::set<std::string> kRenderFiles = {"diffuse.png", "depth.png",  "normal.png", "cost.png", "diffuse.pfm",
                                            "depth.pfm",   "normal.pfm", "cost.pfm",   "render.json"};

std::set<std::string> names_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// Checks that out holds the seven files of one render, all of the size render.json states,
// and returns that width.
int width_of_consistent_set(const fs::path& out) {
  REQUIRE(names_in(out) == kRenderFiles);
  const nlohmann::json record = nlohmann::json::parse(read_text(out / "render.json"));
  const int width = record.at("width"), height = record.at("height");
  for (const char* name : {"diffuse.png", "depth.png", "normal.png", "cost.png"}) {
    const ByteImage png = read_png((out / name).string());
    INFO(name);
    REQUIRE((png.width == width && png.height == height));
  }
  for (const char* name : {"diffuse.pfm", "depth.pfm", "normal.pfm", "cost.pfm"}) {
    const FloatImage pfm = read_pfm((out / name).string());
    INFO(name);
    REQUIRE((pfm.width == width && pfm.height == height));
  }
  return width;
}

std::string scene_file(const fs::path& scratch) {
  write_text(scratch / "scene.scn", kSmallScene);
  return (scratch / "scene.scn").string();
}

pid_t spawn_raycast(const std::vector<std::string>& arguments) {
  std::vector<char*> argv{const_cast<char*>(RAYCAST_BINARY)};
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, RAYCAST_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(error == 0);
  return pid;
}

}  // namespace

TEST_CASE("raycast --write: on a full disk it exits 1 naming the file, and the old set stays as it was",
          "[e2e][output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "full_disk");
  const std::string scene = scene_file(scratch);
  fs::create_directories(scratch / "disk");
  // A 1 MB tmpfs in a mount namespace of its own where the system lets us make one; else a
  // file-size limit of 512 KB or more (SIGXFSZ ignored, so that a write beyond it fails with
  // EFBIG instead). Either way the 64x48 set (90 KB) fits and the 400x300 one (3.4 MB) does not.
  const std::string raycast = "'" + std::string(RAYCAST_BINARY) + "' --write disk/out '" + scene + "' --quiet";
  write_text(scratch / "writes.sh", raycast + " --size 64x48; echo $? >status1\n" + raycast +
                                        " --size 400x300 2>stderr2; echo $? >status2\ncp -a disk after\n");
  const std::string command =
      "cd '" + scratch.string() + "' && if unshare -rm true 2>/dev/null; then " +
      "unshare -rm sh -c 'mount -t tmpfs -o size=1m raycast-test disk && sh writes.sh' && echo tmpfs >how; " +
      "else (trap '' XFSZ; ulimit -f 1024; sh writes.sh) && echo fsize >how; fi";
  REQUIRE(std::system(command.c_str()) == 0);
  const std::string how = read_text(scratch / "how");
  INFO("full disk made by: " << how << "second write said: " << read_text(scratch / "stderr2"));
  REQUIRE(read_text(scratch / "status1") == "0\n");
  REQUIRE(read_text(scratch / "status2") == "1\n");
  const std::string err = read_text(scratch / "stderr2");
  CHECK_THAT(err, Catch::Contains("disk/out/") && Catch::Contains(": cannot write: "));
  CHECK_THAT(err, Catch::Contains(how.rfind("tmpfs", 0) == 0 ? "No space left on device" : "File too large"));
  REQUIRE(width_of_consistent_set(scratch / "after" / "out") == 64);
  REQUIRE(names_in(scratch / "after") == std::set<std::string>{"out"});  // no temporary folder left
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write: killed at random moments, the folder always holds one whole render", "[e2e][output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "kills");
  const std::string scene = scene_file(scratch);
  const fs::path out = scratch / "out";
  const auto write_args = [&](int width) {
    return std::vector<std::string>{"--write", out.string(), scene, "--accel", "bvh", "--quiet",
                                    "--size", std::to_string(width) + "x" + std::to_string(width * 3 / 4)};
  };
  // How long a whole write takes, so that the kills fall anywhere in it.
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  waitpid(spawn_raycast(write_args(640)), &status, 0);
  REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  const auto whole = std::chrono::steady_clock::now() - start;
  REQUIRE(width_of_consistent_set(out) == 640);

  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> moment(0.0, 1.0);
  int killed_midway = 0, finished = 0;
  for (int kill_number = 0; kill_number < 30; ++kill_number) {
    const int width = kill_number % 2 == 0 ? 480 : 640;  // alternating sizes make a mixed set show
    const pid_t pid = spawn_raycast(write_args(width));
    std::this_thread::sleep_for(whole * moment(random));
    ::kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    (WIFSIGNALED(status) ? killed_midway : finished)++;
    INFO("kill " << kill_number);
    const int found = width_of_consistent_set(out);
    REQUIRE((found == 480 || found == 640));
  }
  std::printf("kills: %d writers killed before they finished, %d finished first\n", killed_midway, finished);
  waitpid(spawn_raycast(write_args(320)), &status, 0);
  REQUIRE(width_of_consistent_set(out) == 320);
  REQUIRE(names_in(scratch) == std::set<std::string>{"out", "scene.scn"});  // what the killed left is gone
  CHECK(killed_midway > 0);
  fs::remove_all(scratch);
}
