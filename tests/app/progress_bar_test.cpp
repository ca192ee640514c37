// ProgressBar's silence: it draws only when enabled, only on a terminal, and only after its first
// second, so that quick runs and redirected output stay clean. Its stderr is a pseudo-terminal
// here, read from the other end. What it draws after a second is not tested: the bar reads the
// real clock, and these tests do not wait for it.
#include <catch2/catch.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "app/progress_bar.h"
#include "core/stopwatch.h"
#include "temp_dir.h"

using namespace raycast;

namespace {

// stderr redirected to fd for as long as it lives, then given back.
class StderrTo {
 public:
  explicit StderrTo(int fd) : saved_(::dup(STDERR_FILENO)) {
    std::fflush(stderr);
    ::dup2(fd, STDERR_FILENO);
  }
  ~StderrTo() {
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  StderrTo(const StderrTo&) = delete;
  StderrTo& operator=(const StderrTo&) = delete;

 private:
  int saved_;
};

// A pseudo-terminal: what the bar writes to the terminal end is read, without waiting, from the
// controlling end.
class PseudoTerminal {
 public:
  PseudoTerminal() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) return;
    const char* name = ::ptsname(master_);
    if (name) terminal_ = ::open(name, O_RDWR | O_NOCTTY);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  }
  ~PseudoTerminal() {
    if (terminal_ >= 0) ::close(terminal_);
    if (master_ >= 0) ::close(master_);
  }
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  bool open() const { return master_ >= 0 && terminal_ >= 0; }
  int terminal() const { return terminal_; }
  std::string written() const {  // everything written so far
    std::string text;
    char buffer[512];
    for (ssize_t n; (n = ::read(master_, buffer, sizeof buffer)) > 0;) text.append(buffer, std::size_t(n));
    return text;
  }

 private:
  int master_ = -1;
  int terminal_ = -1;
};

}  // namespace

TEST_CASE("Progress bar: the pseudo-terminal these tests use shows what is written to it", "[app][progress_bar]") {
  PseudoTerminal pty;
  REQUIRE(pty.open());
  CHECK(::isatty(pty.terminal()));
  {
    const StderrTo redirected(pty.terminal());
    std::fputs("seen", stderr);
  }
  CHECK(pty.written() == "seen");  // so an empty read below means the bar wrote nothing
}

TEST_CASE("Progress bar: disabled, it draws nothing, even on a terminal", "[app][progress_bar]") {
  PseudoTerminal pty;
  REQUIRE(pty.open());
  {
    const StderrTo redirected(pty.terminal());
    ProgressBar bar(false);
    bar.update(0.5, "rendering");
    bar.update(1.0, "rendering");
    bar.finish();
  }
  CHECK(pty.written().empty());
}

TEST_CASE("Progress bar: on stderr that is not a terminal it draws nothing", "[app][progress_bar]") {
  const std::filesystem::path dir = fresh_temp_dir("raycast_progress_bar", "file");
  const std::filesystem::path file = dir / "stderr.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(fd >= 0);
  {
    const StderrTo redirected(fd);
    ProgressBar bar(true);
    bar.update(0.5, "rendering");
  }
  ::close(fd);
  CHECK(std::filesystem::file_size(file) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Progress bar: in its first second it draws nothing, and finishing then clears nothing",
          "[app][progress_bar]") {
  PseudoTerminal pty;
  REQUIRE(pty.open());
  const Stopwatch since_made;
  {
    const StderrTo redirected(pty.terminal());
    ProgressBar bar(true);
    bar.update(0.25, "rendering");
    bar.update(0.75, "rendering");
    bar.finish();
  }  // (and the destructor finishes again)
  const double elapsed_ms = since_made.elapsed_ms();
  const std::string written = pty.written();
  if (elapsed_ms < 900)  // a machine stalled for a second would rightly have drawn
    CHECK(written.empty());
  else
    WARN("the updates came " << elapsed_ms << " ms after the bar was made: not a quick run any more");
}
