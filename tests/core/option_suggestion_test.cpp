// "Did you mean ...?": Levenshtein distances worked out by hand, and when a name is near enough.
#include <catch2/catch.hpp>

#include "core/option_suggestion.h"

using namespace raycast;

TEST_CASE("edit_distance: insertions, deletions and substitutions count one each", "[core][suggestion]") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "") == 3);
  CHECK(edit_distance("accel", "accel") == 0);
  CHECK(edit_distance("acel", "accel") == 1);    // one insertion
  CHECK(edit_distance("acccel", "accel") == 1);  // one deletion
  CHECK(edit_distance("axcel", "accel") == 1);   // one substitution
  CHECK(edit_distance("qiuet", "quiet") == 2);   // a swap is two substitutions
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("sitting", "kitten") == 3);
}

TEST_CASE("nearest_name: within max(2, a third of the typed length) edits, the earlier name on a tie",
          "[core][suggestion]") {
  const std::vector<std::string> names = {"--accel", "--size", "--time", "--threads"};
  CHECK(nearest_name("--acel", names) == std::string("--accel"));
  CHECK(nearest_name("--tim", names) == std::string("--time"));
  CHECK(nearest_name("--sizes", names) == std::string("--size"));
  CHECK(nearest_name("--tize", names) == std::string("--size"));  // one edit from --size and from --time
  CHECK_FALSE(nearest_name("--frobnicate", names));
  CHECK_FALSE(nearest_name("--abc", names));                             // 3 edits from --accel, allowed 2
  CHECK(nearest_name("--thredsxx", names) == std::string("--threads"));  // 3 edits, and 10 / 3 = 3 allowed
  CHECK_FALSE(nearest_name("--a", {}));
}

TEST_CASE("unknown_option_message: the suggestion when near, only --help otherwise", "[core][suggestion]") {
  const std::vector<std::string> names = {"--accel", "--quiet"};
  CHECK(unknown_option_message("--acel", names) == "unknown option '--acel' (did you mean --accel? see --help)");
  CHECK(unknown_option_message("--acel=linear", names) ==
        "unknown option '--acel=linear' (did you mean --accel? see --help)");
  CHECK(unknown_option_message("--frobnicate", names) == "unknown option '--frobnicate' (see --help)");
}
