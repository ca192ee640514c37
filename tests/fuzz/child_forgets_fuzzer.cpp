// Linked into the libFuzzer binaries that load meshes. The mesh loader forks a child for Assimp,
// and the child inherits libFuzzer's death callback: a sanitizer report there would save the
// input as a crash of raycast's process, although that process turns the child's death into a
// MeshError, which is the behaviour under test. So the child forgets the callback. Its sanitizer
// reports still reach the log, where fuzz.sh counts them.
#include <pthread.h>
#include <sanitizer/common_interface_defs.h>

namespace {

void forget_death_callback() { __sanitizer_set_death_callback(nullptr); }

const int kRegistered = pthread_atfork(nullptr, nullptr, forget_death_callback);

}  // namespace
