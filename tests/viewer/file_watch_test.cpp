// The file watch behind the window's reload on save: each way an editor saves is one change,
// reported once the writes have settled; files it does not watch are none. The watch is read at
// the times of a clock the tests step; real time passes only while the kernel delivers events.
#include <catch2/catch.hpp>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include "scene/scene_file.h"
#include "temp_dir.h"
#include "viewer/file_watch.h"

using namespace raycast;
namespace fs = std::filesystem;
using Catch::Contains;
using WatchClock = FileWatch::Clock;
using std::chrono::milliseconds;

namespace {

const WatchClock::time_point kStart = WatchClock::now();

WatchClock::time_point at_ms(int ms) { return kStart + milliseconds(ms); }  // the stepped clock

// A scratch folder of the test's own, removed afterwards.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name) : dir(fs::weakly_canonical(fresh_temp_dir("raycast_watch", name))) {}
  ~Scratch() {
    std::error_code error;
    fs::remove_all(dir, error);
  }
};

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Reads the watch at now until condition holds. The kernel queues an event before the call that
// caused it returns, so this is at once; the loop, up to a generous deadline, only spares the
// test from relying on that. Nothing read at now can have settled yet.
template <typename Condition>
void read_until(FileWatch& watch, WatchClock::time_point now, Condition condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    REQUIRE_FALSE(watch.changed(now));
    if (condition()) return;
    REQUIRE(std::chrono::steady_clock::now() < deadline);
    std::this_thread::sleep_for(milliseconds(1));
  }
}

// Reads the watch at now until it has read an event for a watched file there.
void await_event(FileWatch& watch, WatchClock::time_point now) {
  read_until(watch, now, [&] { return watch.settles_at() == now + FileWatch::kSettle; });
}

// No change for watch in what the test just did. Once witness, which watches the file the test
// wrote last, has seen it, everything before it is queued for watch too: one write queues its
// event for every watcher at once, and in order.
void require_no_change(FileWatch& watch, FileWatch& witness, WatchClock::time_point now) {
  await_event(witness, now);
  CHECK_FALSE(watch.changed(now));
  CHECK_FALSE(watch.settles_at());
  CHECK_FALSE(watch.changed(now + std::chrono::seconds(1)));
}

}  // namespace

TEST_CASE("File watch: a file written in place is one change, reported once the writes have settled", "[watch]") {
  Scratch scratch("in_place");
  const fs::path scene = scratch.dir / "room.scn";
  write_file(scene, "camera 0 0 5 0.5\n");
  FileWatch watch;
  watch.watch({scene.string()});
  REQUIRE(watch.watching());
  REQUIRE(watch.error().empty());
  CHECK_FALSE(watch.changed(at_ms(0)));

  write_file(scene, "camera 0 0 5 0.5\nsphere 0 0 0 1\n");
  await_event(watch, at_ms(10));
  CHECK_FALSE(watch.changed(at_ms(109)));
  CHECK(watch.changed(at_ms(110)));
  CHECK_FALSE(watch.changed(at_ms(111)));
  CHECK_FALSE(watch.changed(at_ms(1000)));
  CHECK_FALSE(watch.settles_at());
}

TEST_CASE("File watch: touching the file, as make's users do to have it read again, is a change", "[watch]") {
  Scratch scratch("touch");
  const fs::path scene = scratch.dir / "room.scn";
  write_file(scene, "scene\n");
  FileWatch watch;
  watch.watch({scene.string()});

  fs::last_write_time(scene, fs::file_time_type::clock::now());
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
}

TEST_CASE("File watch: writes 30 ms apart are one change, reported 100 ms after the last", "[watch]") {
  Scratch scratch("several");
  const fs::path scene = scratch.dir / "room.scn";
  write_file(scene, "");
  FileWatch watch;
  watch.watch({scene.string()});

  for (int write = 0; write < 4; ++write) {
    write_file(scene, "sphere 0 0 0 " + std::to_string(write + 1) + "\n");
    await_event(watch, at_ms(30 * write));
    CHECK_FALSE(watch.changed(at_ms(30 * write + 29)));  // past 100 ms after the first, at the end
  }
  CHECK_FALSE(watch.changed(at_ms(189)));
  CHECK(watch.changed(at_ms(190)));
  CHECK_FALSE(watch.changed(at_ms(500)));
}

