#!/usr/bin/env bash
# Each fuzz target's seeds, and the two ways of running a target on them:
#
#   fuzz.sh replay BINARY                every seed once, through the target's replay driver
#                                        (replay_NAME, built by any compiler)
#   fuzz.sh run BINARY SECONDS [CORPUS]  libFuzzer (fuzz_NAME, clang) for SECONDS from the seeds and
#                                        CORPUS, where new inputs are kept (made if missing; a
#                                        temporary folder, removed after, when none is named)
#
# `run` fails on any finding in raycast's process: a crash, a failed property, a leak, a hang
# (-timeout) or a runaway allocation, each saved as fuzz-findings/NAME-KIND-HASH in the current
# folder. Reproduce one with `BINARY FILE`; shrink it with `BINARY -minimize_crash=1 -runs=100000
# FILE`. A sanitizer report from the mesh loader's child is not a finding (the child's death is
# a MeshError, the behaviour under test); their count is printed, the reports are in the log.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)

usage() { echo "usage: fuzz.sh replay BINARY | fuzz.sh run BINARY SECONDS [CORPUS]" >&2; exit 2; }
[ $# -ge 2 ] || usage
mode=$1
binary=$2
name=$(basename "$binary")
name=${name#replay_}
name=${name#fuzz_}

# The seeds: the repository's scenes, meshes and fixtures (tests/data/broken/ too), and the
# target's own few in corpus/NAME/. Folders are read recursively.
seeds=()
case $name in
  scene_file | mesh_file) seeds+=("$root/scenes" "$root/tests/data") ;;
  mesh_transfer) ;;  # only its own: encodings as mesh_transfer.cpp writes them
  *) echo "fuzz.sh: no target named '$name'" >&2; exit 2 ;;
esac
[ -d "$root/tests/fuzz/corpus/$name" ] && seeds+=("$root/tests/fuzz/corpus/$name")

# The longest input libFuzzer makes or reads (a longer seed is cut): 4 KB is twice the longest
# scene file (allowed 16 KB, inputs grew to 35 mesh lines, each a child process, and a 10-minute
# run slowed from 175 to 29 inputs a second); 64 KB holds every mesh fixture, and the start of
# the bunny and the torus knot.
case $name in
  scene_file) max_len=4096 ;;
  mesh_file) max_len=65536 ;;
  mesh_transfer) max_len=4096 ;;
esac

if [ "$mode" = replay ]; then
  [ $# -eq 2 ] || usage
  exec "$binary" "${seeds[@]}"
fi
[ "$mode" = run ] && [ $# -ge 3 ] && [ $# -le 4 ] || usage
seconds=$3
corpus=${4:-}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/raycast_fuzz_$name.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
if [ -z "$corpus" ]; then corpus="$scratch/corpus"; fi
mkdir -p "$corpus" fuzz-findings
log="$PWD/fuzz-$name.log"
findings_before=$(ls fuzz-findings)

echo "fuzz.sh: $name for $seconds s from ${seeds[*]#$root/} (log: $log)"
status=0
"$binary" "$corpus" "${seeds[@]}" -max_total_time="$seconds" -max_len="$max_len" -timeout=30 \
  -print_final_stats=1 -artifact_prefix="$PWD/fuzz-findings/$name-" >"$log" 2>&1 || status=$?

grep -E '^#[0-9]+[[:space:]]+DONE|^stat::' "$log" || true
child_reports=$(grep -cE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$log" || true)
[ "$status" -ne 0 ] || [ "$child_reports" -eq 0 ] ||
  echo "fuzz.sh: $child_reports sanitizer reports from the mesh loader's child (each became a MeshError); see $log"
findings_after=$(ls fuzz-findings)
if [ "$status" -ne 0 ] || [ "$findings_after" != "$findings_before" ]; then
  tail -n 60 "$log"
  echo "fuzz.sh: FINDING in $name (libFuzzer exit status $status); new files in $PWD/fuzz-findings:"
  comm -13 <(echo "$findings_before") <(echo "$findings_after")
  exit 1
fi
echo "fuzz.sh: $name: no finding in $seconds s"
