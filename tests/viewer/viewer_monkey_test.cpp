// The monkey: a seeded random stream of 20,000 events (8,000 under TSan) into the window's
// controller, without GL: every key of the key table (Home and End too), drags with both
// buttons, clicks and inspect(x, y) with the inspector on, the wheel, resizes from 1x1 to
// 4000x3000, the scene file rewritten (valid, broken, cut short, deleted) and read again, p,
// t then Esc, b in the middle of passes and builds, and quitting (a new viewer then takes over).
// It must show no escaped exception, no call that blocks longer than 50 ms, no growth of the
// memory in use (at the starting size, the end against event 1,000), and a last frame equal,
// bit for bit, to a fresh render of the same view. Run under ASan+UBSan and TSan as well.
// RAYCAST_MONKEY_SEED=N replays another stream.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <malloc.h>
#include <unistd.h>

#include "core/sanitizers.h"
#include "render/renderer.h"
#include "scene/scene_file.h"
#include "temp_dir.h"
#include "test_scenes.h"
#include "viewer/key_table.h"
#include "viewer/viewer.h"

#ifdef RAYCAST_UNDER_SANITIZER
// The sanitizers' allocator replaces malloc's, and says what it holds here (declared as in
// clang's sanitizer/allocator_interface.h, which GCC does not install).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#define RAYCAST_SANITIZER_ALLOCATOR 1
#endif

using namespace raycast;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// ThreadSanitizer runs the viewer's threads some twenty times slower: fewer events there. Its
// pthread_create also waits until the new thread has started, which on busy cores blocks the
// caller (a job's first start, say) for a hundred milliseconds or more: a limit there that still
// finds a call waiting for a render or a build to end.
#if defined(RAYCAST_UNDER_TSAN)
constexpr int kEvents = 8'000;
constexpr double kBlockLimitMs = 500;
#else
constexpr int kEvents = 20'000;
constexpr double kBlockLimitMs = 50;
#endif
constexpr int kBaselineEvent = 1'000;
constexpr int kStartWidth = 64, kStartHeight = 48;
constexpr std::uint64_t kMegabyte = 1'000'000;

// The scene file's versions as an editor leaves it: two good ones, a typo, and one cut short.
const std::string kSceneA = std::string(kSmallScene) + "cylinder 0 -1 0 0 2 0 0.3\n";
const std::string kSceneB =
    "screen 64 48\ncamera 0.5 0.2 9 0.5\nbrdf 0.7 0.7 0.2 0 0 0 1\nsphere 0 0 0 1.2\n"
    "box -2 -2 -3 4 0.5 1\n";
const std::string kSceneTypo = "screen 64 48\ncamera 0 0 10 0.5\nspehre 0 0 0 1\n";

// The memory the allocator hands out now: what a leak or a growing cache shows in.
std::uint64_t allocated_bytes() {
#ifdef RAYCAST_SANITIZER_ALLOCATOR
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
#endif
}

// This thread's time on a CPU and waiting for one, from the kernel: the rest of a call's wall
// time is time it was blocked (a join, a lock, a sleep), which a loaded machine cannot fake.
struct ThreadTimes {
  double running_ms = 0, waiting_ms = 0;
};
ThreadTimes thread_times() {
  std::ifstream in("/proc/thread-self/schedstat");
  double running_ns = 0, waiting_ns = 0;
  in >> running_ns >> waiting_ns;
  return {running_ns / 1e6, waiting_ns / 1e6};
}

class Monkey {
 public:
  explicit Monkey(unsigned seed)
      : dir_(fresh_temp_dir("raycast_monkey", std::to_string(seed))), scene_path_(dir_ / "monkey.scn"), random_(seed) {
    std::ofstream(scene_path_) << kSceneA;
    make_viewer();
  }
  ~Monkey() {
    viewer_.reset();
    fs::remove_all(dir_);
  }

