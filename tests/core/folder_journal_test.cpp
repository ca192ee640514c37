// The folder journal on its own: its text and the set record's read back as written, a damaged
// one is never taken for whole, a file counts as raycast's only while it is the very file
// recorded, and roll_forward carries a journal out without touching what raycast did not write.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/folder_journal.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

// Writes bytes to folder/name and describes the file as written, recorded under recorded_name.
WrittenFile write_described(const fs::path& folder, const std::string& name, const std::string& bytes,
                            const std::string& recorded_name) {
  write_text(folder / name, bytes);
  const int fd = ::open((folder / name).c_str(), O_RDONLY);
  REQUIRE(fd >= 0);
  const WrittenFile file = describe_written(fd, recorded_name);
  ::close(fd);
  return file;
}

bool same(const WrittenFile& a, const WrittenFile& b) {
  return a.name == b.name && a.inode == b.inode && a.size == b.size && a.mtime_ns == b.mtime_ns;
}

FolderJournal sample_journal() {
  FolderJournal journal;
  journal.renames.push_back({".raycast-0123abcd-a.png", {"a.png", 12345, 678, 1700000000123456789}});
  journal.renames.push_back({".raycast-0123abcd.set", {kSetRecordFileName, 12346, 90, -5}});
  journal.previous.push_back({"a.png", 999, 1, 0});
  journal.previous.push_back({"old.txt", 18446744073709551615ull, 0, 42});
  return journal;
}

}  // namespace

TEST_CASE("Folder journal: a journal's text reads back as the same renames and previous set",
          "[core][folder_journal]") {
  const FolderJournal journal = sample_journal();
  const std::string text = journal_text(journal);
  CHECK(text ==
        "raycast-journal 1\n"
        "rename .raycast-0123abcd-a.png a.png 12345 678 1700000000123456789\n"
        "rename .raycast-0123abcd.set .raycast-set 12346 90 -5\n"
        "previous a.png 999 1 0\n"
        "previous old.txt 18446744073709551615 0 42\n"
        "end\n");
  const std::optional<FolderJournal> parsed = parse_journal(text);
  REQUIRE(parsed);
  REQUIRE(parsed->renames.size() == 2);
  REQUIRE(parsed->previous.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(parsed->renames[i].from == journal.renames[i].from);
    CHECK(same(parsed->renames[i].to, journal.renames[i].to));
    CHECK(same(parsed->previous[i], journal.previous[i]));
  }
  const std::optional<FolderJournal> empty = parse_journal(journal_text(FolderJournal{}));
  REQUIRE(empty);
  CHECK((empty->renames.empty() && empty->previous.empty()));
}

TEST_CASE("Folder journal: a journal cut short anywhere, of another version or with an unknown line, is not one",
          "[core][folder_journal]") {
  const std::string text = journal_text(sample_journal());
  // Every cut before the final "end" (the last newline alone may go: "end" is then still read).
  for (std::size_t cut = 0; cut + 1 < text.size(); ++cut) {
    INFO("cut after " << cut << " bytes");
    CHECK_FALSE(parse_journal(text.substr(0, cut)));
  }
  CHECK(parse_journal(text.substr(0, text.size() - 1)));
  CHECK_FALSE(parse_journal("raycast-journal 2\nend\n"));
  CHECK_FALSE(parse_journal("raycast-journal 1\nremove a.png 1 2 3\nend\n"));
  CHECK_FALSE(parse_journal("raycast-journal 1\nrename .t a.png 1 2\nend\n"));      // a field missing
  CHECK_FALSE(parse_journal("raycast-journal 1\nprevious a.png one 2 3\nend\n"));   // not a number
  CHECK_FALSE(parse_journal("raycast-journal 1\nrename .t a.png 1 2 3\n\nend\n"));  // a blank line
}

