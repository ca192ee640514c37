#!/bin/bash
# The real window against independent pictures: a 400x300 scene opens at twice its size on a
# 1920x1080 screen, drawn with nearest texels (the --write image scaled by 2), and p in it
# writes the 400x300 images --write writes; --headless, after the same keys, writes exactly the
# window's pixels (one controller, one drawing path); and the window follows its scene file as
# an editor saves it: a change shows, a broken save keeps the picture, a file deleted and
# written again shows again.
# Usage: window_views_test.sh RAYCAST_BINARY SCENE_400x300. Exits 77 where no X server can run.
set -u
RAYCAST=${1:?usage: window_views_test.sh RAYCAST_BINARY SCENE}
SCENE=${2:?usage: window_views_test.sh RAYCAST_BINARY SCENE}
XVFB_SCREEN=1920x1080x24
# shellcheck source=tests/e2e/window_support.sh
source "$(dirname "$0")/window_support.sh"
cd "$TMP" || fail "cannot enter $TMP"  # p writes into out/ here

# exact_pixels A B: how many pixels differ at all.
exact_pixels() { compare -metric AE "$1" "$2" null: 2>&1 | cut -d' ' -f1; }
# start SCENE ARGS...: raycast's window on SCENE, moved to the corner, its first frame shown.
start() {
  local scene=$1
  shift
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    "$RAYCAST" "$scene" --threads 2 "$@" >"$TMP/stdout.txt" 2>"$TMP/stderr.txt" &
  RAYCAST_PID=$!
  WID=$(timeout 10 xdotool search --sync --name "^raycast .* $(basename "$scene")" | head -n1)
  [ -n "$WID" ] || fail "no window for $scene appeared within 10 s"
  xdotool windowmove --sync "$WID" 0 0 2>/dev/null || xdotool windowmove "$WID" 0 0
  xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
  wait_title ' ms, [0-9]+ fps$' 60
}
# quit: q, a clean exit, and an X server of its own for the next window (a new window may get
# the old one's id, which confused xdotool's view of it).
# q goes through XTEST to the focused window, not --window: xdotool's --window sends the press
# and the release with XSendEvent, and the release then names the window that the press has
# just made raycast destroy, which xdotool reports as its own BadWindow (X_SendEvent).
quit() {
  xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
  xdotool key q 2>"$TMP/xdotool.txt"
  wait "$RAYCAST_PID"
  local status=$?
  RAYCAST_PID=""
  [ "$status" = 0 ] || fail "raycast exited with status $status"
  no_x_error "on quitting"
  kill "$XVFB_PID"
  wait "$XVFB_PID" 2>/dev/null
  start_xvfb
}

# ---- a 400x300 scene at twice its size, and p's images ----
"$RAYCAST" "$SCENE" --threads 2 --quiet --write "$TMP/ref" || fail "raycast --write failed"
start "$SCENE"
geometry=$(xdotool getwindowgeometry "$WID" | sed -n 's/.*Geometry: //p')
[ "$geometry" = 800x600 ] || fail "a 400x300 scene opened at $geometry on a 1920x1080 screen, not 800x600"
pass "a 400x300 scene opens at 800x600 on a 1920x1080 screen"
xdotool key --window "$WID" o
convert "$TMP/ref/diffuse.png" -scale 200% "$TMP/ref_2x.png"
wait_image "$TMP/ref_2x.png" "the picture is --write's diffuse.png at twice its size, nearest texels"
# On a plain frame p first runs the cost pass of the view (its files are --write's), which takes
# seconds under the sanitizers.
key_and_wait_for p '^p: wrote' "p wrote nothing within 60 s: $(grep '^p:' "$TMP/stdout.txt")" 60
folder=$(sed -n 's/^p: wrote .* into //p' "$TMP/stdout.txt" | tail -n1)
grep -q '^p: wrote 11 files (400x300, ' "$TMP/stdout.txt" || fail "p did not write --write's 11 files at 400x300: $(grep '^p:' "$TMP/stdout.txt")"
[ "$(cd "$folder" && ls | sort | tr '\n' ' ')" = "$(cd "$TMP/ref" && ls | sort | tr '\n' ' ')" ] ||
  fail "p's files ($(ls "$folder")) are not --write's ($(ls "$TMP/ref"))"
for image in diffuse depth normal cost id; do
  [ "$(exact_pixels "$folder/$image.png" "$TMP/ref/$image.png")" = 0 ] ||
    fail "p's $image.png in the 800x600 window differs from --write's"
done
pass "p in the scaled window writes --write's files, 400x300 images equal to --write's"
quit

# ---- --headless draws what the window shows, after the same keys ----
write_sphere_scene "$TMP/small.scn"
keys="v.2"  # the boxes one level down, over the depth image (the overlay is off in both)
"$RAYCAST" "$TMP/small.scn" --threads 2 --quiet --scale 2 --headless --keys "$keys" --write "$TMP/headless" ||
  fail "raycast --headless failed"
start "$TMP/small.scn" --scale 2
xdotool key --window "$WID" o v period 2
wait_image "$TMP/headless/window-depth.png" "after the keys $keys, the window shows --headless's window-depth.png"
capture "$TMP/shot.png"
[ "$(exact_pixels "$TMP/shot.png" "$TMP/headless/window-depth.png")" = 0 ] ||
  fail "the window and --headless differ in $(exact_pixels "$TMP/shot.png" "$TMP/headless/window-depth.png") pixels"
pass "the window's pixels equal --headless's window-depth.png exactly (boxes on, scale 2)"
quit

# ---- the window follows its scene file as an editor saves it ----
cp "$TMP/small.scn" "$TMP/watched.scn"
sed 's/^brdf 0.2 0.3 0.9/brdf 0.9 0.8 0.1/; s/^sphere -1.5 0.6 0 1/sphere -1 0 0 1.4/' "$TMP/small.scn" >"$TMP/changed.scn"
"$RAYCAST" "$TMP/small.scn" --threads 2 --quiet --write "$TMP/ref_small" || fail "raycast --write failed"
"$RAYCAST" "$TMP/changed.scn" --threads 2 --quiet --write "$TMP/ref_changed" || fail "raycast --write failed"
[ "$(exact_pixels "$TMP/ref_small/diffuse.png" "$TMP/ref_changed/diffuse.png")" -gt 1000 ] ||
  fail "the two versions of the scene look too alike for the test to tell them apart"
start "$TMP/watched.scn" --scale 1
xdotool key --window "$WID" o
wait_image "$TMP/ref_small/diffuse.png" "the watched scene's first picture"
cp "$TMP/changed.scn" "$TMP/watched.scn"
wait_image "$TMP/ref_changed/diffuse.png" "a save shows by itself, without a key"
failures=$(grep -c 'reload failed' "$TMP/stderr.txt")
printf 'screen 160 120\ncamera 0 0 10 0.4\nsphere 0 0\n' >"$TMP/watched.scn"  # half a sphere line
for _ in $(seq 100); do
  [ "$(grep -c 'reload failed' "$TMP/stderr.txt")" -gt "$failures" ] && break
  sleep 0.05
done
[ "$(grep -c 'reload failed' "$TMP/stderr.txt")" = $((failures + 1)) ] ||
  fail "a broken save did not fail its reload once: $(grep 'reload failed' "$TMP/stderr.txt")"
sleep 0.3
wait_image "$TMP/ref_changed/diffuse.png" "a broken save keeps the picture (and says why once)"
rm "$TMP/watched.scn"
sleep 0.3
cp "$TMP/small.scn" "$TMP/watched.scn"
wait_image "$TMP/ref_small/diffuse.png" "the file deleted and saved again shows"
quit
