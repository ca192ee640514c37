// claim_numbered_folder: the window's `p` takes base/NNNN for the first number after every
// numbered folder base holds. (Claims at once from many threads: output_folder_test.cpp.)
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>

#include "core/atomic_file.h"
#include "core/numbered_folder.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

TEST_CASE("Numbered folder: the first claim makes base and the folders above it, then base/0001",
          "[core][numbered_folder]") {
  const fs::path scratch = fresh_temp_dir("raycast_numbered", "first");
  const fs::path base = scratch / "a" / "b" / "out";
  const std::string claimed = claim_numbered_folder(base.string());
  CHECK(claimed == (base / "0001").string());
  CHECK(fs::is_directory(claimed));
  CHECK(fs::is_empty(claimed));
  CHECK(names_in(base) == std::set<std::string>{"0001"});
  fs::remove_all(scratch);
}

TEST_CASE("Numbered folder: the number follows the highest one there, not the count of folders",
          "[core][numbered_folder]") {
  const fs::path scratch = fresh_temp_dir("raycast_numbered", "highest");
  const fs::path base = scratch / "out";
  for (const char* name : {"0003", "0007", "0005"}) fs::create_directories(base / name);
  CHECK(claim_numbered_folder(base.string()) == (base / "0008").string());
  // A gap below the highest is never filled: numbers are not reused.
  fs::remove(base / "0008");
  fs::remove(base / "0007");
  CHECK(claim_numbered_folder(base.string()) == (base / "0006").string());
  CHECK(claim_numbered_folder(base.string()) == (base / "0007").string());
  fs::remove_all(scratch);
}

TEST_CASE("Numbered folder: past 9999 the numbers grow a digit, and longer numbered names count too",
          "[core][numbered_folder]") {
  const fs::path scratch = fresh_temp_dir("raycast_numbered", "wide");
  const fs::path base = scratch / "out";
  fs::create_directories(base / "9999");
  CHECK(claim_numbered_folder(base.string()) == (base / "10000").string());
  fs::create_directories(base / "0123456");  // seven digits, leading zeros: 123456
  CHECK(claim_numbered_folder(base.string()) == (base / "123457").string());
  fs::remove_all(scratch);
}

TEST_CASE("Numbered folder: names that are not four to twelve digits, and files, are not numbered folders",
          "[core][numbered_folder]") {
  const fs::path scratch = fresh_temp_dir("raycast_numbered", "not_numbers");
  const fs::path base = scratch / "out";
  // Each would be taken for a number above 1 by a laxer reader.
  for (const char* name : {"123", "50", "0042a", "-0050", "+0060", "0x10", "0070.bak", " 0080", "1234567890123"})
    fs::create_directories(base / name);
  fs::create_directories(base);
  write_text(base / "0900", "a file, not a folder");
  CHECK(claim_numbered_folder(base.string()) == (base / "0001").string());
  fs::create_directories(base / "999999999999");  // twelve digits: still a number
  CHECK(claim_numbered_folder(base.string()) == (base / "1000000000000").string());
  fs::remove_all(scratch);
}

TEST_CASE("Numbered folder: a base that is a file is a FileError naming it", "[core][numbered_folder]") {
  const fs::path scratch = fresh_temp_dir("raycast_numbered", "file_base");
  write_text(scratch / "out", "a file");
  REQUIRE_THROWS_AS(claim_numbered_folder((scratch / "out").string()), FileError);
  REQUIRE_THROWS_WITH(claim_numbered_folder((scratch / "out").string()),
                      Catch::StartsWith((scratch / "out").string() + ": cannot create the folder: "));
  CHECK(read_text(scratch / "out") == "a file");
  fs::remove_all(scratch);
}
