// Runs a fuzz target's LLVMFuzzerTestOneInput once on each file named, and on every file under
// each folder named, without libFuzzer: the replay of the seed corpus and of every fixture that
// the test command runs in each of its builds, whatever the compiler. Each input is in a heap
// block of exactly its size, as libFuzzer gives it, so that AddressSanitizer sees a read past
// its end. Exit status 1 when nothing was found to replay (a replay of nothing proves nothing).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <vector>

#include "fuzz_target.h"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs_named(int argc, char* argv[]) {
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path named(argv[i]);
    if (fs::is_directory(named)) {
      for (const fs::directory_entry& entry : fs::recursive_directory_iterator(named))
        if (entry.is_regular_file()) inputs.push_back(entry.path());
    } else if (fs::is_regular_file(named)) {
      inputs.push_back(named);
    } else {
      std::fprintf(stderr, "replay: no such file or folder: %s\n", argv[i]);
      std::exit(2);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

}  // namespace

int main(int argc, char* argv[]) {
  const std::vector<fs::path> inputs = inputs_named(argc, argv);
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no inputs (usage: %s FILE_OR_FOLDER...)\n", argv[0]);
    return 1;
  }
  for (const fs::path& input : inputs) {
    std::printf("replay: %s\n", input.c_str());
    std::fflush(stdout);  // the last name printed is the input of a crash
    std::ifstream in(input, std::ios::binary);
    const std::vector<char> contents{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::unique_ptr<std::uint8_t[]> bytes(new std::uint8_t[contents.size()]);
    std::copy(contents.begin(), contents.end(), bytes.get());
    LLVMFuzzerTestOneInput(bytes.get(), contents.size());
  }
  std::printf("replay: %zu inputs, no property failed\n", inputs.size());
  return 0;
}
