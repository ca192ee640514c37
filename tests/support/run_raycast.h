// Running the real raycast (or raycast_bench) binary from a test, and reading and writing the text files around it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace raycast {

struct RunResult {
  int status = -1;  // exit status of raycast; -1 if it did not exit normally
  std::string out;  // its stdout
  std::string err;  // its stderr
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

// Runs `BINARY ARGUMENTS` (the arguments already shell-quoted as needed) with no standard input,
// its output caught in files in scratch that are removed again.
inline RunResult run_program(const std::string& binary, const std::string& arguments,
                             const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command =
      "'" + binary + "' " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int raw = std::system(command.c_str());
  RunResult result;
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

inline RunResult run_raycast(const std::string& arguments, const std::filesystem::path& scratch) {
  return run_program(RAYCAST_BINARY, arguments, scratch);
}

}  // namespace raycast
