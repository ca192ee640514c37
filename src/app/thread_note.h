// What --threads N becomes, said on stderr when it is not simply N threads with a core each, so
// that a smaller count in render.json or a slower render is no surprise.
#pragma once

#include <optional>
#include <string>

namespace raycast {

// The note for --threads requested (0: not given, no note) when a frame of rows rows runs on
// pass_threads(requested, rows) threads and the machine has cores cores: "--threads 1000: using
// 60 threads, one per row of the image ..., on 2 cores", or for more threads than cores that all
// run, "--threads 8: using 8 threads on 2 cores ...". Nothing when the request is met as asked.
std::optional<std::string> thread_note(int requested, int rows, int cores);

}  // namespace raycast