  void run_event(int index) {
    index_ = index;
    const int pick = uniform(0, 99);
    if (pick < 30)
      press_random_key();
    else if (pick < 34)
      press('p');
    else if (pick < 35)
      press('t');
    else if (pick < 37)
      press('b');
    else if (pick < 46)
      drag();
    else if (pick < 49)
      click();
    else if (pick < 50)
      call("inspect", [&] { viewer_->inspect(uniform(-5, width_ + 5), uniform(-5, height_ + 5)); });
    else if (pick < 56)
      call("wheel", [&] { viewer_->wheel(uniform(-3, 3), uniform(-5, width_ + 5), uniform(-5, height_ + 5)); });
    else if (pick < 61)
      resize(uniform(1, 4000), uniform(1, 3000));
    else if (pick < 66)
      edit_scene();
    else if (pick < 67)
      memory_ = kMegabyte * std::uint64_t(uniform(1, 400));  // the memory left, as the render size sees it
    else if (pick < 69)
      call("view", [&] { viewer_->view(); });
    else
      tick(std::chrono::milliseconds(uniform(0, 8) == 0 ? uniform(150, 500) : uniform(0, 40)));
    if (esc_in_ > 0 && --esc_in_ == 0) press(27);  // t, then a cancel a few events later
    if (uniform(0, 3) == 0) std::this_thread::sleep_for(std::chrono::microseconds(uniform(0, 1500)));
    if (viewer_->quitting()) restart();
  }

  // Back at the starting size with memory to spare, everything settled and the frame complete,
  // after a frame with each accelerator: what is built and kept is then the same whenever this
  // runs, and memory measured here can be compared.
  void settle_at_start_size() {
    memory_ = 4'000 * kMegabyte;
    resize(kStartWidth, kStartHeight);
    std::ofstream(scene_path_) << kSceneA;  // the same scene each time, read again
    press('r');
    // The same view too: the cost mode keeps a cost buffer, v the boxes' lines, h the help.
    if (viewer_->state().mode != ImageMode::kDiffuse) press('1');
    if (viewer_->state().show_boxes) press('v');
    if (viewer_->state().help) press('h');
    if (viewer_->state().inspecting) press('i');
    for (std::size_t kind = 0; kind <= accel_table().size(); ++kind) {
      if (kind > 0) press('b');
      settle();
    }
  }

  // What the viewer holds, settled at the starting size: the memory in use with it, less that
  // once it is gone. A new viewer then goes on. (The process's own total also moves for reasons
  // outside the viewer, a few bytes an event: libraries' caches, the allocator's per-thread state.)
  std::uint64_t viewer_bytes() {
    settle_at_start_size();
    const std::uint64_t with = allocated_bytes();
    viewer_.reset();
    const std::uint64_t without = allocated_bytes();
    make_viewer();
    return with > without ? with - without : 0;
  }

  const Viewer& viewer() const { return *viewer_; }
  double worst_blocked_ms() const { return worst_blocked_ms_; }
  const std::string& worst_call() const { return worst_call_; }
  double worst_wall_ms() const { return worst_wall_ms_; }
  double worst_view_ms() const { return worst_view_ms_; }
  int restarts() const { return restarts_; }
  std::string recent() const {
    std::string text = "\nthe last events:";
    for (const std::string& event : recent_) text += "\n  " + event;
    return text;
  }

 private:
  int uniform(int low, int high) { return std::uniform_int_distribution<int>(low, high)(random_); }

  void settle() {
    const auto deadline = std::chrono::steady_clock::now() + 300s;
    while (!(viewer_->idle() && viewer_->frame_complete())) {
      if (viewer_->idle()) press('w');  // a cancelled frame: a camera key renders a new one
      tick(5ms);
      std::this_thread::sleep_for(1ms);
      if (std::chrono::steady_clock::now() > deadline) FAIL("the viewer did not settle within 300 s" << recent());
    }
    call("view", [&] { viewer_->view(); });  // as the window draws the frame: its picture is made at this size
  }

  void make_viewer() {
    ViewerSettings settings;
    settings.width = kStartWidth;
    settings.height = kStartHeight;
    settings.threads = 2;
    settings.quiet = true;
    settings.write_dir = (dir_ / "out").string();
    settings.accel = accel_table()[std::size_t(uniform(0, int(accel_table().size()) - 1))].kind;
    ViewerHooks hooks;
    hooks.memory = [this] { return std::optional<MemoryAvailable>(MemoryAvailable{memory_, "the monkey"}); };
    std::vector<std::string> warnings;
    Scene scene;
    try {
      scene = load_scene(scene_path_.string(), warnings);
    } catch (const SceneError&) {  // the file is broken or gone right now: start from the good one
      std::ofstream(scene_path_) << kSceneA;
      scene = load_scene(scene_path_.string(), warnings);
    }
    viewer_ = std::make_unique<Viewer>(std::move(scene), settings, hooks);
    viewer_->set_max_texture_side(2048);  // llvmpipe's is 16384: a smaller one shrinks more of the resizes
    width_ = kStartWidth;
    height_ = kStartHeight;
  }

