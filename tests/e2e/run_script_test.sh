#!/usr/bin/env bash
# scripts/run without a display: a scene file given first is the one rendered into out/, the
# options after it reach raycast, and without one the default scene is rendered.
#
# The real scripts/run runs in a copy of the repository's layout in a temporary folder, where
# its set-up and build steps (scripts/setup, scripts/configure, cmake) are stand-ins that only
# note their calls, and build/src/raycast is the raycast under test: nothing is rebuilt, and the
# repository's build/ and out/ are never touched. The default scene there is a stand-in of a
# size no other scene here has, so that which scene was rendered shows in render.json.
#
#   tests/e2e/run_script_test.sh PATH/TO/scripts/run PATH/TO/raycast
set -euo pipefail

run_script=$1
raycast=$(realpath "$2")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/raycast-run-script.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

root=$tmp/repository
mkdir -p "$root/scripts" "$root/build/src" "$root/scenes" "$tmp/bin" "$tmp/student"
cp "$run_script" "$root/scripts/run"
ln -s "$raycast" "$root/build/src/raycast"
steps=$tmp/steps.txt
for stand_in in "$root/scripts/setup" "$root/scripts/configure" "$tmp/bin/cmake"; do
  printf '#!/bin/sh\necho "%s${*:+ $*}" >>"%s"\n' "$(basename "$stand_in")" "$steps" >"$stand_in"
  chmod +x "$stand_in"
done
scene_text() { printf 'screen %s %s\ncamera 0 0 5 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\n' "$1" "$2"; }
scene_text 12 9 >"$root/scenes/testscene.scn"
scene_text 16 10 >"$tmp/student/mine.scn"

# run [ARGUMENTS...]: scripts/run from the student's folder, no display, the stand-ins first in PATH.
run() {
  (cd "$tmp/student" && env -u DISPLAY PATH="$tmp/bin:$PATH" "$root/scripts/run" "$@") >"$tmp/out.txt" 2>"$tmp/err.txt"
}
# rendered KEY: a value of the render.json scripts/run's raycast wrote into out/.
rendered() {
  python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$root/out/render.json" "$1" \
    2>/dev/null || echo "(no render.json)"
}

# A scene named relative to where the student is, then options for raycast.
status=0
run mine.scn --accel linear || status=$?
[ $status -eq 0 ] || fail "scripts/run mine.scn --accel linear: exit $status: $(cat "$tmp/err.txt")"
[ "$(rendered scene)" = "$tmp/student/mine.scn" ] || fail "rendered $(rendered scene), not the scene given"
[ "$(rendered width)x$(rendered height)" = 16x10 ] || fail "rendered $(rendered width)x$(rendered height), not mine.scn's 16x10"
[ "$(rendered accel)" = linear ] || fail "--accel linear did not reach raycast: $(rendered accel)"
grep -q "no display: writing the images into out/" "$tmp/err.txt" || fail "no word of out/: $(cat "$tmp/err.txt")"
for step in "setup" "configure build -DCMAKE_BUILD_TYPE=Release" "cmake --build build -j[0-9]* --target raycast"; do
  grep -qx "$step" "$steps" || fail "scripts/run did not run '$step' (it ran: $(tr '\n' ';' <"$steps"))"
done

# Options only: the default scene.
rm -rf "$root/out"
status=0
run --accel bvh || status=$?
[ $status -eq 0 ] || fail "scripts/run --accel bvh: exit $status: $(cat "$tmp/err.txt")"
[ "$(rendered scene)" = scenes/testscene.scn ] || fail "without a scene it rendered $(rendered scene)"
[ "$(rendered width)x$(rendered height)" = 12x9 ] || fail "without a scene: $(rendered width)x$(rendered height)"
[ "$(rendered accel)" = bvh ] || fail "--accel bvh did not reach raycast: $(rendered accel)"

# A scene that is not there is named as such, not taken for a second scene after the default.
status=0
run missing.scn || status=$?
[ $status -eq 2 ] || fail "scripts/run missing.scn: exit $status, expected 2"
grep -q "$tmp/student/missing.scn: cannot open the scene file" "$tmp/err.txt" ||
  fail "scripts/run missing.scn said: $(cat "$tmp/err.txt")"

[ $failures -eq 0 ] || exit 1
echo "scripts/run: a scene given first is rendered, options reach raycast, the default scene otherwise"
