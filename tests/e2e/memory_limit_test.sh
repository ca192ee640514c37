#!/bin/bash
# The size guard in a cgroup of 1 GB: raycast --size 6000x6000 --write (about 3.4 GB at 95
# bytes a pixel, where the machine may have far more free) must be refused with exit 2 and a
# message naming the cgroup, before anything is allocated, rather than killed by the kernel
# (exit 137, no message). Runs the binary in such a cgroup through systemd-run --user --scope,
# in a child of a delegated cgroup v2 folder this user may write, or in a child of its cgroup v1
# memory folder where it may make one; exits 77 (CTest's skip),
# saying why, where neither is possible.
# Usage: memory_limit_test.sh RAYCAST_BINARY
set -u
RAYCAST=${1:?usage: memory_limit_test.sh RAYCAST_BINARY}
LIMIT=$((1024 * 1024 * 1024))

TMP=$(mktemp -d "${TMPDIR:-/tmp}/raycast_memory_limit.XXXXXX")
CHILD=""
cleanup() {
  [ -n "$CHILD" ] && rmdir "$CHILD" 2>/dev/null
  rm -rf "$TMP"
}
trap cleanup EXIT
printf 'screen 64 48\ncamera 0 0 0 0.4 q 1 0 0 0\nbrdf 0.8 0.4 0.2 0 0 0 1\nsphere 0 0 -7 1.5\n' >"$TMP/one.scn"
ARGS=("$TMP/one.scn" --size 6000x6000 --write "$TMP/out" --quiet)

reasons=()
ran=""
# 1. A transient systemd scope of the user's own manager.
if command -v systemd-run >/dev/null; then
  if systemd-run --user --scope --quiet -p MemoryMax=$LIMIT true >/dev/null 2>"$TMP/why"; then
    systemd-run --user --scope --quiet -p MemoryMax=$LIMIT "$RAYCAST" "${ARGS[@]}" >"$TMP/stdout" 2>"$TMP/stderr"
    status=$?
    ran="systemd-run --user --scope -p MemoryMax=$LIMIT"
  else
    reasons+=("systemd-run --user --scope: $(head -c 200 "$TMP/why")")
  fi
else
  reasons+=("systemd-run is not installed")
fi
# Runs raycast in a new child of the cgroup folder BASE with LIMIT written into its LIMIT_FILE;
# says why not (in reasons) where the child cannot be made or limited.
run_in_child_cgroup() {
  local base=$1 limit_file=$2 kind=$3
  if ! mkdir "$base/raycast-test-$$" 2>"$TMP/why"; then
    reasons+=("cannot make a child of $base: $(head -c 200 "$TMP/why")")
    return
  fi
  CHILD="$base/raycast-test-$$"
  if ! echo "$LIMIT" >"$CHILD/$limit_file" 2>/dev/null; then
    reasons+=("cannot set $limit_file in $CHILD")
    return
  fi
  (echo "$BASHPID" >"$CHILD/cgroup.procs" && exec "$RAYCAST" "${ARGS[@]}") >"$TMP/stdout" 2>"$TMP/stderr"
  status=$?
  ran="the cgroup $kind folder $CHILD with $limit_file $LIMIT"
}
# 2. A child of our own cgroup v2 folder, where it is delegated to us (memory controller on).
if [ -z "$ran" ]; then
  own=$(sed -n 's/^0:://p' /proc/self/cgroup)
  base="/sys/fs/cgroup${own%/}"
  if [ -z "$own" ] || [ ! -f "$base/cgroup.subtree_control" ]; then
    reasons+=("no cgroup v2 folder of this process under /sys/fs/cgroup")
  elif ! grep -qw memory "$base/cgroup.subtree_control"; then
    reasons+=("the memory controller is not enabled for the children of $base")
  else
    run_in_child_cgroup "$base" memory.max v2
  fi
fi
# 3. A child of our own cgroup v1 memory folder, where this user may make one (root, say).
if [ -z "$ran" ]; then
  [ -n "$CHILD" ] && rmdir "$CHILD" 2>/dev/null && CHILD=""
  own_v1=$(sed -n 's/^[0-9]*:memory://p' /proc/self/cgroup)
  base_v1="/sys/fs/cgroup/memory${own_v1%/}"
  if [ -z "$own_v1" ] || [ ! -f "$base_v1/memory.limit_in_bytes" ]; then
    reasons+=("no cgroup v1 memory folder of this process under /sys/fs/cgroup/memory")
  else
    run_in_child_cgroup "$base_v1" memory.limit_in_bytes v1
  fi
fi
if [ -z "$ran" ]; then
  echo "SKIP: no cgroup with a memory limit can be made here:"
  printf '  %s\n' "${reasons[@]}"
  exit 77
fi

echo "ran in $ran: exit $status"
sed 's/^/  stderr: /' "$TMP/stderr"
[ "$status" = 2 ] || { echo "FAIL: exit $status, not 2"; exit 1; }
grep -q '^raycast: a 6000x6000 image needs about 3.4 GB for its buffers (95 bytes a pixel), more than the .* available (cgroup ' \
  "$TMP/stderr" || { echo "FAIL: the message does not give the estimate and name the cgroup"; exit 1; }
[ ! -e "$TMP/out" ] || { echo "FAIL: the output folder was made"; exit 1; }
echo "ok: refused with exit 2, naming the cgroup, nothing written"