TEST_CASE("File watch: a temporary renamed over the file is a change, and the new file is watched", "[watch]") {
  Scratch scratch("rename");
  const fs::path scene = scratch.dir / "room.scn";
  const fs::path temporary = scratch.dir / ".room.scn.tmp";
  write_file(scene, "old\n");
  write_file(temporary, "new\n");
  FileWatch watch;
  watch.watch({scene.string()});

  fs::rename(temporary, scene);
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
  // A watch on the old file would have gone with it.
  write_file(scene, "newer\n");
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
}

TEST_CASE("File watch: a file deleted and created again is a change, and is still watched after", "[watch]") {
  Scratch scratch("recreate");
  const fs::path scene = scratch.dir / "room.scn";
  write_file(scene, "old\n");
  fs::create_directories(scratch.dir / "elsewhere");
  const fs::path elsewhere = scratch.dir / "elsewhere" / "room.scn";
  write_file(elsewhere, "linked\n");
  FileWatch watch;
  watch.watch({scene.string()});

  fs::remove(scene);
  await_event(watch, at_ms(0));
  write_file(scene, "new\n");
  await_event(watch, at_ms(50));  // the new file's events postpone the change
  CHECK_FALSE(watch.changed(at_ms(149)));
  CHECK(watch.changed(at_ms(150)));
  // Linked into place, it is created and never written.
  fs::remove(scene);
  await_event(watch, at_ms(200));
  fs::create_hard_link(elsewhere, scene);
  await_event(watch, at_ms(250));
  CHECK(watch.changed(at_ms(350)));

  write_file(scene, "edited\n");
  await_event(watch, at_ms(400));
  CHECK(watch.changed(at_ms(500)));
}

TEST_CASE("File watch: a file deleted, or renamed away, and not created again is a change", "[watch]") {
  // A change, so that the window reads the scene again and says the file is missing, rather
  // than showing a scene whose file is gone as if nothing had happened.
  Scratch scratch("deleted");
  const fs::path scene = scratch.dir / "room.scn";
  const fs::path mesh = scratch.dir / "room.obj";
  write_file(scene, "scene\n");
  write_file(mesh, "mesh\n");
  FileWatch watch;
  watch.watch({scene.string(), mesh.string()});

  fs::remove(scene);
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
  fs::rename(mesh, scratch.dir / "room.obj~");
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
}

TEST_CASE("File watch: files in the same folder that are not watched are no change", "[watch]") {
  Scratch scratch("others");
  const fs::path scene = scratch.dir / "room.scn";
  write_file(scene, "scene\n");
  FileWatch watch;
  watch.watch({scene.string()});

  // Names that start or end like the watched one, an editor's swap file come and gone, and a
  // backup renamed into place.
  write_file(scratch.dir / "room.sc", "x\n");
  write_file(scratch.dir / "room.scn.swp", "x\n");
  fs::remove(scratch.dir / "room.scn.swp");
  write_file(scratch.dir / "a.tmp", "x\n");
  fs::rename(scratch.dir / "a.tmp", scratch.dir / "room.scn~");
  write_file(scratch.dir / "old_room.scn", "x\n");
  FileWatch witness;
  witness.watch({(scratch.dir / "old_room.scn").string()});
  write_file(scratch.dir / "old_room.scn", "y\n");
  require_no_change(watch, witness, at_ms(0));
}