TEST_CASE("Folder journal: the set record reads back as written, and a damaged or missing one as empty",
          "[core][folder_journal]") {
  const fs::path scratch = fresh_temp_dir("raycast_journal", "set_record");
  const OpenFolder folder(scratch);
  CHECK(read_set_record(folder.fd()).empty());  // none yet
  const SetRecord record = {{"a.png", 11, 22, 33}, {"render.json", 44, 55, 66}};
  const std::string text = set_record_text(record);
  CHECK(text == "raycast-set 1\na.png 11 22 33\nrender.json 44 55 66\n");
  write_text(scratch / kSetRecordFileName, text);
  const SetRecord read = read_set_record(folder.fd());
  REQUIRE(read.size() == 2);
  CHECK(same(read[0], record[0]));
  CHECK(same(read[1], record[1]));

  for (const std::string& damaged :
       {std::string("raycast-set 2\na.png 11 22 33\n"), std::string("raycast-set 1\na.png 11 22\n"),
        std::string("a.png 11 22 33\n"), text + "render.json 44 x 66\n"}) {
    INFO(damaged);
    write_text(scratch / kSetRecordFileName, damaged);
    CHECK(read_set_record(folder.fd()).empty());
  }
  fs::remove_all(scratch);
}

TEST_CASE("Folder journal: a file is unchanged only while it is the very file described: same inode, size and time",
          "[core][folder_journal]") {
  const fs::path scratch = fresh_temp_dir("raycast_journal", "unchanged");
  const OpenFolder folder(scratch);
  const WrittenFile file = write_described(scratch, "a.txt", "12345", "a.txt");
  struct stat status;
  REQUIRE(::stat((scratch / "a.txt").c_str(), &status) == 0);
  CHECK(file.name == "a.txt");
  CHECK(file.inode == std::uint64_t(status.st_ino));
  CHECK(file.size == 5);
  CHECK(is_unchanged(folder.fd(), file));

  SECTION("its time changed, the bytes kept") {
    const timespec times[2] = {{0, UTIME_OMIT}, {1000000000, 5}};
    REQUIRE(::utimensat(AT_FDCWD, (scratch / "a.txt").c_str(), times, 0) == 0);
    CHECK_FALSE(is_unchanged(folder.fd(), file));
  }
  SECTION("grown") {
    std::ofstream(scratch / "a.txt", std::ios::app) << "6";
    CHECK_FALSE(is_unchanged(folder.fd(), file));
  }
  SECTION("replaced by another file") {
    write_text(scratch / "b.txt", "12345");
    fs::rename(scratch / "b.txt", scratch / "a.txt");
    CHECK_FALSE(is_unchanged(folder.fd(), file));
  }
  SECTION("removed, or a folder in its place") {
    fs::remove(scratch / "a.txt");
    CHECK_FALSE(is_unchanged(folder.fd(), file));
    fs::create_directory(scratch / "a.txt");
    CHECK_FALSE(is_unchanged(folder.fd(), file));
  }
  SECTION("renamed: the same file under another name is not the file at the recorded name") {
    fs::rename(scratch / "a.txt", scratch / "c.txt");
    CHECK_FALSE(is_unchanged(folder.fd(), file));
    WrittenFile renamed = file;
    renamed.name = "c.txt";
    CHECK(is_unchanged(folder.fd(), renamed));  // a rename keeps inode, size and time
  }
  fs::remove_all(scratch);
}

