#include "app/thread_note.h"

#include "render/renderer.h"

namespace raycast {

std::optional<std::string> thread_note(int requested, int rows, int cores) {
  if (requested <= 0) return std::nullopt;
  const int used = pass_threads(requested, rows);
  const std::string start = "--threads " + std::to_string(requested) + ": using " + std::to_string(used) +
                            (used == 1 ? " thread" : " threads");
  const std::string on_cores = " on " + std::to_string(cores) + (cores == 1 ? " core" : " cores");
  if (used < requested)
    return start + ", one per row of the image (a thread's smallest share of a frame is a row; the window's " +
           "previews have fewer rows and so fewer threads)," + on_cores;
  if (requested > cores) return start + on_cores + " (threads beyond the cores take turns and render no faster)";
  return std::nullopt;
}

}  // namespace raycast
