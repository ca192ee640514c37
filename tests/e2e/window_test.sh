#!/bin/bash
# The real window end to end: raycast in an Xvfb server, driven by xdotool, captured with xwd.
# Checks that the window shows the same pixels --write produces for each image mode, that the
# title names the accelerator after b, that a resize renders again at the new size, that a
# drag turns the view, that a right drag orbits and the wheel moves the eye (checked through the
# camera line l prints), that Backspace returns to the file's camera, that 4 shows the cost
# image (the background coloured too) and that o there grows the window by the strip under the picture, that v draws the tree's boxes, . and , step through their levels, v hides them, that q exits with status 0, and that a reload runs in the background.
# Also that a resize wider than GL can draw shrinks the window instead of crashing Mesa, and that
# however the window goes away the process ends (and q after a resize prints no X error): closed by the window manager (exit 0),
# destroyed by another client (xdotool windowclose; exit 0), its X server killed (exit 1 with a
# message).
# Usage: window_test.sh RAYCAST_BINARY WM_DELETE_WINDOW_HELPER. Exits 77 (CTest's skip) when
# there is no X server to run.
set -u
RAYCAST=${1:?usage: window_test.sh RAYCAST_BINARY WM_DELETE_WINDOW_HELPER}
WM_DELETE=${2:?usage: window_test.sh RAYCAST_BINARY WM_DELETE_WINDOW_HELPER}
# shellcheck source=tests/e2e/window_support.sh
source "$(dirname "$0")/window_support.sh"

# ---- a small scene and the images --write makes of it, the reference for every capture ----
cat >"$TMP/small.scn" <<'EOF'
screen 160 120
camera 0 0 10 0.4
brdf 0.9 0.1 0.1 0 0 0 1
sphere -1.5 0.6 0 1
brdf 0.1 0.8 0.1 0 0 0 1
sphere 1.5 0.6 0 1
brdf 0.2 0.3 0.9 0 0 0 1
box -3 -2.5 -1 6 1.2 1
EOF
RANGE=(--depth-range 8 12)  # the spheres' fronts are 9 away, the box 10..11
"$RAYCAST" "$TMP/small.scn" "${RANGE[@]}" --threads 2 --quiet --write "$TMP/ref" || fail "raycast --write failed"
"$RAYCAST" "$TMP/small.scn" "${RANGE[@]}" --threads 2 --quiet --size 240x120 --write "$TMP/ref_wide" ||
  fail "raycast --write --size failed"


[ "$(differing_pixels "$TMP/ref/diffuse.png" "$TMP/ref/depth.png")" -gt 1000 ] ||
  fail "the reference diffuse and depth images are too alike for the test to tell them apart"

# ---- the window ----
# In a sanitizer build, leak checking is off for the window process only: Mesa's GLX driver
# leaves ~1 KB that LeakSanitizer reports from the driver after it was unloaded ("<unknown
# module>"), so no suppression can name it; a bare freeglut program shows the same leaks.
# Memory errors still abort, and the --write runs above keep leak checking.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  "$RAYCAST" "$TMP/small.scn" "${RANGE[@]}" --threads 2 --scale 1 >"$TMP/stdout.txt" 2>"$TMP/stderr.txt" &
RAYCAST_PID=$!
WID=$(timeout 10 xdotool search --sync --name '^raycast' | head -n1)
[ -n "$WID" ] || fail "no raycast window appeared within 10 s; stderr: $(cat "$TMP/stderr.txt")"
# No window manager places it: freeglut's "anywhere" is (-1, -1), a pixel off screen, where
# xwd would crop it.
xdotool windowmove --sync "$WID" 0 0 2>/dev/null || xdotool windowmove "$WID" 0 0
xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"

