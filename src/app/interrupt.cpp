#include "app/interrupt.h"

#include <csignal>

namespace raycast {
namespace {

// A signal handler may touch only lock-free atomics (and volatile sig_atomic_t).
static_assert(std::atomic<bool>::is_always_lock_free);
std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

}  // namespace

const std::atomic<bool>& interrupt_flag() {
  struct sigaction action = {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // the second Ctrl-C finds the default action
  sigaction(SIGINT, &action, nullptr);
  return g_interrupted;
}

}  // namespace raycast