TEST_CASE("Folder journal: roll_forward moves the new files in, removes the old set's others and the journal",
          "[core][folder_journal]") {
  const fs::path scratch = fresh_temp_dir("raycast_journal", "roll_forward");
  const OpenFolder folder(scratch);
  // The previous set: a.txt and gone.txt, as recorded; notes.txt is the user's.
  const WrittenFile old_a = write_described(scratch, "a.txt", "old a", "a.txt");
  const WrittenFile old_gone = write_described(scratch, "gone.txt", "old gone", "gone.txt");
  write_text(scratch / kSetRecordFileName, set_record_text({old_a, old_gone}));
  write_text(scratch / "notes.txt", "the user's");
  // The new set, under temporary names: a.txt and new.txt, then its set record.
  FolderJournal journal;
  journal.renames.push_back({".t-a", write_described(scratch, ".t-a", "new a", "a.txt")});
  journal.renames.push_back({".t-new", write_described(scratch, ".t-new", "new new", "new.txt")});
  const SetRecord record = {journal.renames[0].to, journal.renames[1].to};
  journal.renames.push_back(
      {".t-set", write_described(scratch, ".t-set", set_record_text(record), kSetRecordFileName)});
  journal.previous = read_set_record(folder.fd());
  REQUIRE(journal.previous.size() == 2);
  write_text(scratch / kJournalFileName, journal_text(journal));

  CHECK(roll_forward(folder.fd(), scratch.string()).empty());
  CHECK(names_in(scratch) == std::set<std::string>{"a.txt", "new.txt", "notes.txt", kSetRecordFileName});
  CHECK(read_text(scratch / "a.txt") == "new a");
  CHECK(read_text(scratch / "new.txt") == "new new");
  CHECK(read_text(scratch / "notes.txt") == "the user's");
  const SetRecord now = read_set_record(folder.fd());
  REQUIRE(now.size() == 2);
  CHECK(is_unchanged(folder.fd(), now[0]));
  CHECK(is_unchanged(folder.fd(), now[1]));
  // Carried out once, it is gone: a second call finds nothing to do and changes nothing.
  CHECK(roll_forward(folder.fd(), scratch.string()).empty());
  CHECK(names_in(scratch) == std::set<std::string>{"a.txt", "new.txt", "notes.txt", kSetRecordFileName});
  fs::remove_all(scratch);
}

TEST_CASE("Folder journal: a file the user put at a new file's name meanwhile is kept and named, the new one dropped",
          "[core][folder_journal]") {
  const fs::path scratch = fresh_temp_dir("raycast_journal", "kept");
  const OpenFolder folder(scratch);
  const WrittenFile old_a = write_described(scratch, "a.txt", "old a", "a.txt");
  const WrittenFile old_b = write_described(scratch, "b.txt", "old b", "b.txt");
  FolderJournal journal;
  journal.renames.push_back({".t-a", write_described(scratch, ".t-a", "new a", "a.txt")});
  journal.renames.push_back({".t-b", write_described(scratch, ".t-b", "new b", "b.txt")});
  journal.previous = {old_a, old_b};
  write_text(scratch / kJournalFileName, journal_text(journal));
  // The user replaced a.txt after raycast recorded it.
  write_text(scratch / "mine", "the user's a.txt");
  fs::rename(scratch / "mine", scratch / "a.txt");

  CHECK(roll_forward(folder.fd(), scratch.string()) == std::vector<std::string>{"a.txt"});
  CHECK(read_text(scratch / "a.txt") == "the user's a.txt");
  CHECK(read_text(scratch / "b.txt") == "new b");
  CHECK(names_in(scratch) == std::set<std::string>{"a.txt", "b.txt"});
  fs::remove_all(scratch);
}

TEST_CASE("Folder journal: a journal that cannot be read is a FileError naming it, and is left for a later raycast",
          "[core][folder_journal]") {
  const fs::path scratch = fresh_temp_dir("raycast_journal", "unreadable");
  const OpenFolder folder(scratch);
  write_text(scratch / kJournalFileName, "raycast-journal 1\nrename .t a.txt 1 2 3\n");  // cut short
  write_text(scratch / ".t", "new");
  REQUIRE_THROWS_AS(roll_forward(folder.fd(), "shown/out"), FileError);
  REQUIRE_THROWS_WITH(roll_forward(folder.fd(), "shown/out"),
                      Catch::StartsWith("shown/out/.raycast-journal: is not a journal this raycast can read"));
  CHECK(names_in(scratch) == std::set<std::string>{kJournalFileName, ".t"});
  fs::remove_all(scratch);
}
