#!/usr/bin/env bash
# report/current_release_build, which lets report/generate --tiny use build/, on a toy project
# with the same two targets: it says yes only to a Release build of this source folder whose
# binaries have nothing to rebuild, and names the reason otherwise.
#
#   tests/e2e/report_build_reuse_test.sh PATH/TO/report/current_release_build
set -euo pipefail

check=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/report-build-reuse.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# expect 0|1 ROOT BUILD_DIR [TEXT]: the check's exit status, and TEXT in its reason
expect() {
  local status=0 said
  said=$("$check" "$2" "$3") || status=$?
  [[ $status -eq $1 ]] || fail "$3: exit $status, expected $1 (it said: '$said')"
  [[ -z "${4:-}" || "$said" == *"$4"* ]] || fail "$3: said '$said', expected it to mention '$4'"
}

project="$tmp/project"
mkdir -p "$project/src"
printf 'cmake_minimum_required(VERSION 3.16)\nproject(toy CXX)\nadd_subdirectory(src)\n' >"$project/CMakeLists.txt"
cat >"$project/src/CMakeLists.txt" <<'EOF'
add_library(core STATIC core.cpp)
add_executable(raycast main.cpp)
add_executable(raycast_bench main.cpp)
target_link_libraries(raycast core)
target_link_libraries(raycast_bench core)
EOF
echo 'int core() { return 0; }' >"$project/src/core.cpp"
printf '#include "value.h"\nint core();\nint main() { return core() + kValue; }\n' >"$project/src/main.cpp"
echo 'constexpr int kValue = 0;' >"$project/src/value.h"

cmake -S "$project" -B "$project/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$project/build" >/dev/null
expect 0 "$project" "$project/build"

# A header edited after a fresh build: make -n cannot see it yet, the binaries' age can.
touch "$project/src/value.h"
expect 1 "$project" "$project/build" "older than src/value.h"
cmake --build "$project/build" >/dev/null
expect 0 "$project" "$project/build"

# Other flags, configured but not built: the sources are old, make -n sees the work.
cmake -S "$project" -B "$project/build" -DCMAKE_CXX_FLAGS=-O1 >/dev/null
expect 1 "$project" "$project/build" "has work to do"
cmake --build "$project/build" >/dev/null
expect 0 "$project" "$project/build"

rm "$project/build/src/raycast_bench"
expect 1 "$project" "$project/build" "has no src/raycast_bench"

cmake -S "$project" -B "$tmp/debug" -DCMAKE_BUILD_TYPE=Debug >/dev/null
expect 1 "$project" "$tmp/debug" "not Release"
cmake -S "$project" -B "$tmp/sanitized" -DCMAKE_BUILD_TYPE=Release -DRAYCAST_SANITIZE=ON >/dev/null 2>&1  # unused by the toy: CMake warns
expect 1 "$project" "$tmp/sanitized" "RAYCAST_SANITIZE=ON"
cp -r "$project" "$tmp/elsewhere"
expect 1 "$tmp/elsewhere" "$tmp/elsewhere/build" "another source folder"
expect 1 "$project" "$tmp/nothing" "not a configured CMake build"

# The same with Ninja (scripts/configure's generator): its dry run says what it would build.
if command -v ninja >/dev/null; then
  cmake -S "$project" -B "$tmp/ninja" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$tmp/ninja" >/dev/null
  expect 0 "$project" "$tmp/ninja"
  cmake -S "$project" -B "$tmp/ninja" -DCMAKE_CXX_FLAGS=-O1 >/dev/null
  expect 1 "$project" "$tmp/ninja" "has work to do"
  cmake --build "$tmp/ninja" >/dev/null
  expect 0 "$project" "$tmp/ninja"
else
  fail "ninja is missing (scripts/setup installs ninja-build)"
fi

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "report_build_reuse_test: only an up-to-date Release build of this folder is reused"