  // q, or Esc when nothing ran: the window would close. stop() must not hang; a new one starts.
  void restart() {
    ++restarts_;
    call("stop", [&] { CHECK(viewer_->stop(15)); });
    viewer_.reset();
    make_viewer();
  }

  template <typename Fn>
  void call(const std::string& what, Fn fn) {
    std::ostringstream event;
    event << index_ << ": " << what << " (stage " << stage_name(viewer_->schedule().stage()) << ")";
    recent_.push_back(event.str());
    if (recent_.size() > 25) recent_.pop_front();
    const ThreadTimes before = thread_times();
    const auto start = std::chrono::steady_clock::now();
    fn();
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const ThreadTimes after = thread_times();
    const double blocked_ms = wall_ms - (after.running_ms - before.running_ms) - (after.waiting_ms - before.waiting_ms);
    // view() is the display's, not an input method: reported apart (it converts the picture).
    if (what == "view") worst_view_ms_ = std::max(worst_view_ms_, blocked_ms);
    if (what != "stop" && what != "view" && blocked_ms > worst_blocked_ms_) {
      worst_blocked_ms_ = blocked_ms;
      worst_call_ = event.str();
    }
    if (what != "stop" && what != "view") worst_wall_ms_ = std::max(worst_wall_ms_, wall_ms);
    if (viewer_ && viewer_->internal_errors() > 0)
      FAIL("an exception escaped into the viewer at " << event.str() << recent());
  }

  void press(KeyCode key) {
    call("key " + key_name(key), [&] { viewer_->key(key); });
  }

  void press_random_key() {
    static const std::vector<KeyCode> codes = bound_key_codes();
    KeyCode key = codes[std::size_t(uniform(0, int(codes.size()) - 1))];
    if ((key == 'q' || key == 27) && uniform(0, 30) != 0) key = 'v';  // quitting now and then, not a third of the time
    if (key == 't') esc_in_ = uniform(1, 20);
    if (key < 128 && std::isalpha(key) && uniform(0, 4) == 0) key = std::toupper(key);
    if (uniform(0, 40) == 0) key = uniform(0, 255);  // anything a keyboard sends
    press(key);
  }

  // A left press and release within kClickRadius, which picks a pixel with the inspector on
  // (turned on first, half the time it is off).
  void click() {
    if (!viewer_->state().inspecting && uniform(0, 1) == 0) press('i');
    int x = uniform(-5, width_ + 5), y = uniform(-5, height_ + 5);
    call("left down", [&] { viewer_->button(MouseButton::kLeft, true, x, y); });
    if (uniform(0, 1) == 0) {
      x += uniform(-kClickRadius, kClickRadius) / 2;
      y += uniform(-kClickRadius, kClickRadius) / 2;
      call("motion", [&] { viewer_->motion(x, y); });
    }
    call("left up", [&] { viewer_->button(MouseButton::kLeft, false, x, y); });
  }

  void drag() {
    const MouseButton button = uniform(0, 2) == 0 ? MouseButton::kRight : MouseButton::kLeft;
    const std::string name = button == MouseButton::kRight ? "right" : "left";
    int x = uniform(-10, width_ + 10), y = uniform(-10, height_ + 10);
    call(name + " down", [&] { viewer_->button(button, true, x, y); });
    for (int moves = uniform(0, 12); moves > 0; --moves) {
      x += uniform(-30, 30);
      y += uniform(-30, 30);
      call("motion", [&] { viewer_->motion(x, y); });
      if (uniform(0, 2) == 0) tick(std::chrono::milliseconds(uniform(0, 30)));
    }
    call(name + " up", [&] { viewer_->button(button, false, x, y); });
  }

  void resize(int width, int height) {
    call("resize " + std::to_string(width) + "x" + std::to_string(height), [&] {
      const std::optional<ImageSize> shrunk = viewer_->resize(width, height);
      width_ = shrunk ? shrunk->width : width;
      height_ = shrunk ? shrunk->height : height;
      if (shrunk) viewer_->resize(shrunk->width, shrunk->height);  // the reshape the window makes
    });
  }

  void tick(std::chrono::milliseconds step) {
    now_ += step;
    call("tick", [&] { viewer_->tick(now_); });
  }

  // What an editor does to the file, then sometimes r.
  void edit_scene() {
    const int version = uniform(0, 4);
    if (version == 0) std::ofstream(scene_path_) << kSceneA;
    if (version == 1) std::ofstream(scene_path_) << kSceneB;
    if (version == 2) std::ofstream(scene_path_) << kSceneTypo;
    if (version == 3) std::ofstream(scene_path_) << kSceneA.substr(0, std::size_t(uniform(0, int(kSceneA.size()))));
    if (version == 4) fs::remove(scene_path_);
    if (uniform(0, 1) == 0) press('r');
  }

