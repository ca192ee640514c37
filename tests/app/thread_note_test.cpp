// --threads N, honestly: a frame runs on at most one thread per row, and the note on stderr says
// so, or that more threads than cores take turns. The expected counts are worked out by hand.
#include <catch2/catch.hpp>

#include "app/thread_note.h"
#include "render/renderer.h"

using namespace raycast;

TEST_CASE("Threads: a pass runs on the threads asked for, but on no more than its rows", "[render][threads]") {
  CHECK(pass_threads(1000, 60) == 60);
  CHECK(pass_threads(3, 60) == 3);
  CHECK(pass_threads(60, 60) == 60);
  CHECK(pass_threads(5, 0) == 1);  // an empty pass still has its one thread
  CHECK(pass_threads(0, 100000) == resolve_thread_count(0));
}

TEST_CASE("Threads: --threads N is noted when fewer run, or when N is more than the cores", "[app][threads]") {
  CHECK_FALSE(thread_note(0, 60, 2));  // not given: one per core, nothing to say
  CHECK_FALSE(thread_note(2, 60, 2));
  CHECK_FALSE(thread_note(1, 60, 8));
  const std::optional<std::string> rows = thread_note(1000, 60, 2);  // an 80x60 image has 60 rows
  REQUIRE(rows);
  CHECK_THAT(*rows, Catch::StartsWith("--threads 1000: using 60 threads, one per row of the image") &&
                        Catch::EndsWith(", on 2 cores"));
  const std::optional<std::string> cores = thread_note(8, 300, 2);
  REQUIRE(cores);
  CHECK_THAT(*cores, Catch::StartsWith("--threads 8: using 8 threads on 2 cores (threads beyond the cores take turns"));
  CHECK(thread_note(3, 1, 1) ==
        std::optional<std::string>("--threads 3: using 1 thread, one per row of the image (a thread's smallest share "
                                   "of a frame is a row; the window's previews have fewer rows and so fewer threads), "
                                   "on 1 core"));
}
