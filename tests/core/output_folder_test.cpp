// An output folder is switched from one set to the next in place, whole or not at all: the
// folder keeps its identity, a file raycast did not write is never touched, and whatever a
// killed writer left is finished or removed by the next one. The OutputFolder behind --write,
// --headless and the window's `p`.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/folder_journal.h"
#include "core/numbered_folder.h"
#include "core/output_folder.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kBookkeeping = {".raycast-lock", ".raycast-set"};  // raycast's hidden files

std::set<std::string> with_bookkeeping(std::set<std::string> names) {
  names.insert(kBookkeeping.begin(), kBookkeeping.end());
  return names;
}

void write_set(const fs::path& dir, const std::string& contents,
               const std::vector<std::string>& names = {"a.txt", "b.txt"}) {
  OutputFolder folder(dir.string());
  for (const std::string& name : names) folder.write(name, contents + ":" + name);
  folder.commit();
}

// A set that a writer killed after publishing its journal left: its files under temporary
// names of a lease nobody holds, and the journal. The first `renamed` renames already done.
void leave_killed_switch(const fs::path& out, const std::string& contents, std::size_t renamed) {
  const int dir_fd = ::open(out.c_str(), O_RDONLY | O_DIRECTORY);
  REQUIRE(dir_fd >= 0);
  FolderJournal journal;
  const auto add = [&](const std::string& temporary, const std::string& name, const std::string& bytes) {
    write_text(out / temporary, bytes);
    const int fd = ::open((out / temporary).c_str(), O_RDONLY);
    journal.renames.push_back({temporary, describe_written(fd, name)});
    ::close(fd);
  };
  add(".raycast-0badf00d-a.txt", "a.txt", contents + ":a.txt");
  add(".raycast-0badf00d-render.json", "render.json", contents + ":render.json");
  SetRecord record;
  for (const FolderJournal::Rename& rename : journal.renames) record.push_back(rename.to);
  add(".raycast-0badf00d.set", kSetRecordFileName, set_record_text(record));
  journal.previous = read_set_record(dir_fd);
  write_text(out / kJournalFileName, journal_text(journal));
  for (std::size_t i = 0; i < renamed && i < journal.renames.size(); ++i)
    fs::rename(out / journal.renames[i].from, out / journal.renames[i].to.name);
  ::close(dir_fd);
}

}  // namespace