  fs::path dir_, scene_path_;
  std::mt19937 random_;
  std::unique_ptr<Viewer> viewer_;
  Clock::time_point now_{};
  std::uint64_t memory_ = 200 * kMegabyte;
  int width_ = kStartWidth, height_ = kStartHeight;
  int index_ = 0;
  int esc_in_ = 0;
  int restarts_ = 0;
  double worst_blocked_ms_ = 0, worst_wall_ms_ = 0, worst_view_ms_ = 0;
  std::string worst_call_;
  std::deque<std::string> recent_;
};

unsigned monkey_seed() {
  const char* seed = std::getenv("RAYCAST_MONKEY_SEED");
  return seed ? unsigned(std::strtoul(seed, nullptr, 10)) : 20261216u;
}

// stdout and stderr into a file for the while: the viewer prints a line for many of the events
// (the file stays where a sanitizer's report ends the process).
struct OutputToFile {
  explicit OutputToFile(const fs::path& path) {
    std::fflush(nullptr);
    const int file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    for (int stream : {STDOUT_FILENO, STDERR_FILENO}) {
      saved[stream] = ::dup(stream);
      ::dup2(file, stream);
    }
    ::close(file);
  }
  ~OutputToFile() {
    std::fflush(nullptr);
    for (int stream : {STDOUT_FILENO, STDERR_FILENO}) {
      ::dup2(saved[stream], stream);
      ::close(saved[stream]);
    }
  }
  int saved[3] = {-1, -1, -1};
};

}  // namespace

TEST_CASE(
    "Viewer monkey: 20,000 random events (8,000 under TSan), "
    "no escaped error, no blocking, no growth, an exact last frame",
    "[viewer][monkey]") {
  const unsigned seed = monkey_seed();
  INFO("seed " << seed << " (RAYCAST_MONKEY_SEED replays it)");
  const fs::path log = fs::temp_directory_path() / ("raycast_monkey_output_" + std::to_string(::getpid()) + ".txt");
  std::printf("monkey: seed %u; the viewer's output goes to %s\n", seed, log.c_str());
  std::uint64_t baseline = 0, final_bytes = 0;
  {
    std::optional<OutputToFile> quiet(std::in_place, log);
    Monkey monkey(seed);
    for (int event = 0; event < kEvents; ++event) {
      monkey.run_event(event);
      if (event + 1 == kBaselineEvent) baseline = monkey.viewer_bytes();
    }
    monkey.settle_at_start_size();
    quiet.reset();  // Catch reports a failed check on stdout, which the log would take away

    {  // The last frame against a fresh render of the same view, scene and accelerator.
      const Viewer& viewer = monkey.viewer();
      const Frame shown = viewer.frame();
      const BuiltAccelerator fresh = build_accelerator(viewer.state().accel, viewer.scene().shapes);
      Frame expected;
      const RenderStats stats = render(viewer.scene(), viewer.state().camera, *fresh.structure,
                                       viewer.render_size().width, viewer.render_size().height, expected);
      REQUIRE_FALSE(stats.cancelled);
      INFO("accelerator " << accel_name(viewer.state().accel) << ", " << shown.width << "x" << shown.height);
      REQUIRE(shown.width == expected.width);
      REQUIRE(shown.height == expected.height);
      CHECK(shown.hit == expected.hit);
      CHECK(shown.depth == expected.depth);
      CHECK(shown.diffuse == expected.diffuse);
      CHECK(shown.normal == expected.normal);
    }
    final_bytes = monkey.viewer_bytes();  // the long-lived viewer's, then a new one's

    std::printf(
        "monkey: %d events, %d restarts, worst blocked %.1f ms (%s), worst wall %.1f ms, view() blocked at "
        "most %.1f ms\n",
        kEvents, monkey.restarts(), monkey.worst_blocked_ms(), monkey.worst_call().c_str(), monkey.worst_wall_ms(),
        monkey.worst_view_ms());
    INFO("the worst call: " << monkey.worst_call() << monkey.recent());
    CHECK(monkey.worst_blocked_ms() < kBlockLimitMs);
  }
  std::printf("the viewer's memory in use at 64x48: %.3f MB after event %d, %.3f MB at the end\n", baseline / 1e6,
              kBaselineEvent, final_bytes / 1e6);
  fs::remove(log);
  CHECK(double(final_bytes) <= 1.2 * double(baseline));
}