TEST_CASE("File watch: reading the watched files again is no change, so a reload starts no other", "[watch]") {
  Scratch scratch("reading");
  const fs::path scene = scratch.dir / "room.scn";
  const fs::path mesh = scratch.dir / "room.obj";
  write_file(mesh, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write_file(scene, "camera 0 0 5 0.5\nmesh room.obj 0 0 0 1\n");
  FileWatch watch;
  watch.watch({scene.string(), mesh.string()});

  std::vector<std::string> warnings;
  REQUIRE(load_scene(scene.string(), warnings).triangle_count == 1);
  FileWatch witness;
  witness.watch({(scratch.dir / "witness").string()});
  write_file(scratch.dir / "witness", "x\n");
  require_no_change(watch, witness, at_ms(0));
}

TEST_CASE("File watch: a scene and its mesh in two folders are each seen", "[watch]") {
  Scratch scratch("two_folders");
  fs::create_directories(scratch.dir / "scenes");
  fs::create_directories(scratch.dir / "meshes");
  const fs::path scene = scratch.dir / "scenes" / "room.scn";
  const fs::path mesh = scratch.dir / "meshes" / "bunny.obj";
  write_file(scene, "scene\n");
  write_file(mesh, "mesh\n");
  FileWatch watch;
  watch.watch({scene.string(), mesh.string()});

  write_file(mesh, "mesh, edited\n");
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
  write_file(scene, "scene, edited\n");
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
}

TEST_CASE("File watch: two paths to one folder, through .. and a symbolic link, see both files", "[watch]") {
  Scratch scratch("one_folder");
  fs::create_directories(scratch.dir / "real");
  fs::create_directories(scratch.dir / "other");
  fs::create_directory_symlink("real", scratch.dir / "link");
  const fs::path scene = scratch.dir / "real" / "room.scn";
  const fs::path mesh = scratch.dir / "real" / "room.obj";
  write_file(scene, "scene\n");
  write_file(mesh, "mesh\n");
  FileWatch watch;
  watch.watch(
      {(scratch.dir / "other" / ".." / "real" / "room.scn").string(), (scratch.dir / "link" / "room.obj").string()});
  REQUIRE(watch.error().empty());

  write_file(scene, "scene, edited\n");
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
  write_file(mesh, "mesh, edited\n");
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
}

TEST_CASE("File watch: a file that is a symbolic link is a change when the file it leads to is saved", "[watch]") {
  Scratch scratch("linked_file");
  fs::create_directories(scratch.dir / "scenes");
  fs::create_directories(scratch.dir / "drafts");
  const fs::path target = scratch.dir / "drafts" / "room_v2.scn";
  write_file(target, "scene\n");
  const fs::path scene = scratch.dir / "scenes" / "room.scn";
  fs::create_symlink("../drafts/room_v2.scn", scene);
  FileWatch watch;
  watch.watch({scene.string()});

  write_file(target, "scene, edited in place\n");
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
  write_file(scratch.dir / "drafts" / "room_v2.scn.tmp", "scene, saved whole\n");
  fs::rename(scratch.dir / "drafts" / "room_v2.scn.tmp", target);
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
  // The link itself pointed elsewhere is a change too.
  write_file(scratch.dir / "drafts" / "room_v3.scn", "scene 3\n");
  fs::remove(scene);
  fs::create_symlink("../drafts/room_v3.scn", scene);
  await_event(watch, at_ms(400));
  CHECK(watch.changed(at_ms(500)));
}

TEST_CASE("File watch: watch() with a new set of files stops seeing the old ones", "[watch]") {
  Scratch scratch("new_set");
  fs::create_directories(scratch.dir / "old");
  const fs::path old_scene = scratch.dir / "old" / "room.scn";
  const fs::path old_mesh = scratch.dir / "room.obj";  // its folder stays watched for the new mesh
  const fs::path new_mesh = scratch.dir / "hall.obj";
  FileWatch watch;
  watch.watch({old_scene.string(), old_mesh.string()});
  watch.watch({new_mesh.string()});
  REQUIRE(watch.watching());

  FileWatch witness;
  witness.watch({old_mesh.string()});
  write_file(old_scene, "scene\n");
  write_file(old_mesh, "mesh\n");
  require_no_change(watch, witness, at_ms(0));

  write_file(new_mesh, "mesh\n");
  await_event(watch, at_ms(2000));
  CHECK(watch.changed(at_ms(2100)));
}

TEST_CASE("File watch: watch() again with the same files keeps a save it has not read yet", "[watch]") {
  // As the window does after each reload: a save made while the scene was being read again must
  // still bring the next reload.
  Scratch scratch("same_set");
  const fs::path scene = scratch.dir / "room.scn";
  FileWatch watch;
  watch.watch({scene.string()});
  write_file(scene, "scene\n");
  watch.watch({scene.string()});
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
}

TEST_CASE("File watch: a missing folder is named in error(), and the other files are still watched", "[watch]") {
  Scratch scratch("missing");
  const fs::path scene = scratch.dir / "room.scn";
  FileWatch watch;
  watch.watch({(scratch.dir / "gone" / "room.obj").string(), scene.string()});
  CHECK(watch.watching());
  CHECK_THAT(watch.error(), Contains("'" + (scratch.dir / "gone").string() + "'") && Contains(std::strerror(ENOENT)));

  write_file(scene, "scene\n");  // created: the file need not exist to be watched
  await_event(watch, at_ms(0));
  CHECK(watch.changed(at_ms(100)));
  // Once the folder is there, watching again takes it up.
  fs::create_directories(scratch.dir / "gone");
  watch.watch({(scratch.dir / "gone" / "room.obj").string(), scene.string()});
  CHECK(watch.error().empty());
  write_file(scratch.dir / "gone" / "room.obj", "mesh\n");
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
}

TEST_CASE("File watch: a watched folder removed is a change, and error() says it is no longer watched", "[watch]") {
  Scratch scratch("folder_removed");
  fs::create_directories(scratch.dir / "scenes");
  const fs::path scene = scratch.dir / "scenes" / "room.scn";
  const fs::path mesh = scratch.dir / "room.obj";
  write_file(scene, "scene\n");
  FileWatch watch;
  watch.watch({scene.string(), mesh.string()});

  fs::remove_all(scratch.dir / "scenes");
  read_until(watch, at_ms(0), [&] { return !watch.error().empty(); });
  CHECK_THAT(watch.error(), Contains("'" + (scratch.dir / "scenes").string() + "'") && Contains("gone"));
  CHECK(watch.changed(at_ms(100)));
  CHECK(watch.watching());  // the mesh's folder
  write_file(mesh, "mesh\n");
  await_event(watch, at_ms(200));
  CHECK(watch.changed(at_ms(300)));
}

TEST_CASE("File watch: an overflow of the kernel's queue is a change, since it may have dropped one", "[watch]") {
  std::ifstream limit_file("/proc/sys/fs/inotify/max_queued_events");
  long limit = 0;
  if (!(limit_file >> limit) || limit > 1'000'000) {
    WARN("no overflow to test: fs.inotify.max_queued_events cannot be read or is " << limit);
    return;
  }
  Scratch scratch("overflow");
  const fs::path scene = scratch.dir / "room.scn";
  const fs::path a = scratch.dir / "a";
  const fs::path b = scratch.dir / "b";
  write_file(a, "");
  write_file(b, "");
  FileWatch watch;
  watch.watch({scene.string()});
  // A's and b's times set in turn: an event each (the kernel merges only an event equal to the
  // one before it), none of them for the watched file.
  const auto touch = [&](long count) {
    for (long i = 0; i < count; ++i) fs::last_write_time(i % 2 ? a : b, fs::file_time_type::clock::now());
  };
  touch(100);
  CHECK_FALSE(watch.changed(at_ms(0)));
  CHECK_FALSE(watch.settles_at());
  touch(limit + 10);
  CHECK_FALSE(watch.changed(at_ms(1000)));
  CHECK(watch.settles_at() == at_ms(1000) + FileWatch::kSettle);
  CHECK(watch.changed(at_ms(1100)));
}

TEST_CASE("File watch: without inotify it watches nothing and error() says why", "[watch]") {
  Scratch scratch("no_inotify");
  const fs::path scene = scratch.dir / "room.scn";
  // No descriptor left: the soft limit set to the lowest free one.
  const int lowest_free = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  REQUIRE(lowest_free >= 0);
  ::close(lowest_free);
  rlimit saved{};
  REQUIRE(getrlimit(RLIMIT_NOFILE, &saved) == 0);
  rlimit none = saved;
  none.rlim_cur = rlim_t(lowest_free);
  REQUIRE(setrlimit(RLIMIT_NOFILE, &none) == 0);
  FileWatch watch;
  REQUIRE(setrlimit(RLIMIT_NOFILE, &saved) == 0);

  CHECK(watch.error() == "cannot watch files: inotify_init1: Too many open files");
  watch.watch({scene.string()});
  CHECK_FALSE(watch.watching());
  write_file(scene, "scene\n");
  CHECK_FALSE(watch.changed(at_ms(0)));
  CHECK_FALSE(watch.changed(at_ms(1000)));
  CHECK(watch.error() == "cannot watch files: inotify_init1: Too many open files");
}
