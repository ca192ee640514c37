#!/bin/bash
# The ray inspector in the real window: i dims the picture, a click on a sphere (window pixels
# at --scale 2) walks that image pixel's ray and prints its table, Home and ] step through the
# walk, and each step's photograph differs from the one before: the lines are drawn and grow.
# i again shows the picture as it was: the click did not turn the view.
# Usage: window_inspect_test.sh RAYCAST_BINARY. Exits 77 where no X server can run.
set -u
RAYCAST=${1:?usage: window_inspect_test.sh RAYCAST_BINARY}
# shellcheck source=tests/e2e/window_support.sh
source "$(dirname "$0")/window_support.sh"

# The sphere's centre (-1.5, 0.6, 0) seen from z = 10 (ry 0.4, rx 0.4 * 160 / 120): image pixel
# 80 - 0.15 / 0.533 * 80 = 57.5 across and 60 - 0.06 / 0.4 * 60 = 51 down, window pixel (115, 103).
write_sphere_scene "$TMP/inspect.scn"

ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  "$RAYCAST" "$TMP/inspect.scn" --threads 2 --scale 2 --no-watch >"$TMP/stdout.txt" 2>"$TMP/stderr.txt" &
RAYCAST_PID=$!
WID=$(timeout 10 xdotool search --sync --name '^raycast' | head -n1)
[ -n "$WID" ] || fail "no raycast window appeared within 10 s"
xdotool windowmove --sync "$WID" 0 0 2>/dev/null || xdotool windowmove "$WID" 0 0
xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
wait_title ' ms, [0-9]+ fps$' 60
xdotool key --window "$WID" o  # the overlay off: what changes is the drawing, not its text
sleep 0.3
capture "$TMP/plain.png"

# shot_after NAME KEYS... PREVIOUS: presses KEYS and captures until the window differs from
# PREVIOUS (up to 5 s) into NAME.png.
shot_after() {
  local name=$1 previous=$2
  shift 2
  xdotool key --window "$WID" "$@"
  for _ in $(seq 100); do
    capture "$TMP/$name.png"
    [ "$(differing_pixels "$TMP/$name.png" "$previous")" -gt 0 ] && return 0
    sleep 0.05
  done
  fail "after $* the window still shows $(basename "$previous")"
}

shot_after dimmed "$TMP/plain.png" i
dimmed=$(differing_pixels "$TMP/dimmed.png" "$TMP/plain.png")
# The sphere alone covers some 3,500 window pixels, the box more; the black background stays black.
[ "$dimmed" -gt 2000 ] || fail "i changed only $dimmed of the window's pixels: the picture is not dimmed"
pass "i dims the picture ($dimmed pixels)"

xdotool mousemove --window "$WID" 115 103 click 1
for _ in $(seq 100); do
  grep -q '^kdbvh, pixel 57, 51: .*hit sphere 0' "$TMP/stdout.txt" && break
  sleep 0.05
done
grep -q '^kdbvh, pixel 57, 51: .*hit sphere 0' "$TMP/stdout.txt" ||
  fail "a click at window pixel 115, 103 printed no walk of image pixel 57, 51 hitting the sphere: $(grep pixel "$TMP/stdout.txt")"
steps=$(grep -cE '^ +[0-9]+  (box|shape) ' "$TMP/stdout.txt")
[ "$steps" -ge 3 ] || fail "the walk's table has $steps steps, not the root, a box and the sphere at least"
pass "a click at window pixel 115, 103 walks image pixel 57, 51 ($steps steps) and hits the sphere"

shot_after last "$TMP/dimmed.png" End  # the last step: drawn already, End keeps it
shot_after first "$TMP/last.png" Home
shot_after second "$TMP/first.png" bracketright
shot_after third "$TMP/second.png" bracketright
for pair in "first second" "second third" "first third"; do
  set -- $pair
  [ "$(differing_pixels "$TMP/$1.png" "$TMP/$2.png")" -gt 0 ] || fail "the $1 and $2 steps look the same"
done
[ "$(differing_pixels "$TMP/first.png" "$TMP/dimmed.png")" -gt 0 ] || fail "the first step draws nothing"
pass "Home and ] change the drawing step by step"

xdotool key --window "$WID" i
for _ in $(seq 100); do
  capture "$TMP/after.png"
  [ "$(differing_pixels "$TMP/after.png" "$TMP/plain.png")" = 0 ] && break
  sleep 0.05
done
[ "$(differing_pixels "$TMP/after.png" "$TMP/plain.png")" = 0 ] ||
  fail "i off does not show the picture as before the click: the view moved"
pass "i leaves the inspector, and the click did not turn the view"

xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
xdotool key q 2>"$TMP/xdotool.txt"
wait "$RAYCAST_PID"
status=$?
RAYCAST_PID=""
[ "$status" = 0 ] || fail "raycast exited with status $status"
no_x_error "while inspecting"
