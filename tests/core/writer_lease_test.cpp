// The writer lease on its own: its name, its temporary names, what it removes when it ends, and
// remove_abandoned_temporaries, which takes only what writers that are gone left behind.
#include <catch2/catch.hpp>

#include <cerrno>
#include <filesystem>
#include <memory>
#include <regex>
#include <set>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/writer_lease.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

bool is_held(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

// The lease a temporary name belongs to: its first 17 characters.
std::string lease_of(const std::string& temporary) { return temporary.substr(0, 17); }

}  // namespace

TEST_CASE("Writer lease: a lease is one held file .raycast- and eight hex digits, gone when the lease ends",
          "[core][writer_lease]") {
  const fs::path scratch = fresh_temp_dir("raycast_lease", "name");
  const OpenFolder folder(scratch);
  std::string lease_name;
  {
    const WriterLease lease(folder.fd(), scratch.string());
    const std::set<std::string> names = names_in(scratch);
    REQUIRE(names.size() == 1);
    lease_name = *names.begin();
    CHECK(std::regex_match(lease_name, std::regex(R"(\.raycast-[0-9a-f]{8})")));
    CHECK(is_held(scratch / lease_name));
  }
  CHECK(names_in(scratch).empty());
  fs::remove_all(scratch);
}

TEST_CASE("Writer lease: temporary names are the lease's, then '-' and the name, or the internal name as it is",
          "[core][writer_lease]") {
  const fs::path scratch = fresh_temp_dir("raycast_lease", "temporary_names");
  const OpenFolder folder(scratch);
  {
    WriterLease lease(folder.fd(), scratch.string());
    const std::string lease_name = *names_in(scratch).begin();
    const std::string image = lease.temporary_name("a.png");
    const std::string record = lease.temporary_name(".set");
    CHECK(image == lease_name + "-a.png");
    CHECK(record == lease_name + ".set");
    write_text(scratch / image, "png");
    write_text(scratch / record, "record");
    write_text(scratch / "a.png", "the user's");
    // Another lease in the same folder has a name of its own.
    const WriterLease other(folder.fd(), scratch.string());
    CHECK(names_in(scratch).size() == 5);
  }  // both end: their files go, the user's stays
  CHECK(names_in(scratch) == std::set<std::string>{"a.png"});
  fs::remove_all(scratch);
}

TEST_CASE("Writer lease: temporaries kept for a journal outlive the lease, until the next writer clears them",
          "[core][writer_lease]") {
  const fs::path scratch = fresh_temp_dir("raycast_lease", "kept");
  const OpenFolder folder(scratch);
  std::string image, record;
  {
    WriterLease lease(folder.fd(), scratch.string());
    image = lease.temporary_name("a.png");
    record = lease.temporary_name(".set");
    write_text(scratch / image, "png");
    write_text(scratch / record, "record");
    lease.keep_temporaries();
  }
  CHECK(names_in(scratch) == std::set<std::string>{image, record});  // the lease itself is gone
  remove_abandoned_temporaries(folder.fd());
  CHECK(names_in(scratch).empty());
  fs::remove_all(scratch);
}

TEST_CASE("Writer lease: the temporaries of a lease still held are never removed, whoever holds it",
          "[core][writer_lease]") {
  const fs::path scratch = fresh_temp_dir("raycast_lease", "held");
  const OpenFolder folder(scratch);
  auto running = std::make_unique<WriterLease>(folder.fd(), scratch.string());
  const std::string running_file = running->temporary_name("a.png");
  write_text(scratch / running_file, "being written");
  // A lease held by another writer (here an open file of its own, as another process's would be).
  write_text(scratch / ".raycast-0000abcd", "");
  write_text(scratch / ".raycast-0000abcd-b.png", "another writer's");
  const int other = ::open((scratch / ".raycast-0000abcd").c_str(), O_RDONLY);
  REQUIRE(other >= 0);
  REQUIRE(::flock(other, LOCK_EX) == 0);
  // A writer that is gone: its lease held by nobody.
  write_text(scratch / ".raycast-0000dead", "");
  write_text(scratch / ".raycast-0000dead-c.png", "left behind");

  remove_abandoned_temporaries(folder.fd());
  CHECK(names_in(scratch) ==
        std::set<std::string>{lease_of(running_file), running_file, ".raycast-0000abcd", ".raycast-0000abcd-b.png"});
  ::close(other);  // the other writer dies
  remove_abandoned_temporaries(folder.fd());
  CHECK(names_in(scratch) == std::set<std::string>{lease_of(running_file), running_file});
  running.reset();
  CHECK(names_in(scratch).empty());
  fs::remove_all(scratch);
}

TEST_CASE("Writer lease: only names of raycast's exact pattern are taken for a gone writer's, and only files",
          "[core][writer_lease]") {
  const fs::path scratch = fresh_temp_dir("raycast_lease", "pattern");
  const OpenFolder folder(scratch);
  const std::set<std::string> users = {
      ".raycast-ABCDEF01-a.png",  // upper-case hex is not raycast's
      ".raycast-12345678x",       // the id followed by neither '-' nor '.'
      ".raycast-1234567",         // seven digits
      ".raycast-g2345678-a.png",  // not hex
      "raycast-12345678-a.png",   // no leading dot
      ".Raycast-12345678-a.png",
  };
  for (const std::string& name : users) write_text(scratch / name, "the user's");
  fs::create_directories(scratch / ".raycast-abcdef01-folder");  // a folder is not a temporary file
  write_text(scratch / ".raycast-12345678-a.png", "a gone writer's, its lease gone too");
  write_text(scratch / ".raycast-12345678.journal", "likewise");

  remove_abandoned_temporaries(folder.fd());
  std::set<std::string> expected = users;
  expected.insert(".raycast-abcdef01-folder");
  CHECK(names_in(scratch) == expected);
  fs::remove_all(scratch);
}
