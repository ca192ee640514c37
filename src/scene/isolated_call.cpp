#include "scene/isolated_call.h"
#include "core/sanitizers.h"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

namespace raycast {
namespace {

// The child's answer: a tag byte, then the work's bytes or an error message.
constexpr char kDone = 'D';
constexpr char kFailed = 'F';
// Exit statuses of the child beside 0.
constexpr int kExitFailed = 2;       // the work threw; the message follows the tag
constexpr int kExitOutOfMemory = 3;  // the work could not allocate within the limit
constexpr int kExitWriteFailed = 4;  // the pipe broke (the parent gave up)

// Everything written, retrying interrupted and partial writes; false when the pipe is gone.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    size -= std::size_t(written);
  }
  return true;
}

// The address space this process has mapped now, from /proc/self/statm (pages).
[[maybe_unused]] std::uint64_t mapped_bytes() {
  unsigned long long pages = 0;
  if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(statm, "%llu", &pages) != 1) pages = 0;
    std::fclose(statm);
  }
  return pages * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void run_child(pid_t parent, int fd, const std::function<void(std::string&)>& work,
                            [[maybe_unused]] const IsolationLimits& limits) {
  // The handlers the parent installed for fatal signals (a test framework's, a sanitizer's) are
  // not the child's: it must die of the signal itself, so that the parent can name it.
  for (int fatal : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(fatal, SIG_DFL);
  // The parent enforces the time limit; if the parent itself goes (the window quit during a
  // reload), the child must not read on alone.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kExitWriteFailed);  // it went before the line above
#if !defined(RAYCAST_UNDER_ASAN)
  // The limit counts what the child inherited too, so it is set above what is mapped already.
  // (Not under AddressSanitizer, whose shadow memory needs an unlimited address space; the time
  // limit still holds there.)
  const std::uint64_t limit = mapped_bytes() + limits.address_space_bytes;
  const rlimit address_space{limit, limit};
  ::setrlimit(RLIMIT_AS, &address_space);
#endif
  std::string out(1, kDone);
  int status = 0;
  try {
    work(out);
  } catch (const std::bad_alloc&) {
    // _exit, not exit: the parent's atexit handlers and static objects are not the child's to run.
    ::_exit(kExitOutOfMemory);
  } catch (const std::exception& error) {
    out = std::string(1, kFailed) + error.what();
    status = kExitFailed;
  } catch (...) {
    out = std::string(1, kFailed) + "an unknown error";
    status = kExitFailed;
  }
  if (!write_all(fd, out.data(), out.size())) ::_exit(kExitWriteFailed);
  ::close(fd);
  ::_exit(status);
}

std::string describe_signal(int signal_number) {
  switch (signal_number) {
    case SIGSEGV: return "it crashed (segmentation fault)";
    case SIGBUS: return "it crashed (bus error)";
    case SIGABRT: return "it aborted (a failed assertion in the reader)";
    case SIGFPE: return "it crashed (arithmetic exception)";
    case SIGILL: return "it crashed (illegal instruction)";
    default:
      return std::string("it was killed by signal ") + std::to_string(signal_number) + " (" +
             ::strsignal(signal_number) + ")";
  }
}

}  // namespace

std::string call_isolated(const std::function<void(std::string&)>& work, const IsolationLimits& limits) {
  int pipe_ends[2];
  if (::pipe(pipe_ends) != 0) throw IsolatedCallError(std::string("cannot make a pipe: ") + std::strerror(errno));
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(pipe_ends[0]);
    ::close(pipe_ends[1]);
    throw IsolatedCallError(std::string("cannot start a child process: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(pipe_ends[0]);
    run_child(parent, pipe_ends[1], work, limits);
  }
  ::close(pipe_ends[1]);

  // Read while the child writes (a pipe holds only 64 KB), until it closes its end or time is up.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.seconds));
  std::string received;
  bool timed_out = false;
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd readable{pipe_ends[0], POLLIN, 0};
    const int ready = ::poll(&readable, 1, int(std::min<long long>(left, 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    const ssize_t got = ::read(pipe_ends[0], buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // the child closed its end: done, or dead
    received.append(buffer, std::size_t(got));
  }
  ::close(pipe_ends[0]);
  if (timed_out) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }

  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", limits.seconds);
  if (timed_out) throw IsolatedCallError(std::string("it did not finish within ") + seconds + " s");
  if (WIFSIGNALED(status)) {
    // The kernel kills a process that outgrows its address space only when its stack cannot
    // grow; a SIGKILL we did not send is most likely the machine's out-of-memory killer.
    throw IsolatedCallError(describe_signal(WTERMSIG(status)));
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == kExitOutOfMemory) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.1f GB", double(limits.address_space_bytes) / 1e9);
    throw IsolatedCallError(std::string("it needs more memory than the ") + limit + " it may use");
  }
  if (code == kExitFailed && !received.empty() && received[0] == kFailed) throw IsolatedCallError(received.substr(1));
  if (code != 0 || received.empty() || received[0] != kDone)
    throw IsolatedCallError("it ended without an answer (exit status " + std::to_string(code) + ")");
  received.erase(0, 1);
  return received;
}

}  // namespace raycast
