// The real raycast --write on a full disk, under SIGKILL at random moments, beside another
// writer and another program, and on mount points: the output folder always holds one
// complete render, the old or the new, never a mix, and every file it did not write stays.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <random>
#include <set>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "core/image_io.h"
#include "core/output_folder.h"
#include "core/sanitizers.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"
#include "test_scenes.h"

using namespace raycast;
namespace fs = std::filesystem;

extern char** environ;

namespace {

// The Release build runs every round; a sanitizer build, whose every raycast starts several
// times slower, fewer: it looks for memory errors, which a few rounds meet as well.
#ifdef RAYCAST_UNDER_SANITIZER
constexpr int kKills = 10, kRounds = 10;
#else
constexpr int kKills = 30, kRounds = 50;
#endif

const std::set<std::string> kRenderFiles = {"diffuse.png", "depth.png",   "normal.png", "id.png",
                                            "cost.png",    "diffuse.pfm", "depth.pfm",  "normal.pfm",
                                            "id.pfm",      "cost.pfm",    "render.json"};

// The names in folder, but for raycast's own hidden bookkeeping (its lock and set record).
std::set<std::string> names_but_bookkeeping(const fs::path& folder) {
  std::set<std::string> names = names_in(folder);
  names.erase(".raycast-lock");
  names.erase(".raycast-set");
  return names;
}

std::set<std::string> with(std::set<std::string> names, const std::set<std::string>& more) {
  names.insert(more.begin(), more.end());
  return names;
}

// Checks that out holds the files of one render (and the user's, others), all of the size
// render.json states, and returns that width.
int width_of_consistent_set(const fs::path& out, const std::set<std::string>& others = {}) {
  REQUIRE(names_but_bookkeeping(out) == with(kRenderFiles, others));
  const nlohmann::json record = nlohmann::json::parse(read_text(out / "render.json"));
  const int width = record.at("width"), height = record.at("height");
  for (const char* name : {"diffuse.png", "depth.png", "normal.png", "id.png", "cost.png"}) {
    const ByteImage png = read_png((out / name).string());
    INFO(name);
    REQUIRE((png.width == width && png.height == height));
  }
  for (const char* name : {"diffuse.pfm", "depth.pfm", "normal.pfm", "id.pfm", "cost.pfm"}) {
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

pid_t spawn_shell(const std::string& script) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  REQUIRE(pid > 0);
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
  REQUIRE(names_but_bookkeeping(scratch / "after") == std::set<std::string>{"out"});  // nothing beside it
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write: killed at random moments, the folder holds one whole render and the user's files",
          "[e2e][output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "kills");
  const std::string scene = scene_file(scratch);
  const fs::path out = scratch / "out";
  const auto write_args = [&](int width) {
    return std::vector<std::string>{
        "--write", out.string(), scene,    "--accel",
        "bvh",     "--quiet",    "--size", std::to_string(width) + "x" + std::to_string(width * 3 / 4)};
  };
  // How long a whole write takes, so that the kills fall anywhere in it.
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  waitpid(spawn_raycast(write_args(640)), &status, 0);
  REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  const auto whole = std::chrono::steady_clock::now() - start;
  REQUIRE(width_of_consistent_set(out) == 640);
  const std::set<std::string> users = {"notes.txt", "render.json.backup", "sub"};
  write_text(out / "notes.txt", "mine");
  write_text(out / "render.json.backup", "mine too");
  fs::create_directories(out / "sub");
  write_text(out / "sub" / "x.txt", "inside");

  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> moment(0.0, 1.0);
  int killed_midway = 0, finished = 0, mid_switch = 0;
  for (int kill_number = 0; kill_number < kKills; ++kill_number) {
    const int width = kill_number % 2 == 0 ? 480 : 640;  // alternating sizes make a mixed set show
    const pid_t pid = spawn_raycast(write_args(width));
    std::this_thread::sleep_for(whole * moment(random));
    ::kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    (WIFSIGNALED(status) ? killed_midway : finished)++;
    INFO("kill " << kill_number);
    // What the next raycast to open the folder does first: finish a switch the kill cut short,
    // remove the killed writer's temporary files.
    if (fs::exists(out / ".raycast-journal")) ++mid_switch;
    { OutputFolder next(out.string()); }
    const int found = width_of_consistent_set(out, users);
    REQUIRE((found == 480 || found == 640));
    REQUIRE(read_text(out / "sub" / "x.txt") == "inside");
  }
  std::printf("kills: %d writers killed before they finished (%d in the switch), %d finished first\n", killed_midway,
              mid_switch, finished);
  waitpid(spawn_raycast(write_args(320)), &status, 0);
  REQUIRE(width_of_consistent_set(out, users) == 320);
  REQUIRE(read_text(out / "notes.txt") == "mine");
  REQUIRE(names_but_bookkeeping(scratch) == std::set<std::string>{"out", "scene.scn"});
  CHECK(killed_midway > 0);
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write: files named like outputs, and a headless set's extra files, are handled right",
          "[e2e][output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "names");
  const std::string scene = scene_file(scratch);
  const std::string write = "'" + scene + "' --quiet --size 32x24 --write '" + (scratch / "d1").string() + "'";
  REQUIRE(run_raycast(write, scratch).status == 0);
  write_text(scratch / "d1" / "render.json.backup", "keep");
  write_text(scratch / "d1" / "diffuse.png.before", "keep");
  const RunResult second = run_raycast(write, scratch);
  INFO(second.err);
  REQUIRE(second.status == 0);
  REQUIRE(read_text(scratch / "d1" / "render.json.backup") == "keep");
  REQUIRE(read_text(scratch / "d1" / "diffuse.png.before") == "keep");
  REQUIRE(width_of_consistent_set(scratch / "d1", {"render.json.backup", "diffuse.png.before"}) == 32);

  // A user's own file under an output's name is never written over: the write fails, naming it.
  fs::create_directories(scratch / "mine");
  write_text(scratch / "mine" / "depth.png", "my drawing");
  const RunResult refused =
      run_raycast("'" + scene + "' --quiet --size 32x24 --write '" + (scratch / "mine").string() + "'", scratch);
  CHECK(refused.status == 1);
  CHECK_THAT(refused.err, Catch::Contains("mine/depth.png: is not a file raycast wrote there"));
  REQUIRE(names_but_bookkeeping(scratch / "mine") == std::set<std::string>{"depth.png"});
  REQUIRE(read_text(scratch / "mine" / "depth.png") == "my drawing");
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write after --headless into one folder leaves no window image of the first render",
          "[e2e][output][headless]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "headless_then_write");
  const std::string scene = scene_file(scratch);
  const std::string k = (scratch / "K").string();
  const RunResult headless =
      run_raycast("--headless '" + scene + "' --quiet --size 32x24 --write '" + k + "'", scratch);
  INFO(headless.err);
  REQUIRE(headless.status == 0);
  REQUIRE(fs::exists(scratch / "K" / "window.json"));
  REQUIRE(run_raycast("'" + scene + "' --quiet --size 40x30 --write '" + k + "'", scratch).status == 0);
  REQUIRE(width_of_consistent_set(scratch / "K") == 40);
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write: two writers at once, with a program making files beside them, lose nothing and never mix",
          "[e2e][output]") {
  const bool with_sub_folders = GENERATE(false, true);
  INFO((with_sub_folders ? "with sub-folders and a file-making program" : "the folder alone"));
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", with_sub_folders ? "two_writers_subs" : "two_writers");
  const std::string scene = scene_file(scratch);
  const fs::path out = scratch / "out";
  fs::create_directories(out);
  std::set<std::string> users;
  if (with_sub_folders)
    for (const char* sub : {"sub1", "sub2", "sub3"}) {
      fs::create_directories(out / sub);
      write_text(out / sub / "x.txt", sub);
      users.insert(sub);
    }
  // Another program writing a file into the folder every 2 ms while raycast writes.
  const std::string maker = "i=0; while [ ! -e '" + (scratch / "stop").string() + "' ]; do echo $i >'" + out.string() +
                            "/user-'$i; i=$((i+1)); sleep 0.002; done; echo $i >'" + (scratch / "made").string() + "'";
  const pid_t making = with_sub_folders ? spawn_shell(maker) : -1;
  int failures = 0;
  for (int round = 0; round < kRounds; ++round) {
    const pid_t first = spawn_raycast({"--write", out.string(), scene, "--quiet", "--size", "48x36"});
    const pid_t second = spawn_raycast({"--write", out.string(), scene, "--quiet", "--size", "64x48"});
    for (const pid_t pid : {first, second}) {
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failures;
    }
  }
  int made = 0;
  if (with_sub_folders) {
    write_text(scratch / "stop", "");
    waitpid(making, nullptr, 0);
    made = std::stoi(read_text(scratch / "made"));
    for (int i = 0; i < made; ++i) users.insert("user-" + std::to_string(i));
    REQUIRE(made > 0);
  }
  std::printf("two writers (%s): %d rounds, %d failed writes, %d files made beside them\n",
              with_sub_folders ? "sub-folders, a file maker" : "alone", kRounds, failures, made);
  CHECK(failures == 0);
  const int width = width_of_consistent_set(out, users);  // every user file there, one whole render
  CHECK((width == 48 || width == 64));
  for (const char* sub : {"sub1", "sub2", "sub3"})
    if (with_sub_folders) CHECK(read_text(out / sub / "x.txt") == sub);
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write into a mount point (tmpfs, bind mount) writes in place", "[e2e][output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "mounts");
  const std::string scene = scene_file(scratch);
  if (std::system("unshare -rm true 2>/dev/null") != 0) {
    WARN("SKIPPED: no mount namespace can be made here (unshare -rm), so no tmpfs or bind mount to write into");
    fs::remove_all(scratch);
    return;
  }
  fs::create_directories(scratch / "tmpfs");
  fs::create_directories(scratch / "bound");
  fs::create_directories(scratch / "source");
  write_text(scratch / "source" / "notes.txt", "mine");
  const std::string raycast = "'" + std::string(RAYCAST_BINARY) + "' '" + scene + "' --quiet --size 32x24 --write";
  // In a mount namespace of its own: DIR itself is the mount point; each written twice, then
  // the results copied out of the namespace to be checked.
  write_text(scratch / "mounts.sh", "set -e\nmount -t tmpfs raycast-test tmpfs\nmount --bind source bound\n" + raycast +
                                        " tmpfs\n" + raycast + " tmpfs\n" + raycast + " bound 2>err-bound\n" + raycast +
                                        " bound\nmkdir after\ncp -a tmpfs after/tmpfs\ncp -a bound after/bound\n");
  const std::string command = "cd '" + scratch.string() + "' && unshare -rm sh mounts.sh 2>err";
  const int status = std::system(command.c_str());
  INFO(read_text(scratch / "err"));
  REQUIRE(status == 0);
  REQUIRE(width_of_consistent_set(scratch / "after" / "tmpfs") == 32);
  REQUIRE(width_of_consistent_set(scratch / "after" / "bound", {"notes.txt"}) == 32);
  REQUIRE(width_of_consistent_set(scratch / "source", {"notes.txt"}) == 32);  // the bound folder itself
  fs::remove_all(scratch);
}

TEST_CASE("raycast --write and --headless refuse the root, the home and the current folder before rendering",
          "[e2e][output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output_e2e", "refused");
  const std::string scene = scene_file(scratch);
  fs::create_directories(scratch / "home");
  const std::string home = "HOME='" + (scratch / "home").string() + "' ";
  for (const char* mode : {"", "--headless "})
    for (const auto& [dir, reason] :
         std::vector<std::pair<std::string, std::string>>{{"/", "it is the root folder"},
                                                          {(scratch / "home").string(), "it is the home folder"},
                                                          {".", "it is or holds the folder raycast runs in"},
                                                          {"..", "it is or holds the folder raycast runs in"}}) {
      const std::string command = "cd '" + scratch.string() + "' && " + home + "'" + RAYCAST_BINARY + "' " + mode +
                                  "'" + scene + "' --quiet --write '" + dir + "' 2>err";
      INFO(mode << dir);
      CHECK(WEXITSTATUS(std::system(command.c_str())) == 1);
      CHECK_THAT(read_text(scratch / "err"), Catch::Contains(": cannot be the output folder: " + reason));
    }
  fs::remove(scratch / "err");
  CHECK(names_but_bookkeeping(scratch) == std::set<std::string>{"home", "scene.scn"});
  CHECK(fs::is_empty(scratch / "home"));
  fs::remove_all(scratch);
}
