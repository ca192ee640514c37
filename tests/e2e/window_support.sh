# What the tests of the real window share: an Xvfb server of their own, messages, the window's
# title and pixels (xdotool, xwd, ImageMagick). Sourced after RAYCAST is set; sets TMP, DISPLAY
# and a trap that cleans up; the caller sets WID (the window) and RAYCAST_PID.
# XVFB_SCREEN may set the screen's size (default 1024x768x24).
skip() { echo "SKIP: $*"; exit 77; }
# On a failure, the tail of raycast's stderr too: a sanitizer's report, or why it exited.
fail() {
  echo "FAIL: $*"
  if [ -s "${TMP:-/nonexistent}/stderr.txt" ]; then
    echo "raycast's stderr ends:"
    tail -n 60 "$TMP/stderr.txt" | sed 's/^/  /'
  fi
  exit 1
}
pass() { echo "ok: $*"; }
# no_x_error WHAT: neither raycast's stderr nor xdotool's ($TMP/xdotool.txt) holds an X error.
no_x_error() {
  local file
  for file in "$TMP/stderr.txt" "$TMP/xdotool.txt"; do
    [ -f "$file" ] && grep -q 'X Error\|BadWindow\|BadDrawable' "$file" && fail "an X error $1: $(cat "$file")"
  done
  return 0
}
now_ms() { echo $(($(date +%s%N) / 1000000)); }

for tool in Xvfb xdotool xwd convert compare identify; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian: xvfb xdotool x11-apps imagemagick)"
done

TMP=$(mktemp -d "${TMPDIR:-/tmp}/raycast_window.XXXXXX")
XVFB_PID=""
RAYCAST_PID=""
cleanup() {
  [ -n "$RAYCAST_PID" ] && kill "$RAYCAST_PID" 2>/dev/null
  [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$TMP"
}
trap cleanup EXIT

# ---- an X server of our own: -displayfd picks a free display number and reports it ----
# -noreset: without it the server resets whenever its last client leaves (each xdotool call
# here), and drops connections made meanwhile. A function: the last check kills the server and
# starts another.
start_xvfb() {
  rm -f "$TMP/display"
  Xvfb -displayfd 3 -screen 0 "${XVFB_SCREEN:-1024x768x24}" -nolisten tcp -noreset 3>"$TMP/display" 2>"$TMP/xvfb.log" &
  XVFB_PID=$!
  for _ in $(seq 50); do
    [ -s "$TMP/display" ] && break
    kill -0 "$XVFB_PID" 2>/dev/null || break
    sleep 0.1
  done
  [ -s "$TMP/display" ] || skip "Xvfb could not start: $(head -c 300 "$TMP/xvfb.log")"
  export DISPLAY=":$(head -n1 "$TMP/display")"
  echo "Xvfb on $DISPLAY"
}
start_xvfb

# differing_pixels A B: how many pixels differ by more than a little (the shaders may round).
# A red sphere above a blue slab at 160x120, seen from z = 10 (ry 0.4): small enough to render at
# once, with a shape, a background and an edge between them.
write_sphere_scene() {
  cat >"$1" <<'SCENE'
screen 160 120
camera 0 0 10 0.4
brdf 0.9 0.1 0.1 0 0 0 1
sphere -1.5 0.6 0 1
brdf 0.2 0.3 0.9 0 0 0 1
box -3 -2.5 -1 6 1.2 1
SCENE
}

differing_pixels() { compare -metric AE -fuzz 1% "$1" "$2" null: 2>&1 | cut -d' ' -f1; }

title() { xdotool getwindowname "$WID"; }
# wait_title REGEX SECONDS: until the title matches.
wait_title() {
  local deadline=$(($(now_ms) + $2 * 1000))
  while [ "$(now_ms)" -lt "$deadline" ]; do
    title | grep -Eq "$1" && return 0
    sleep 0.05
  done
  fail "the title '$(title)' did not match /$1/ within $2 s"
}
capture() { xwd -id "$WID" -silent | convert xwd:- "png:$1"; }
# wait_image REFERENCE WHAT: capture until the window shows REFERENCE; prints how long it took.
wait_image() {
  local start deadline diff=unknown
  start=$(now_ms)
  deadline=$((start + 5000))
  while [ "$(now_ms)" -lt "$deadline" ]; do
    capture "$TMP/shot.png"
    diff=$(differing_pixels "$TMP/shot.png" "$1")
    if [ "$diff" = 0 ]; then
      pass "$2 (shown $(($(now_ms) - start)) ms after the key, capture included)"
      return 0
    fi
    sleep 0.02
  done
  cp "$TMP/shot.png" "${KEEP_SHOTS:-$TMP}/failed_shot.png" 2>/dev/null
  fail "$2: $diff pixels differ from $(basename "$1") after 5 s ($(identify -format '%wx%h' "$TMP/shot.png") capture)"
}
# key_and_wait_for KEY PATTERN FAILURE [SECONDS]: presses KEY and waits up to SECONDS (5) for
# raycast's stdout to gain a line matching PATTERN; fails with FAILURE if it does not.
key_and_wait_for() {
  local before
  before=$(grep -c "$2" "$TMP/stdout.txt")
  xdotool key "$1"
  for _ in $(seq $((${4:-5} * 20))); do
    [ "$(grep -c "$2" "$TMP/stdout.txt")" -gt "$before" ] && return 0
    sleep 0.05
  done
  fail "$3"
}