keep() { [ -n "${KEEP_SHOTS:-}" ] && cp "$TMP/shot.png" "$KEEP_SHOTS/$1.png"; return 0; }
# quit_and_wait WHAT: presses q and waits up to 5 s for raycast to exit with status 0; sets
# elapsed (ms from the key to the exit).
quit_and_wait() {
  xdotool key q 2>"$TMP/xdotool.txt"
  local start status
  start=$(now_ms)
  for _ in $(seq 250); do
    kill -0 "$RAYCAST_PID" 2>/dev/null || break
    sleep 0.02
  done
  elapsed=$(($(now_ms) - start))
  kill -0 "$RAYCAST_PID" 2>/dev/null && fail "raycast still runs 5 s after $1"
  wait "$RAYCAST_PID"
  status=$?
  RAYCAST_PID=""
  [ "$status" = 0 ] || fail "raycast exited with status $status after $1; stderr: $(cat "$TMP/stderr.txt")"
}

wait_title ' ms, [0-9]+ fps$' 15
title | grep -q 'diffuse' || fail "the title '$(title)' does not name the diffuse mode"
title | grep -q 'kdbvh' || fail "the title '$(title)' does not name kdbvh"
pass "the first render finished: '$(title)'"

capture "$TMP/shot.png"
keep overlay
[ "$(identify -format '%wx%h' "$TMP/shot.png")" = 160x120 ] || fail "the window is not the scene's 160x120"
[ "$(differing_pixels "$TMP/shot.png" "$TMP/ref/diffuse.png")" -gt 0 ] || fail "the overlay is not drawn"
pass "the window is 160x120 and the overlay is drawn over the image"

xdotool key o
wait_image "$TMP/ref/diffuse.png" "o hides the overlay: the window shows diffuse.png exactly"
keep diffuse
xdotool key 2
wait_image "$TMP/ref/depth.png" "2: the window shows depth.png"
keep depth
title | grep -q 'depth' || fail "the title '$(title)' does not name the depth mode"
xdotool key 3
wait_image "$TMP/ref/normal.png" "3: the window shows normal.png"
keep normal
xdotool key 1
wait_image "$TMP/ref/diffuse.png" "1: back to diffuse.png"