TEST_CASE("Output folder: a new folder holds exactly the files written, and nothing is left beside it", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "new");
  write_set(scratch / "deeper" / "out", "one");
  REQUIRE(names_in(scratch / "deeper" / "out") == with_bookkeeping({"a.txt", "b.txt"}));
  REQUIRE(read_text(scratch / "deeper" / "out" / "b.txt") == "one:b.txt");
  REQUIRE(names_in(scratch / "deeper") == std::set<std::string>{"out"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a second set is written in place and every file raycast did not write stays", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "in_place");
  const fs::path out = scratch / "out";
  write_set(out, "old", {"a.txt", "b.txt", "render.json"});
  ::chmod(out.c_str(), 02750);
  // Another owner and group (where this user may give them: root), and an extended attribute
  // (where the file system keeps them).
  const bool owner_given = ::chown(out.c_str(), 65534, 65534) == 0;
  const bool attribute_kept = ::setxattr(out.c_str(), "user.raycast-test", "mine", 4, 0) == 0;
  const ino_t folder_inode = inode_of(out);
  // Names an older raycast took for its own leftovers, a folder, and a link to one of ours.
  write_text(out / "render.json.backup", "keep");
  write_text(out / "a.txt.Ab3dEf", "keep too");
  write_text(out / ".raycast-journal.txt", "not a journal");
  fs::create_directories(out / "sub" / "deeper");
  write_text(out / "sub" / "deeper" / "x.txt", "inside");
  fs::create_hard_link(out / "b.txt", scratch / "my_copy_of_b.txt");

  write_set(out.string() + "/", "new", {"a.txt", "b.txt", "render.json"});  // a trailing separator: same folder
  REQUIRE(names_in(out) == with_bookkeeping({"a.txt", "b.txt", "render.json", "render.json.backup", "a.txt.Ab3dEf",
                                             ".raycast-journal.txt", "sub"}));
  REQUIRE(read_text(out / "a.txt") == "new:a.txt");
  REQUIRE(read_text(out / "render.json.backup") == "keep");
  REQUIRE(read_text(out / "a.txt.Ab3dEf") == "keep too");
  REQUIRE(read_text(out / "sub" / "deeper" / "x.txt") == "inside");
  REQUIRE(read_text(scratch / "my_copy_of_b.txt") == "old:b.txt");  // the old file lives on under the user's name
  REQUIRE(inode_of(out) == folder_inode);
  REQUIRE((fs::status(out).permissions() & fs::perms::all) == fs::perms(0750));
  REQUIRE((fs::status(out).permissions() & fs::perms::set_gid) == fs::perms::set_gid);
  struct stat status;
  REQUIRE(::stat(out.c_str(), &status) == 0);
  if (owner_given) CHECK((status.st_uid == 65534 && status.st_gid == 65534));
  char attribute[8] = {};
  if (attribute_kept) CHECK(::getxattr(out.c_str(), "user.raycast-test", attribute, sizeof attribute) == 4);
  if (!owner_given || !attribute_kept)
    WARN("not checked here: " << (owner_given ? "" : "the owner (chown not allowed) ")
                              << (attribute_kept ? "" : "extended attributes (not kept by this file system)"));
  REQUIRE(names_in(scratch) == std::set<std::string>{"out", "my_copy_of_b.txt"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: files of the previous set that the new set lacks go, so two sets never mix", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "no_mix");
  const fs::path out = scratch / "out";
  write_set(out, "first", {"a.txt", "window.txt", "render.json"});
  write_set(out, "second", {"a.txt", "render.json"});
  REQUIRE(names_in(out) == with_bookkeeping({"a.txt", "render.json"}));
  REQUIRE(read_text(out / "render.json") == "second:render.json");
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a set scoped to a prefix replaces only its names, the previous set's others stay raycast's",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "scoped");
  const fs::path out = scratch / "out";
  write_set(out, "render", {"depth.pfm", "render.json"});
  write_text(out / "mine.txt", "the user's");
  const auto write_scoped = [&](const std::string& contents, const std::vector<std::string>& names) {
    OutputFolder folder(out.string(), SetScope{"check"});
    for (const std::string& name : names) folder.write(name, contents + ":" + name);
    folder.commit();
  };
  write_scoped("first", {"check.json", "check-depth.png"});
  REQUIRE(names_in(out) == with_bookkeeping({"depth.pfm", "render.json", "mine.txt", "check.json", "check-depth.png"}));
  write_scoped("second", {"check.json"});  // the scoped set's own previous file goes, nothing else
  REQUIRE(names_in(out) == with_bookkeeping({"depth.pfm", "render.json", "mine.txt", "check.json"}));
  REQUIRE(read_text(out / "check.json") == "second:check.json");
  REQUIRE(read_text(out / "depth.pfm") == "render:depth.pfm");
  // The render's files are still raycast's: a whole set replaces them, and the check's file too.
  write_set(out, "again", {"depth.pfm", "render.json"});
  REQUIRE(names_in(out) == with_bookkeeping({"depth.pfm", "render.json", "mine.txt"}));
  REQUIRE(read_text(out / "depth.pfm") == "again:depth.pfm");
  REQUIRE(read_text(out / "mine.txt") == "the user's");
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a scoped set may go into the current folder, and never touches the user's files there",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "scoped_here");
  write_text(scratch / "depth.pfm", "the user's image");
  write_text(scratch / "check.json", "the user's own notes");
  const fs::path before = fs::current_path();
  fs::current_path(scratch);
  {
    OutputFolder folder(".", SetScope{"check"});
    folder.write("check-depth.png", "ours");
    folder.commit();
  }
  {
    OutputFolder folder(".", SetScope{"check"});
    folder.write("check.json", "ours");
    CHECK_THROWS_WITH(folder.commit(), Catch::Contains("is not a file raycast wrote there"));
  }
  fs::current_path(before);
  REQUIRE(read_text(scratch / "depth.pfm") == "the user's image");
  REQUIRE(read_text(scratch / "check.json") == "the user's own notes");
  REQUIRE(read_text(scratch / "check-depth.png") == "ours");
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a file the user made, replaced or changed at a set's name is never written over",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "foreign");
  const fs::path out = scratch / "out";
  fs::create_directories(out);
  write_text(out / "a.txt", "the user's own a.txt");
  REQUIRE_THROWS_WITH(write_set(out, "new"),
                      Catch::Contains("out/a.txt: is not a file raycast wrote there") && Catch::Contains("move it"));
  REQUIRE(read_text(out / "a.txt") == "the user's own a.txt");
  REQUIRE(names_in(out) == std::set<std::string>{"a.txt", ".raycast-lock"});  // nothing of the set left

  fs::remove(out / "a.txt");
  write_set(out, "ours");
  SECTION("changed in place") { write_text(out / "a.txt", "the user's edit"); }
  SECTION("replaced by another file") {
    write_text(scratch / "other", "the user's edit");
    fs::rename(scratch / "other", out / "a.txt");
  }
  REQUIRE_THROWS_WITH(write_set(out, "new"), Catch::Contains("out/a.txt: is not a file raycast wrote there"));
  REQUIRE(read_text(out / "a.txt") == "the user's edit");
  REQUIRE(read_text(out / "b.txt") == "ours:b.txt");
  // Nor is it removed when a later set lacks its name.
  write_set(out, "newer", {"b.txt"});
  REQUIRE(read_text(out / "a.txt") == "the user's edit");
  REQUIRE(names_in(out) == with_bookkeeping({"a.txt", "b.txt"}));
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a set that fails before commit leaves the old set exactly as it was", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "fail");
  const fs::path out = scratch / "out";
  write_set(out, "old");
  fs::create_directories(out / "sub");
  {
    OutputFolder folder(out.string());
    folder.write("a.txt", "new");
    REQUIRE_THROWS_WITH(folder.write("a.txt", "twice"), Catch::Contains("a.txt: cannot write: written twice"));
    REQUIRE_THROWS_WITH(folder.write("no/such.txt", "x"), Catch::Contains("no/such.txt: cannot write"));
    REQUIRE_THROWS_WITH(folder.write(".hidden", "x"), Catch::Contains(".hidden: cannot write"));
  }  // never committed
  REQUIRE(names_in(out) == with_bookkeeping({"a.txt", "b.txt", "sub"}));
  REQUIRE(read_text(out / "a.txt") == "old:a.txt");
  REQUIRE(read_text(out / "b.txt") == "old:b.txt");
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a new folder is taken back when its set fails, an existing one never", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "take_back");
  {
    OutputFolder folder((scratch / "new").string());
    folder.write("a.txt", "never committed");
  }
  REQUIRE(names_in(scratch).empty());
  fs::create_directories(scratch / "claimed");
  { OutputFolder folder((scratch / "claimed").string(), /*folder_is_new=*/true); }
  REQUIRE(names_in(scratch).empty());
  fs::create_directories(scratch / "existing");
  { OutputFolder folder((scratch / "existing").string()); }
  REQUIRE(names_in(scratch) == std::set<std::string>{"existing"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a writer killed at any step of the switch is finished by the next one", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "roll_forward");
  const fs::path out = scratch / "out";
  // The killed writer's set has a.txt and render.json; the old set a.txt, b.txt and render.json.
  for (std::size_t renamed = 0; renamed <= 3; ++renamed) {
    INFO("renames done before the kill: " << renamed);
    fs::remove_all(out);
    write_set(out, "old", {"a.txt", "b.txt", "render.json"});
    write_text(out / "notes.txt", "the user's");
    leave_killed_switch(out, "new", renamed);
    SECTION("the next writer finishes it, then writes its own set") {
      write_set(out, "next", {"a.txt", "render.json"});
      REQUIRE(names_in(out) == with_bookkeeping({"a.txt", "render.json", "notes.txt"}));
      REQUIRE(read_text(out / "a.txt") == "next:a.txt");
    }
    SECTION("a writer that fails before its commit finishes it too") {
      { OutputFolder folder(out.string()); }
      REQUIRE(names_in(out) == with_bookkeeping({"a.txt", "render.json", "notes.txt"}));
      REQUIRE(read_text(out / "a.txt") == "new:a.txt");
      REQUIRE(read_text(out / "render.json") == "new:render.json");
    }
  }
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a killed writer's temporary files go, a running writer's stay", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "stale");
  const fs::path out = scratch / "out";
  write_set(out, "old");
  write_text(out / ".raycast-12345678-a.txt", "a killed writer's, its lease gone");
  write_text(out / ".raycast-9abcdef0", "a killed writer's lease, held by nobody");
  write_text(out / ".raycast-9abcdef0-b.txt", "its file");
  write_text(out / ".raycast-notes", "the user's: no random part");
  write_text(out / ".raycast-1234567-a.txt", "the user's: seven digits");
  const std::set<std::string> before = names_in(out);
  auto running = std::make_unique<OutputFolder>(out.string());
  running->write("a.txt", "running");
  std::set<std::string> running_files;  // its lease and its a.txt
  for (const std::string& name : names_in(out))
    if (!before.count(name)) running_files.insert(name);
  REQUIRE(running_files.size() == 2);

  write_set(out, "new");
  std::set<std::string> expected = with_bookkeeping({"a.txt", "b.txt", ".raycast-notes", ".raycast-1234567-a.txt"});
  expected.insert(running_files.begin(), running_files.end());
  REQUIRE(names_in(out) == expected);
  running->commit();
  running.reset();  // its lease goes with it
  REQUIRE(read_text(out / "a.txt") == "running");
  REQUIRE(names_in(out) == with_bookkeeping({"a.txt", ".raycast-notes", ".raycast-1234567-a.txt"}));
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: the root, the home folder, the current folder or one holding it is refused", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "refused");
  write_text(scratch / "file.txt", "x");
  REQUIRE_THROWS_WITH(OutputFolder((scratch / "file.txt").string()), Catch::Contains("is not a folder"));
  const fs::path before = fs::current_path();
  fs::create_directories(scratch / "here");
  fs::current_path(scratch / "here");
  REQUIRE_THROWS_WITH(OutputFolder("."), Catch::Contains("it is or holds the folder raycast runs in"));
  REQUIRE_THROWS_WITH(OutputFolder(".."), Catch::Contains("it is or holds the folder raycast runs in"));
  REQUIRE_THROWS_WITH(OutputFolder("/"), Catch::Contains("it is the root folder"));
  fs::current_path(before);
  const char* home = std::getenv("HOME");
  const std::string saved_home = home ? home : "";
  ::setenv("HOME", (scratch / "home").c_str(), 1);
  fs::create_directories(scratch / "home");
  CHECK_THROWS_WITH(OutputFolder((scratch / "home").string() + "/"), Catch::Contains("it is the home folder"));
  if (home) ::setenv("HOME", saved_home.c_str(), 1);
  REQUIRE(names_in(scratch) == std::set<std::string>{"file.txt", "here", "home"});
  REQUIRE(names_in(scratch / "home").empty());
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a folder named through a symbolic link is written in place, the link kept", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "link");
  write_set(scratch / "real", "old");
  fs::create_directory_symlink("real", scratch / "link");
  write_set(scratch / "link", "new");
  REQUIRE(fs::is_symlink(scratch / "link"));
  REQUIRE(read_text(scratch / "real" / "a.txt") == "new:a.txt");
  REQUIRE(names_in(scratch) == std::set<std::string>{"link", "real"});
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: a folder name of 255 characters works", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "long_name");
  const fs::path out = scratch / std::string(255, 'd');
  write_set(out, "one");
  write_set(out, "two");
  REQUIRE(read_text(out / "a.txt") == "two:a.txt");
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: writers on threads and a process making files beside them lose nothing and never mix",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "concurrent");
  const fs::path out = scratch / "out";
  fs::create_directories(out / "sub");
  std::atomic<bool> done{false};
  std::atomic<int> made{0};
  std::thread maker([&] {  // the user's other program, writing into the folder all along
    while (!done) write_text(out / ("user-" + std::to_string(made++) + ".txt"), "mine");
  });
  std::atomic<int> failures{0};
  const auto writer = [&](const std::string& who, const std::vector<std::string>& names) {
    for (int round = 0; round < 50; ++round) try {
        write_set(out, who + std::to_string(round), names);
      } catch (const FileError&) {
        ++failures;
      }
  };
  std::thread first(writer, "first", std::vector<std::string>{"a.txt", "b.txt", "render.json"});
  std::thread second(writer, "second", std::vector<std::string>{"a.txt", "c.txt", "render.json"});
  first.join();
  second.join();
  done = true;
  maker.join();

  REQUIRE(failures == 0);
  std::set<std::string> set;
  int user_files = 0;
  for (const std::string& name : names_in(out))
    if (name.rfind("user-", 0) == 0)
      ++user_files;
    else
      set.insert(name);
  CHECK(user_files == made);
  // One writer's whole set: the same round's contents in every file, and only its names.
  const std::string last = read_text(out / "render.json");
  const std::string who = last.substr(0, last.find(':'));
  const bool is_first = who.rfind("first", 0) == 0;
  REQUIRE(set == with_bookkeeping({"a.txt", is_first ? "b.txt" : "c.txt", "render.json", "sub"}));
  CHECK(read_text(out / "a.txt") == who + ":a.txt");
  CHECK(read_text(out / (is_first ? "b.txt" : "c.txt")) == who + (is_first ? ":b.txt" : ":c.txt"));
  fs::remove_all(scratch);
}

TEST_CASE("Numbered folders: each claim makes the next number, never one that exists, even at once", "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "numbered");
  const fs::path base = scratch / "out";
  REQUIRE(claim_numbered_folder(base.string()) == (base / "0001").string());
  REQUIRE(claim_numbered_folder(base.string()) == (base / "0002").string());
  fs::remove(base / "0001");
  fs::create_directories(base / "notes");
  write_text(base / "0099", "a file, not a folder");
  REQUIRE(claim_numbered_folder(base.string()) == (base / "0003").string());

  std::vector<std::vector<std::string>> claimed(4);
  std::vector<std::thread> claimers;
  for (auto& mine : claimed)
    claimers.emplace_back([&] {
      for (int i = 0; i < 25; ++i) mine.push_back(claim_numbered_folder(base.string()));
    });
  for (std::thread& claimer : claimers) claimer.join();
  std::set<std::string> distinct;
  for (const auto& mine : claimed) distinct.insert(mine.begin(), mine.end());
  REQUIRE(distinct.size() == 100);
  REQUIRE(names_in(base).size() == 2 + 100 + 2);  // 0002, 0003, the claims, notes and 0099
  fs::remove_all(scratch);
}

TEST_CASE("Output folder: render.json goes in last, so a reader who sees it finds the rest of its set in place",
          "[output]") {
  const fs::path scratch = fresh_temp_dir("raycast_output", "render_json_last");
  const fs::path out = scratch / "out";
  constexpr int kSets = 200;
  write_set(out, "0", {"a.txt", "render.json", "z.txt"});
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int set = 1; set <= kSets; ++set) write_set(out, std::to_string(set), {"a.txt", "render.json", "z.txt"});
    done = true;
  });
  // The set a file belongs to, from its contents "SET:NAME".
  const auto set_of = [&](const char* name) { return std::stoi(read_text(out / name)); };
  int readings = 0, behind = 0;
  while (!done) {
    const int announced = set_of("render.json");
    for (const char* name : {"a.txt", "z.txt"}) behind += set_of(name) < announced;
    ++readings;
  }
  writer.join();
  INFO(readings << " readings");
  CHECK(behind == 0);
  CHECK(set_of("render.json") == kSets);
  fs::remove_all(scratch);
}
