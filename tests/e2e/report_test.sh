#!/usr/bin/env bash
# report/generate end to end on a tiny sweep: it runs and writes its two pages (the lab report,
# README.md, in the course report's outline, and the engineering record, BENCHMARKS.md),
# results.json and the figures into a temporary folder two levels deep. Every relative link of
# both pages resolves there (and for the same pages made for report/ itself), every number of the
# lab report traces to results.json, and the committed report/ is left untouched.
#
#   tests/e2e/report_test.sh REPO_ROOT [RAYCAST RAYCAST_BENCH]
#
# With the two binaries (CTest passes this build's), nothing is rebuilt; without them the
# generator builds its own Release copy in the temporary folder.
set -euo pipefail

root=$(cd "$1" && pwd)
raycast=${2:-}
bench=${3:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/report-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
out="$tmp/x/y"  # not report/'s depth, so links that assume report/ break
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

checksums() { (cd "$root/report" && find . -type f ! -path '*/__pycache__/*' -print0 | sort -z | xargs -0 sha256sum); }
before=$(checksums)

args=(--tiny --out "$out")
if [[ -n "$raycast" ]]; then args+=(--raycast "$raycast" --bench "$bench"); else args+=(--build-dir "$tmp/build"); fi
if ! "$root/report/generate" "${args[@]}" >"$tmp/log" 2>&1; then
  cat "$tmp/log" >&2
  echo "FAIL: report/generate ${args[*]} exited with an error" >&2
  exit 1
fi

page="$out/README.md"
record="$out/BENCHMARKS.md"
[[ -s "$page" ]] || { echo "FAIL: no README.md in $out" >&2; exit 1; }
[[ -s "$record" ]] || { echo "FAIL: no BENCHMARKS.md in $out" >&2; exit 1; }

# The headings of a page, in this order and no others at their levels (# to ###).
check_outline() {  # check_outline PAGE HEADING...
  local file=$1
  shift
  diff <(grep -E '^#{1,3} ' "$file") <(printf '%s\n' "$@") >&2 ||
    fail "$file: not the outline above (< page, > expected)"
}
# The lab report follows the course report's outline; the engineering record holds the rest.
check_outline "$page" "# Ray casting — Project 1: the lab report" "## Libraries" "## Ray casting" \
  "## Intersection detection" "## BVH tree" "### The timing table" "### Where the tree starts to pay" \
  "## Image processing" "## Beyond the course" "## One ray's walk" "## How it was made"
check_outline "$record" "# Ray casting: the engineering record" "## Our BVH and Embree" "## Timing on every core" \
  "## The accelerator comparison" "## Against Embree as its users use it" "## The crossover sweep" "## Memory" "## The window's frame rate" \
  "## Where the work goes: the cost image and the tree's boxes" "## One ray's walk, step by step" \
  "## Discussion"
lines=$(wc -l <"$page")
[[ $lines -le 250 ]] || fail "README.md has $lines lines, more than 250"
grep -qF "A tiny run" "$page" || fail "a tiny run's page does not say it is one"
grep -qF "| the course report |" "$page" || fail "the timing table has no row of the course report's numbers"
if grep -nwiE "theirs|their scene|their machine" "$page" "$record"; then
  fail "the course report's numbers are called theirs: the reader is writing that report"
fi
grep -qE "KdBVH is faster|no crossover" "$page" || fail "no crossover sentence"
grep -qE "BVH is faster|no crossover\*\* for the BVH" "$page" || fail "no crossover sentence for the BVH"
for target in "1.25× \`--accel embree\`" "1.00× Embree's \`rtcIntersect1\` (HIGH)" "1.05× the BVH query frame" \
  "1.00× Embree's \`rtcIntersect8\`" "1.00× Embree's default (MEDIUM) build" "2.0 ns per ray–shape test" "60 fps" \
  "300 bytes per triangle"; do
  grep -qF "$target" "$record" || fail "the targets table does not state '$target'"
done
# Two frame-rate rows: the course's window size and the window twice its size.
[[ $(grep -cF "| \`--fly\` with the BVH ≥" "$record") -eq 2 ]] || fail "the targets table has not two --fly rows"
# Every number of the lab report is fixed text or a value of results.json; the check itself
# fails on a number that is neither.
python3 "$root/tests/e2e/report_numbers.py" "$page" "$out/results.json" "$root/report" >&2 ||
  fail "README.md has numbers that results.json does not hold"
(cat "$page"; echo "| made up | 12,345.67 |") >"$tmp/made_up.md"
if python3 "$root/tests/e2e/report_numbers.py" "$tmp/made_up.md" "$out/results.json" "$root/report" >/dev/null; then
  fail "report_numbers.py passed a number that is in no template and not in results.json"
fi

# No template leftovers: placeholders, braces, missing numbers.
if grep -nE '[{}$]' "$page" "$record"; then fail "a page has template leftovers ({, } or \$)"; fi
if grep -niwE 'nan|none|null|todo|inf' "$page" "$record"; then fail "a page has a missing number or a TODO"; fi

# The figures and images exist, are non-empty and are what their names say.
for image in crossover.png diffuse.png depth.png normal.png walk_kdbvh.png walk_bvh.png; do
  if [[ ! -s "$out/$image" ]]; then fail "$image is missing or empty"; continue; fi
  [[ "$(head -c 8 "$out/$image" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] || fail "$image is not a PNG"
done
[[ -s "$out/crossover.svg" ]] && grep -q "<svg" "$out/crossover.svg" || fail "crossover.svg is missing or not SVG"

# Every relative link of the page, its anchor stripped, names a file or folder that exists from
# where the page is: here, and (the same results, written for it) in report/ itself.
check_links() {  # check_links PAGE FOLDER: at least 5 links into the repository and 5 beside it
  python3 - "$1" "$2" <<'PY' || fail "$1 (for $2) has links that do not resolve"
import os, re, sys
page, folder = sys.argv[1], sys.argv[2]
links = [t for t in re.findall(r"\]\(([^)\s]+)\)", open(page).read()) if not re.match(r"[a-z]+:|#", t)]
broken = [t for t in links if os.path.isabs(t) or not os.path.exists(os.path.join(folder, t.split("#")[0]))]
for t in broken:
    print("broken link: %s (from %s)" % (t, folder), file=sys.stderr)
into_repository = [t for t in links if t.startswith("../")]
beside = [t for t in links if "/" not in t]
if len(into_repository) < 5 or len(beside) < 5:
    sys.exit("only %d links into the repository and %d beside the page: the pattern missed them"
             % (len(into_repository), len(beside)))
sys.exit(1 if broken else 0)
PY
}
check_links "$page" "$out"
check_links "$record" "$out"
mkdir "$tmp/for_report"
python3 "$root/report/write_readme.py" "$out/results.json" "$root" "$root/report" "$tmp/for_report" ||
  fail "write_readme.py could not write the pages for report/"
check_links "$tmp/for_report/README.md" "$root/report"
check_links "$tmp/for_report/BENCHMARKS.md" "$root/report"

# The commit row says whether src/ had uncommitted changes, as git counts them now.
if changed=$(git -C "$root" status --porcelain -- src CMakeLists.txt 2>/dev/null | wc -l) &&
   git -C "$root" rev-parse --git-dir >/dev/null 2>&1; then
  if [[ $changed -eq 0 ]]; then state="src/ as committed"; else state="src/ with uncommitted changes: $changed file"; fi
  grep -qF "$state" "$page" || fail "the commit row does not say '$state'"
fi

# results.json parses and holds every number the page is made from.
python3 - "$out/results.json" <<'PY' || fail "results.json is not well formed"
import json, sys
r = json.load(open(sys.argv[1]))
def need(obj, *path):
    for key in path:
        if not isinstance(obj, dict) or key not in obj:
            sys.exit("results.json lacks " + ".".join(path))
        obj = obj[key]
    return obj
for path in [("report", "commit"), ("report", "src_uncommitted_files"), ("report", "date_utc"), ("machine", "cpu_model"), ("machine", "cxx_flags"),
             ("machine", "compiler"), ("bench", "settings", "width"), ("bench", "bvh_stats", "nodes"),
             ("bench", "bvh_stats", "depth"), ("bench", "bvh_stats", "build_median_ms"),
             ("timing_one_thread", "linear_ms"), ("timing_one_thread", "kdbvh_ms"), ("timing_one_thread", "kdbvh_speedup"),
             ("timing_all_threads", "threads"), ("images", "render", "shapes"), ("images", "depth_range"),
             ("timing_one_thread", "bvh_ms"), ("timing_one_thread", "embree_ms"), ("timing_one_thread", "bvh_vs_kdbvh"),
             ("compare", "accelerators"), ("fly", "bvh", "median_fps"), ("fly", "embree", "p95_ms"),
             ("course", "linear_ms")]:
    need(r, *path)
assert need(r, "report", "mode") == "tiny", "mode is not tiny"
assert need(r, "timing_one_thread", "threads") == 1, "the first table is not single-threaded"
kinds = [s["kind"] for s in need(r, "bench", "sweeps")]
assert kinds == ["spheres", "triangles"], "sweeps are %s" % kinds
for sweep in r["bench"]["sweeps"]:
    assert len(sweep["points"]) >= 3, "fewer than three N in the %s sweep" % sweep["kind"]
    assert sweep["crossover"]["status"] in ("between", "at_first", "not_reached")
    assert "crossover_bvh" in sweep, "no crossover_bvh in the %s sweep" % sweep["kind"]
    for p in sweep["points"]:
        assert p["validated"] and p["kdbvh_ms"] > 0 and p["nodes"] == max(p["n"] - 1, 0), p
        assert sorted(a["accel"] for a in p["accels"]) == ["bvh", "embree", "kdbvh", "linear"], p["accels"]
scenes = [e["scene"] for e in r["compare"]["accelerators"]]
assert scenes == ["scenes/testscene.scn", "scenes/bunny_closeup.scn"], "comparison scenes are %s" % scenes
for entry in r["compare"]["accelerators"]:
    kinds = {k["accel"]: k for k in entry["kinds"]}
    assert sorted(kinds) == ["bvh", "embree", "kdbvh", "linear"], sorted(kinds)
    assert entry["shapes"] > 0 and "load" in entry, entry["scene"]
    for k in kinds.values():
        assert k["vs_embree"] > 0 and k["cpu_vs_embree"] > 0 and "scaling" in k, k
    assert kinds["linear"]["ns_per_shape_test"] > 0
assert sorted(r["fly"]) == ["bvh", "embree", "kdbvh", "linear"], sorted(r["fly"])
# One ray's walk: both trees walked the same pixel and reached the same hit, on the bunny (the
# close-up's first shapes), and the counts the page quotes are those of the steps.
walks = need(r, "walk", "kinds")
assert list(walks) == ["kdbvh", "bvh"], list(walks)
assert walks["kdbvh"]["pixel"] == walks["bvh"]["pixel"], [w["pixel"] for w in walks.values()]
bunny = [e for e in r["compare"]["accelerators"] if e["scene"] == "scenes/bunny_closeup.scn"][0]["triangles"]
for kind, w in walks.items():
    boxes = [s for s in w["steps"] if s["kind"] == "box"]
    assert w["steps_known"] and w["box_tests"] == len(boxes), kind
    assert w["shape_tests"] == len(w["steps"]) - len(boxes) == w["shapes_hit"] + w["shapes_farther"] + w["shapes_missed"], kind
    assert w["box_tests"] == w["boxes_opened"] + w["boxes_skipped"] + w["boxes_missed"], kind
    assert w["hit"] is not None and 0 <= w["hit"]["shape"] < bunny, (kind, w["hit"])
    assert w["steps"][w["hit_step"] - 1]["shape"] == w["hit"]["shape"], kind
assert walks["kdbvh"]["hit"]["shape"] == walks["bvh"]["hit"]["shape"] and walks["kdbvh"]["hit"]["t"] == walks["bvh"]["hit"]["t"]
# The yardstick: every comparison scene measured, each Embree frame within the 0.1 % rule, and
# each worst ratio the largest of the scenes' own.
yardstick = need(r, "yardstick", "scenes")
assert len(yardstick) >= len(r["compare"]["accelerators"]), len(yardstick)
for scene in yardstick:
    for frame in scene["frames"]:
        assert frame["other_shape_pixels"] * 1000 <= scene["hit_pixels"], (scene["scene"], frame)
        assert len(frame["wall_ms"]) >= 1 and frame["median_ms"] > 0, frame
for worst in r["yardstick"]["worst"]:
    assert worst["value"] == max(s["ratios"][worst["ratio"]] for s in yardstick), worst
PY
cmp -s "$out/walk_kdbvh.png" "$out/walk_bvh.png" && fail "the two trees' walks drew the same picture"

after=$(checksums)
[[ "$before" == "$after" ]] || fail "the committed report/ changed"

if [[ $failures -gt 0 ]]; then
  echo "$failures check(s) failed; the generator's output was:" >&2
  cat "$tmp/log" >&2
  exit 1
fi
echo "report_test: the tiny report is well formed and the committed one is untouched"
