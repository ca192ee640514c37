// Ctrl-C during a long run without a window (--time, --fly): the run stops at its next check,
// prints what finished and exits 130, instead of dying silently with hours of passes lost.
#pragma once

#include <atomic>

namespace raycast {

constexpr int kExitInterrupted = 130;  // the shell's 128 + SIGINT, as if the signal had killed us

// Installs a SIGINT handler that only sets the returned flag (lock-free, so safe in a handler);
// a second Ctrl-C kills the process the usual way, for a run that does not look at the flag.
const std::atomic<bool>& interrupt_flag();

}  // namespace raycast