# b steps through every accelerator of the table, in --help's order after the default kdbvh, round
# to linear; each prints its render time and shows the same pixels (Embree: nearly).
read -r -a kinds <<<"$("$RAYCAST" --help | sed -n 's/^  --accel \([a-z|]*\).*/\1/p' | tr '|' ' ')"
[ "${#kinds[@]}" -ge 2 ] || fail "--help lists no accelerators"
start=0
for i in "${!kinds[@]}"; do [ "${kinds[$i]}" = kdbvh ] && start=$i; done
for step in $(seq 1 "${#kinds[@]}"); do
  kind=${kinds[$(((start + step) % ${#kinds[@]}))]}
  xdotool key b
  wait_title " $kind .* ms, [0-9]+ fps\$" 20
  grep -q "^b: $kind: 160x120 in" "$TMP/stdout.txt" || fail "b did not print the $kind render's time"
  capture "$TMP/shot.png"
  # Embree traces in float: it may find another shape on a few edge pixels (0.1% at most).
  allowed=0
  [ "$kind" = embree ] && allowed=$((160 * 120 / 1000))
  differing=$(differing_pixels "$TMP/shot.png" "$TMP/ref/diffuse.png")
  [ "$differing" -le "$allowed" ] || fail "the $kind render differs from kdbvh's on $differing pixels"
  pass "b: '$(title)', $differing pixels differ; printed: $(grep "^b: $kind" "$TMP/stdout.txt" | tail -1)"
  [ "$kind" = linear ] && break
done
[ "$kind" = linear ] || fail "b never came round to linear"

# Wider than GL can draw (llvmpipe: 16384 a side; at 32767 x 32767 it crashed): the window is
# shrunk to the largest it can draw, with its aspect, and lives on. A thin window keeps the
# render small.
xdotool windowsize "$WID" 32767 240
geometry=""
for _ in $(seq 100); do
  geometry=$(xdotool getwindowgeometry "$WID" | sed -n 's/.*Geometry: //p')
  [ "$geometry" != 160x120 ] && [ "$geometry" != 32767x240 ] && break
  sleep 0.02
done
shrunk_line=$(grep '^resize: window shrunk to ' "$TMP/stdout.txt" | tail -n1)
[ -n "$shrunk_line" ] || fail "a resize to 32767x240 did not shrink the window (it is $geometry)"
read -r side <<<"$(sed -n 's/.*GL draws at most \([0-9]*\) pixels a side$/\1/p' <<<"$shrunk_line")"
[ "$shrunk_line" = "resize: window shrunk to ${side}x$((240 * side / 32767)) from 32767x240: GL draws at most $side pixels a side" ] ||
  fail "the shrink said '$shrunk_line', not the width $side and the aspect kept"
[ "$geometry" = "${side}x$((240 * side / 32767))" ] || fail "the window is $geometry after '$shrunk_line'"
kill -0 "$RAYCAST_PID" 2>/dev/null || fail "raycast died after the resize to 32767x240"
pass "a resize to 32767x240 shrinks the window to $geometry: $shrunk_line"

xdotool windowsize "$WID" 240 120
wait_image "$TMP/ref_wide/diffuse.png" "a resize to 240x120 renders again at that size (rx follows)"
keep resized

# A drag turns the view: the picture must change, then settle to a full render again.
xdotool mousemove --window "$WID" 120 60 mousedown 1
for x in 110 100 90 80; do xdotool mousemove --window "$WID" "$x" 60; sleep 0.05; done
xdotool mouseup 1
sleep 0.1
capture "$TMP/shot.png"
[ "$(differing_pixels "$TMP/shot.png" "$TMP/ref_wide/diffuse.png")" -gt 100 ] || fail "a drag did not turn the view"
# The coarse previews of the drag are refined by one full render once the mouse rests.
for _ in $(seq 100); do
  [ "$(grep -c '^linear: 240x120' "$TMP/stdout.txt")" -ge 2 ] && break
  sleep 0.05
done
[ "$(grep -c '^linear: 240x120' "$TMP/stdout.txt")" -ge 2 ] || fail "no full render followed the drag within 5 s"
capture "$TMP/shot.png"
keep dragged
pass "a left-button drag turns the view, then a full render follows: '$(title)'"

# Backspace returns to the file's camera; l prints it as the file's line would read.
xdotool key BackSpace
wait_image "$TMP/ref_wide/diffuse.png" "Backspace: back to the file's camera"
# print_view: presses l and sets view to the eye of the camera line it printed (x y z).
print_view() {
  key_and_wait_for l '^camera ' "l printed no camera line within 5 s"
  view=$(grep '^camera ' "$TMP/stdout.txt" | tail -n1 | cut -d' ' -f2-4)
}
print_view
[ "$view" = "0 0 10" ] || fail "l after Backspace printed eye '$view', not the file's 0 0 10"
grep -qx 'camera 0 0 10 0.4 q 1 0 0 0' "$TMP/stdout.txt" || fail "l did not print the file's camera exactly"
grep -qx 'screen 240 120' "$TMP/stdout.txt" || fail "l did not print the window's size as a screen line"
pass "l prints the view as scene file lines: $(grep '^camera ' "$TMP/stdout.txt" | tail -n1)"

# A right drag that starts on the background (the top-left corner) orbits around the scene's
# centre, the middle of its bounding box: x -3..3, y -2.5..1.6, z -1..1 gives (0, -0.45, 0).
# The eye's distance to it stays the file camera's, sqrt(0.45^2 + 10^2), while the eye moves.
distance_to_centre() { awk '{ printf "%.12f\n", sqrt($1 * $1 + ($2 + 0.45) ^ 2 + $3 * $3) }' <<<"$1"; }
xdotool mousemove --window "$WID" 5 5 mousedown 3
for x in 15 25 35 45; do xdotool mousemove --window "$WID" "$x" 12; sleep 0.05; done
xdotool mouseup 3
print_view
orbited=$view
[ "$orbited" != "0 0 10" ] || fail "a right drag did not move the eye"
awk -v a="$(distance_to_centre "$orbited")" -v b="$(distance_to_centre "0 0 10")" \
  'BEGIN { exit !(a - b < 1e-9 && b - a < 1e-9) }' ||
  fail "the right drag took the eye to $orbited: $(distance_to_centre "$orbited") from the centre, not $(distance_to_centre "0 0 10")"
pass "a right drag on the background orbits around the scene's centre: eye $orbited, distance kept"

# The wheel: a notch up takes the eye to 0.8 of its distance to the point under the cursor
# (here the background: the scene's centre), a notch down back out by the same factor.
xdotool mousemove --window "$WID" 5 5 click 4
print_view
closer=$view
awk -v a="$(distance_to_centre "$closer")" -v b="$(distance_to_centre "$orbited")" \
  'BEGIN { exit !(a / b - 0.8 < 1e-9 && 0.8 - a / b < 1e-9) }' ||
  fail "a wheel notch up took the eye from $orbited to $closer, not to 0.8 of its distance"
xdotool click 5
print_view
farther=$view
awk -v a="$(distance_to_centre "$farther")" -v b="$(distance_to_centre "$orbited")" \
  'BEGIN { exit !(a / b - 1 < 1e-9 && 1 - a / b < 1e-9) }' ||
  fail "a wheel notch down did not undo the notch up: $farther"
pass "the wheel moves the eye towards the scene's centre ($closer) and back ($farther)"

# 4: the cost image colours every pixel, the background too (where diffuse is black), after a
# pass that measures every ray; its overlay line names the mean tests per ray. The overlay is
# off (o above), so the corner pixel is the image's.
xdotool key BackSpace 4
corner=""
for _ in $(seq 100); do
  capture "$TMP/shot.png"
  corner=$(convert "$TMP/shot.png" -format '%[pixel:p{2,2}]' info:)
  [ "$corner" != "srgb(0,0,0)" ] && [ "$corner" != "black" ] && break
  sleep 0.05
done
[ "$corner" != "srgb(0,0,0)" ] && [ "$corner" != "black" ] || fail "4 did not colour the background: corner $corner"
keep cost
pass "4: the cost image colours the background too (corner $corner)"

# o with the cost image: the colour bar and its lines go into a strip under the picture, and
# the window grows by it (80 pixels at the font's own size: the padding, the bar, a row of
# labels and 4 rows of text, 12 each); o again hides the overlay and the window shrinks back. The picture keeps its size.
read -r width height <<<"$(xdotool getwindowgeometry "$WID" | sed -n 's/.*Geometry: \([0-9]*\)x\([0-9]*\)/\1 \2/p')"
xdotool key o
grown=""
for _ in $(seq 100); do
  grown=$(xdotool getwindowgeometry "$WID" | sed -n 's/.*Geometry: //p')
  [ "$grown" = "${width}x$((height + 80))" ] && break
  sleep 0.05
done
[ "$grown" = "${width}x$((height + 80))" ] || fail "o in the cost view made the window $grown, not ${width}x$((height + 80))"
capture "$TMP/shot.png"
keep cost_strip
# The strip's bar reaches Turbo's dark red top end (its last step, 144 12 0), which the picture
# of a few tests a ray lacks.
red=$(convert "$TMP/shot.png" -crop "${width}x80+0+$height" +repage -fill white -opaque 'srgb(144,12,0)' \
  -fill black +opaque white -format '%[fx:mean*w*h]' info:)
[ "${red%.*}" -gt 0 ] || fail "the strip under the picture holds no colour bar"
xdotool key o
for _ in $(seq 100); do
  [ "$(xdotool getwindowgeometry "$WID" | sed -n 's/.*Geometry: //p')" = "${width}x$height" ] && break
  sleep 0.05
done
[ "$(xdotool getwindowgeometry "$WID" | sed -n 's/.*Geometry: //p')" = "${width}x$height" ] ||
  fail "o again did not shrink the window back to ${width}x$height"
pass "o in the cost view grows the window by the strip under the picture, o again shrinks it back"

# v: the tree's boxes as pure yellow lines over the picture; v again hides them. b first: the
# accelerator came round to the linear list above, which is no tree.
yellow_pixels() { convert "$1" -fill black +opaque 'rgb(255,255,0)' -fill white -opaque 'rgb(255,255,0)' -format '%[fx:int(mean*w*h+0.5)]' info:; }
xdotool key 1 b
wait_title " kdbvh .* ms, [0-9]+ fps\$" 20
xdotool key v
for _ in $(seq 100); do
  capture "$TMP/shot.png"
  [ "$(yellow_pixels "$TMP/shot.png")" -gt 50 ] && break
  sleep 0.05
done
lit=$(yellow_pixels "$TMP/shot.png")
[ "$lit" -gt 50 ] || fail "v drew no box lines (yellow pixels: $lit)"
keep boxes
# . goes one level down, , back up. With the BVH: on this scene the KdBVH's level 1 is one box,
# the same as its root's; the BVH's is the three shapes' own.
xdotool key b
wait_title " bvh .* ms, [0-9]+ fps\$" 20
for _ in $(seq 100); do
  capture "$TMP/shot.png"
  [ "$(yellow_pixels "$TMP/shot.png")" -gt 50 ] && break
  sleep 0.05
done
cp "$TMP/shot.png" "$TMP/root_boxes.png"
xdotool key period
lit_below=0
for _ in $(seq 100); do
  capture "$TMP/shot.png"
  lit_below=$(yellow_pixels "$TMP/shot.png")
  [ "$lit_below" -gt 50 ] && [ "$(differing_pixels "$TMP/shot.png" "$TMP/root_boxes.png")" -gt 50 ] && break
  sleep 0.05
done
[ "$lit_below" -gt 50 ] && [ "$(differing_pixels "$TMP/shot.png" "$TMP/root_boxes.png")" -gt 50 ] ||
  fail ". did not draw the next level's boxes (yellow pixels: $lit_below, at the root: $lit)"
keep boxes_level1
pass ". draws the level below the root ($lit_below yellow pixels)"
xdotool key comma
wait_image "$TMP/root_boxes.png" ", goes back up: the window shows the root's box again"
xdotool key v
wait_image "$TMP/ref_wide/diffuse.png" "v again hides the boxes: the window shows diffuse.png"
pass "v draws the tree's boxes ($lit yellow pixels) and v again hides them"

quit_and_wait "q"
no_x_error "on quitting after the resizes"
pass "q: raycast exited with status 0 after $elapsed ms"
echo "stdout of the window:"
sed 's/^/  /' "$TMP/stdout.txt"

# ---- r reads the scene in the background: the window stays responsive, presses of r during
# the reload gather into one, and q during it exits at once ----
# Two million spheres take seconds to read and put in a BVH (3.5 s on the 2-core machine this
# was written on), long enough for the keys below to land while the reload runs.
cp "$TMP/small.scn" "$TMP/reload.scn"
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
  "$RAYCAST" "$TMP/reload.scn" --accel bvh --threads 2 --no-watch >"$TMP/stdout.txt" 2>"$TMP/stderr.txt" &
RAYCAST_PID=$!
# By its scene's name: the first window may not be gone from the server yet.
WID=$(timeout 10 xdotool search --sync --name '^raycast .* reload\.scn' | head -n1)
[ -n "$WID" ] || fail "no second raycast window appeared within 10 s; stderr: $(cat "$TMP/stderr.txt")"
xdotool windowmove --sync "$WID" 0 0 2>/dev/null || xdotool windowmove "$WID" 0 0
xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
wait_title ' ms, [0-9]+ fps$' 15
awk 'BEGIN { print "screen 160 120\ncamera 0 0 10 0.4\nbrdf 0.5 0.5 0.5 0 0 0 1"; srand(1);
             for (i = 0; i < 2000000; i++) printf "sphere %.4f %.4f %.4f 0.01\n", 6*rand()-3, 6*rand()-3, 6*rand()-3 }' \
  >"$TMP/big.scn"
mv "$TMP/big.scn" "$TMP/reload.scn"
xdotool key r
sleep 0.2
key_and_wait_for h 'next image mode' "h printed nothing within 5 s of r: the reload blocks the window"
xdotool key r r r
sleep 0.1
grep -q '^r: reloaded' "$TMP/stdout.txt" &&
  fail "the reload finished before the test's keys: make reload.scn bigger so that they land while it runs"
[ "$(grep -c '^r: a reload is running; reading the file again when it ends' "$TMP/stdout.txt")" = 1 ] ||
  fail "three presses of r during the reload did not print the 'reading again' line once: $(grep '^r:' "$TMP/stdout.txt")"
pass "during the reload the window answers keys (h printed its help), and three more r presses gather into one"
quit_and_wait "q during a reload"
grep -q 'quitting while the scene is read again' "$TMP/stderr.txt" ||
  fail "q did not come during the reload; stderr: $(cat "$TMP/stderr.txt")"
[ "$elapsed" -le 1000 ] || fail "q during a reload took $elapsed ms to exit (at most 1000 ms)"
pass "q during the reload: raycast exited with status 0 after $elapsed ms"

# ---- however the window goes away, the process ends ----
# start_window NAME: raycast on small.scn, its window's id in WID.
start_window() {
  cp "$TMP/small.scn" "$TMP/$1.scn"
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    "$RAYCAST" "$TMP/$1.scn" --threads 2 >"$TMP/stdout.txt" 2>"$TMP/stderr.txt" &
  RAYCAST_PID=$!
  WID=$(timeout 10 xdotool search --sync --name "^raycast .* $1\\.scn" | head -n1)
  [ -n "$WID" ] || fail "no $1 window appeared within 10 s; stderr: $(cat "$TMP/stderr.txt")"
  wait_title ' ms, [0-9]+ fps$' 15
}
# exit_status_within WHAT: waits up to 5 s for raycast to exit; sets status.
exit_status_within() {
  for _ in $(seq 250); do
    kill -0 "$RAYCAST_PID" 2>/dev/null || break
    sleep 0.02
  done
  kill -0 "$RAYCAST_PID" 2>/dev/null && fail "raycast still runs 5 s after $1"
  wait "$RAYCAST_PID"
  status=$?
  RAYCAST_PID=""
}

# ---- a resize, then q: no X error, from raycast or from xdotool ----
start_window resize_quit
xdotool windowmove --sync "$WID" 0 0 2>/dev/null || xdotool windowmove "$WID" 0 0
xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
xdotool windowsize "$WID" 240 120
# The first frame's time, then the resized frame's (at the window's scale for this screen).
for _ in $(seq 100); do
  [ "$(grep -c '^kdbvh: ' "$TMP/stdout.txt")" -ge 2 ] && break
  sleep 0.05
done
[ "$(grep -c '^kdbvh: ' "$TMP/stdout.txt")" -ge 2 ] || fail "the resize to 240x120 rendered nothing: $(cat "$TMP/stdout.txt")"
quit_and_wait "q after a resize"
no_x_error "after a resize and q"
pass "q after a resize exits with status 0 and no X error"

start_window wm_close
"$WM_DELETE" "$WID" || fail "the WM_DELETE_WINDOW helper failed"
exit_status_within "a close by the window manager (WM_DELETE_WINDOW)"
[ "$status" = 0 ] || fail "raycast exited with status $status after WM_DELETE_WINDOW; stderr: $(cat "$TMP/stderr.txt")"
pass "closed by the window manager (WM_DELETE_WINDOW): raycast exited with status 0"

start_window destroyed
xdotool windowclose "$WID"
exit_status_within "xdotool windowclose (XDestroyWindow)"
[ "$status" = 0 ] || fail "raycast exited with status $status after its window was destroyed; stderr: $(cat "$TMP/stderr.txt")"
grep -qx 'the window was destroyed: quitting' "$TMP/stdout.txt" || fail "raycast did not say its window was destroyed"
pass "destroyed by another client (XDestroyWindow): raycast exited with status 0"

start_window server_killed
kill "$XVFB_PID"
wait "$XVFB_PID" 2>/dev/null
XVFB_PID=""
exit_status_within "its X server was killed"
[ "$status" = 1 ] || fail "raycast exited with status $status after its X server was killed, not 1"
grep -q "^raycast: lost the connection to the X server ($DISPLAY); exiting$" "$TMP/stderr.txt" ||
  fail "raycast did not say it lost the X server; stderr: $(cat "$TMP/stderr.txt")"
pass "its X server killed: raycast exited with status 1 and said why"
exit 0
