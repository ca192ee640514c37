// Runs a piece of work in a child process (fork) with a time limit and an address-space limit,
// and brings back the bytes it produced: a crash, an abort, a hang or an allocation failure in
// the child becomes an IsolatedCallError with a message, never a dead or frozen raycast. Made
// for Assimp, which hangs, crashes and aborts on some broken mesh files (tests/data/broken/).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace raycast {

class IsolatedCallError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IsolationLimits {
  double seconds = 10;                             // wall-clock time the child may take
  std::uint64_t address_space_bytes = 1ull << 32;  // memory it may map beyond what it inherits
};

// Calls work(out) in a child and returns what it left in out. An exception thrown by work
// becomes an IsolatedCallError with the exception's message (std::bad_alloc: the memory limit).
std::string call_isolated(const std::function<void(std::string& out)>& work, const IsolationLimits& limits);

}  // namespace raycast
