// The real raycast binary as a child process that a test can signal while it runs, its stderr
// on a pseudo-terminal (so that the progress bar, which draws only on a terminal, is drawn and
// read back) and its stdout in a file.
#pragma once

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "run_raycast.h"

namespace raycast {

class SpawnedProgram {
 public:
  // Starts binary with arguments (each one word, no shell) in folder cwd.
  SpawnedProgram(const std::string& binary, const std::vector<std::string>& arguments, const std::filesystem::path& cwd)
      : stdout_path_(cwd / "spawned_stdout.txt") {
    terminal_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (terminal_ < 0 || grantpt(terminal_) != 0 || unlockpt(terminal_) != 0) return;
    const std::string follower = ptsname(terminal_);
    pid_ = fork();
    if (pid_ == 0) {
      const int err = open(follower.c_str(), O_RDWR | O_NOCTTY);
      const int out = open(stdout_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = open("/dev/null", O_RDONLY);
      if (err < 0 || out < 0 || in < 0 || chdir(cwd.c_str()) != 0) _exit(127);
      dup2(in, 0);
      dup2(out, 1);
      dup2(err, 2);
      std::vector<char*> argv{const_cast<char*>(binary.c_str())};
      for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
  }
  ~SpawnedProgram() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (terminal_ >= 0) close(terminal_);
    std::filesystem::remove(stdout_path_);
  }
  SpawnedProgram(const SpawnedProgram&) = delete;
  SpawnedProgram& operator=(const SpawnedProgram&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

  // Reads the terminal until its text holds needle or seconds pass; whether it does.
  bool wait_for_terminal_text(const std::string& needle, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (terminal_text_.find(needle) == std::string::npos) {
      if (std::chrono::steady_clock::now() > deadline || !read_terminal(50)) return false;
    }
    return true;
  }

  // The same for a regular expression (ECMAScript).
  bool wait_for_terminal_match(const std::string& pattern, double seconds) {
    const std::regex wanted(pattern);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!std::regex_search(terminal_text_, wanted)) {
      if (std::chrono::steady_clock::now() > deadline || !read_terminal(50)) return false;
    }
    return true;
  }

  // Waits up to seconds for the exit (reading the terminal meanwhile, so that the child never
  // blocks writing to it); its exit status, or -1 if it did not exit normally in time.
  int wait_exit(double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int raw = 0;
    while (waitpid(pid_, &raw, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > deadline) return -1;
      if (!read_terminal(20)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    exited_ = true;
    while (read_terminal(0)) {
    }
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

  const std::string& terminal_text() const { return terminal_text_; }  // everything written to stderr so far
  std::string stdout_text() const { return read_text(stdout_path_); }

 private:
  // Reads what the terminal holds, waiting up to timeout_ms; false once nothing more can come.
  bool read_terminal(int timeout_ms) {
    pollfd ready{terminal_, POLLIN, 0};
    if (poll(&ready, 1, timeout_ms) <= 0) return timeout_ms > 0;  // nothing yet, or nothing more
    char buffer[4096];
    const ssize_t got = read(terminal_, buffer, sizeof buffer);
    if (got <= 0) return false;  // EIO: every writer has closed its end
    terminal_text_.append(buffer, std::size_t(got));
    return true;
  }

  std::filesystem::path stdout_path_;
  int terminal_ = -1;  // the pseudo-terminal's controlling side
  pid_t pid_ = -1;
  bool exited_ = false;
  std::string terminal_text_;
};

}  // namespace raycast
