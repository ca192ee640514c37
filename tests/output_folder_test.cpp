// An output folder is replaced whole or not at all, and what else it holds survives: the
// OutputFolder behind --write, --headless and the window's `p`.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/output_folder.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

std::set<std::string> names_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

void write_set(const fs::path& dir, const std::string& contents) {
  OutputFolder folder(dir.string());
  folder.write("a.txt", contents);
  folder.write("b.txt", contents + contents);
  folder.commit();
}

// The pid of a process that has exited and been waited for: no process has it (until the
// system hands it out again, which takes tens of thousands of new processes).
long pid_of_a_finished_process() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("Output folder: a new folder holds exactly the files written, and nothing is left beside it",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "new");
  write_set(scratch / "deeper" / "out", "one");
  REQUIRE(names_in(scratch / "deeper" / "out") == std::set<std::string>{"a.txt", "b.txt"});
  REQUIRE(read_text(scratch / "deeper" / "out" / "b.txt") == "oneone");
  REQUIRE(names_in(scratch / "deeper") == std::set<std::string>{"out"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a second set replaces the first, and the user's files and folders are carried over",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "replace");
  const fs::path out = scratch / "out";
  write_set(out, "old");
  write_text(out / "keep.txt", "my notes");
  fs::create_directories(out / "sub" / "deeper");
  write_text(out / "sub" / "deeper" / "x.txt", "inside");
  write_text(out / "a.txt.Ab3dEf", "part of a file an older raycast was killed writing");

  write_set(out.string() + "/", "new");  // a trailing separator names the same folder
  REQUIRE(names_in(out) == std::set<std::string>{"a.txt", "b.txt", "keep.txt", "sub"});
  REQUIRE(read_text(out / "a.txt") == "new");
  REQUIRE(read_text(out / "keep.txt") == "my notes");
  REQUIRE(read_text(out / "sub" / "deeper" / "x.txt") == "inside");
  REQUIRE(names_in(scratch) == std::set<std::string>{"out"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a set that fails before commit leaves the old set exactly as it was", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "fail");
  const fs::path out = scratch / "out";
  write_set(out, "old");
  fs::create_directories(out / "sub");
  write_text(out / "sub" / "x.txt", "inside");
  {
    OutputFolder folder(out.string());
    folder.write("a.txt", "new");
    REQUIRE_THROWS_AS(folder.write("a.txt", "twice"), FileError);  // a name written twice is refused
    REQUIRE_THROWS_WITH(folder.write("no/such/dir.txt", "x"), Catch::Contains("no/such/dir.txt: cannot write"));
  }  // never committed
  REQUIRE(names_in(out) == std::set<std::string>{"a.txt", "b.txt", "sub"});
  REQUIRE(read_text(out / "a.txt") == "old");
  REQUIRE(read_text(out / "b.txt") == "oldold");
  REQUIRE(read_text(out / "sub" / "x.txt") == "inside");
  REQUIRE(names_in(scratch) == std::set<std::string>{"out"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: what a killed writer left is removed, and a folder it had moved goes back", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "stale");
  const fs::path out = scratch / "out";
  write_set(out, "old");
  // A writer killed between carrying the user's folder over and the swap: its temporary folder
  // holds a partial new set and the user's sub-folder, which the output folder now lacks.
  const fs::path stale = scratch / (".out.raycast-" + std::to_string(pid_of_a_finished_process()) + "-0");
  fs::create_directories(stale / "sub");
  write_text(stale / "sub" / "x.txt", "inside");
  write_text(stale / "a.txt", "partial");
  // One of a writer that is still running (this process) is not touched.
  const fs::path running = scratch / (".out.raycast-" + std::to_string(::getpid()) + "-999");
  fs::create_directories(running);

  write_set(out, "new");
  REQUIRE(names_in(out) == std::set<std::string>{"a.txt", "b.txt", "sub"});
  REQUIRE(read_text(out / "sub" / "x.txt") == "inside");
  REQUIRE(names_in(scratch) == std::set<std::string>{"out", running.filename().string()});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: the old set a two-rename swap had taken aside goes back when the folder is missing",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "old_set");
  const fs::path aside = scratch / (".out.raycast-" + std::to_string(pid_of_a_finished_process()) + "-3.old");
  write_set(aside, "old");  // stands in for the set renamed out of the way just before the kill
  {
    OutputFolder folder((scratch / "out").string());  // prepares, then fails before commit
  }
  REQUIRE(names_in(scratch / "out") == std::set<std::string>{"a.txt", "b.txt"});
  REQUIRE(read_text(scratch / "out" / "a.txt") == "old");
  REQUIRE(names_in(scratch) == std::set<std::string>{"out"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a file, the current folder or one holding it cannot be the output folder", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "refused");
  write_text(scratch / "file.txt", "x");
  REQUIRE_THROWS_WITH(OutputFolder((scratch / "file.txt").string()), Catch::Contains("is not a folder"));
  const fs::path before = fs::current_path();
  fs::create_directories(scratch / "here");
  fs::current_path(scratch / "here");
  REQUIRE_THROWS_WITH(OutputFolder("."), Catch::Contains("holds the folder raycast runs in"));
  REQUIRE_THROWS_WITH(OutputFolder(".."), Catch::Contains("holds the folder raycast runs in"));
  REQUIRE_THROWS_WITH(OutputFolder("/"), Catch::Contains("holds the folder raycast runs in"));
  fs::current_path(before);
  REQUIRE(names_in(scratch) == std::set<std::string>{"file.txt", "here"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a folder named through a symbolic link is replaced, the link kept", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "link");
  write_set(scratch / "real", "old");
  fs::create_directory_symlink("real", scratch / "link");
  write_set(scratch / "link", "new");
  REQUIRE(fs::is_symlink(scratch / "link"));
  REQUIRE(read_text(scratch / "real" / "a.txt") == "new");
  REQUIRE(names_in(scratch) == std::set<std::string>{"link", "real"});
  fs::remove_all(scratch);
}
