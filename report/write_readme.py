#!/usr/bin/env python3
"""Writes the report's README.md (stdout) from results.json and README.template.md.

Usage: write_readme.py results.json REPO_ROOT OUT_DIR

The template holds the prose that does not depend on numbers; everything else, numbers and the
sentences built around them, is made here from results.json. Every file and test the page
cites is checked to exist, so the page cannot drift from the code. The page will live in OUT_DIR:
its links into the repository are made relative to that folder. Standard library only.
"""
import json
import math
import os
import pathlib
import re
import string
import sys

# shape, .scn command, intersection, bounding box, source, test file, the tests that check it
SHAPES = [
    ("sphere", "sphere C r",
     "‖o + t d − C‖² = r², a quadratic in t; the root that adds two same-signed terms is computed "
     "first and the other from Vieta's product, so neither cancels",
     "C − (r, r, r) to C + (r, r, r)", "src/shapes/sphere.cpp", "tests/shapes/sphere_test.cpp",
     ["Sphere: bounds are the centre plus and minus the radius",
      "Sphere: a ray from outside hits the near side with the outward normal"]),
    ("box", "box P D",
     "slab test: the overlap of the three t-ranges between each pair of face planes, entered at "
     "the largest entry and left at the smallest exit",
     "min(P, P + D) to max(P, P + D), component-wise", "src/shapes/box.cpp", "tests/shapes/box_test.cpp",
     ["Box: bounds are the two corners, ordered", "Box: a negative diagonal spans the same box"]),
    ("cylinder", "cylinder B A r",
     "the side is a quadratic in the plane perpendicular to the axis, kept where 0 ≤ (p − B)·â ≤ ‖A‖; "
     "the two end discs are planes kept within r of their centres; the nearest candidate wins",
     "min(B, B + A) − (r, r, r) to max(B, B + A) + (r, r, r): both end centres grown by r, loose for "
     "a tilted axis but never too small", "src/shapes/cylinder.cpp", "tests/shapes/cylinder_test.cpp",
     ["Cylinder: bounds are the end centres grown by the radius",
      "Cylinder: a ray along the axis hits the near cap"]),
    ("triangle", "mesh FILE …",
     "Möller–Trumbore: o + t d = a + u e₁ + v e₂ solved by Cramer's rule, inside when u, v ≥ 0 and "
     "u + v ≤ 1; the normal blends the vertex normals by (1 − u − v, u, v)",
     "min(a, b, c) to max(a, b, c), component-wise", "src/shapes/triangle.cpp", "tests/shapes/triangle_test.cpp",
     ["Triangle: bounds are the vertices' component-wise extremes",
      "Triangle: a ray through the inside hits with the vertex normal"]),
]


def ms(value):
    """Milliseconds as the tables show them: thousands separated, about three significant digits."""
    if value is None:
        return "not timed"
    if value >= 1000:
        return "{:,.0f}".format(value)
    if value >= 100:
        return "%.0f" % value
    if value >= 10:
        return "%.1f" % value
    if value >= 1:
        return "%.2f" % value
    return "%.3g" % value


def factor(value):
    if value < 0.1:
        return "%.2g" % value
    return "%.0f" % value if value >= 100 else "%.1f" % value if value >= 10 else "%.2f" % value


def plural(n, word, words=None):
    """"1 pass", "5 passes"."""
    return "%d %s" % (n, word if n == 1 else (words or word + "s"))


def count(value):
    return "{:,}".format(int(value))


def thousands(value):
    return "{:,}".format(value)


def check_cited(root, path, tests=()):
    """Fails the generation when the page would cite a file or test that is not there."""
    text = (root / path).read_text()
    for name in tests:
        if '"%s"' % name not in text:
            sys.exit("write_readme.py: %s has no test named \"%s\"" % (path, name))


def shapes_table(root):
    rows = ["| shape | `.scn` | intersection (as implemented) | bounding box | code | checked by |",
            "|---|---|---|---|---|---|"]
    for name, command, hit, box, source, test_file, tests in SHAPES:
        check_cited(root, source)
        check_cited(root, test_file, tests)
        quoted = "; ".join('"%s"' % t for t in tests)
        rows.append("| %s | `%s` | %s | %s | [%s](../%s) | [%s](../%s): %s |" % (
            name, command, hit, box, pathlib.Path(source).name, source, pathlib.Path(test_file).name, test_file, quoted))
    return "\n".join(rows)


KINDS = ["linear", "kdbvh", "bvh", "embree"]
NAMES = {"linear": "linear list", "kdbvh": "KdBVH", "bvh": "BVH (ours)", "embree": "Embree"}


def timing_table(timing):
    kinds = [k for k in KINDS if k + "_ms" in timing]
    rows = ["| pass | " + " | ".join(NAMES[k] + ", ms" for k in kinds) + " |",
            "|---:|" + "---:|" * len(kinds)]
    for i in range(timing["passes"]):
        rows.append("| %d | %s |" % (i + 1, " | ".join(ms(timing[k + "_ms"][i]) for k in kinds)))
    rows.append("| average | %s |" % " | ".join(ms(timing[k + "_avg_ms"]) for k in kinds))
    rows.append("| median | %s |" % " | ".join(ms(timing[k + "_median_ms"]) for k in kinds))
    rows.append("| build, ms (apart from the passes) | %s |" % " | ".join(ms(timing[k + "_build_ms"]) for k in kinds))
    rows.append("| **factor vs the linear list** (averages) | %s |" % " | ".join(
        "1" if k == "linear" else "**%s**" % factor(timing[k + "_speedup"]) for k in kinds))
    rows.append("| factor vs the linear list (medians) | %s |" % " | ".join(
        "1" if k == "linear" else factor(timing["linear_median_ms"] / timing[k + "_median_ms"]) for k in kinds))
    rows.append("| factor vs the KdBVH (averages) | %s |" % " | ".join(
        factor(timing["kdbvh_avg_ms"] / timing[k + "_avg_ms"]) for k in kinds))
    return "\n".join(rows)


def course_table(one, everything, course):
    size = "%d×%d" % (one["width"], one["height"])
    rows = ["| | linear list, ms | KdBVH, ms | factor | BVH (ours), ms | factor | Embree, ms | factor |",
            "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for timing in (one, everything):
        rows.append("| ours: %s, %s, average of %s | %s | %s | %s | %s | %s | %s | %s |" % (
            size, plural(timing["threads"], "thread"), plural(timing["passes"], "pass", "passes"),
            ms(timing["linear_avg_ms"]), ms(timing["kdbvh_avg_ms"]), factor(timing["kdbvh_speedup"]),
            ms(timing["bvh_avg_ms"]), factor(timing["bvh_speedup"]),
            ms(timing["embree_avg_ms"]), factor(timing["embree_speedup"])))
    rows.append("| **theirs**: the course report | %s | %s | %s | — | — | — | — |" % (
        thousands(course["linear_ms"]), thousands(course["kdbvh_ms"]), thousands(course["speedup"])))
    return "\n".join(rows)


def verdict(value, target, at_most=True):
    """"met" or "missed by N %" for a measured value against its target."""
    met = value <= target if at_most else value >= target
    if met:
        return "**met**"
    return "**missed** by %.0f %%" % (100.0 * (value / target - 1) if at_most else 100.0 * (1 - value / target))


def compare_table(entry):
    rows = ["| | build ms | 1 thread ms | 1 thread CPU ms | Mrays/s | %d threads ms | Mrays/s | vs Embree | "
            "vs Embree, CPU time | box tests / ray | shape tests / ray | scaling 1 → %d |" % (entry["threads"], entry["threads"]),
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for k in entry["kinds"]:
        tests = k["tests_per_ray"]
        scaling = k["scaling"]
        rows.append("| %s | %s | %s | %s | %.3g | %s | %.3g | %s | %s | %s | %s | %.2f×%s |" % (
            NAMES[k["accel"]], ms(k["build_ms"]), ms(k["one_thread_median_ms"]), ms(k["one_thread_cpu_median_ms"]),
            k["one_thread_mrays_per_s"], ms(k["all_threads_median_ms"]),
            entry["width"] * entry["height"] / (k["all_threads_median_ms"] * 1e3),
            factor(k["vs_embree"]) + "×" if k["vs_embree"] is not None else "—",
            factor(k["cpu_vs_embree"]) + "×" if k["cpu_vs_embree"] is not None else "—",
            count_or_fraction(tests["box_tests"]) if tests else "not counted",
            count_or_fraction(tests["shape_tests"]) if tests else "not counted",
            scaling["speedup"], " (too loaded to tell)" if scaling["too_loaded_to_tell"] else ""))
    return "\n".join(rows)


def count_or_fraction(value):
    return "{:,.0f}".format(value) if value >= 1000 else "%.1f" % value


def compare_sections(compare):
    parts = []
    for entry in compare["accelerators"]:
        passes = len(entry["kinds"][-1]["one_thread_ms"])
        parts.append("**`%s`** at %d×%d: %s shapes (%s triangles), %s of the %s pixels hit; medians of %s "
                     "(the linear list: one):" % (
                         entry["scene"], entry["width"], entry["height"], count(entry["shapes"]),
                         count(entry["triangles"]), count(entry["hit_pixels"]), count(entry["width"] * entry["height"]),
                         plural(passes, "pass", "passes")))
        parts.append("")
        parts.append(compare_table(entry))
        parts.append("")
        parts.append("The benchmark's verdict on the machine's load: %s." % entry["load"]["note"])
        parts.append("")
        parts.append(counting_sentence(entry))
        parts.append("")
    return "\n".join(parts)


def counting_sentence(entry):
    """What counting the tests costs: the same rays one at a time, uncounted and counted."""
    rows = []
    for k in entry["kinds"]:
        if k["counted_median_ns"] is None:
            continue
        uncounted, counted = k["uncounted_median_ns"], k["counted_median_ns"]
        rows.append("%s %s ns uncounted, %s counted (%.2f×, %s rays)" % (
            NAMES[k["accel"]], ns(uncounted), ns(counted), counted / uncounted, count(k["counting_rays"])))
    return ("What counting costs: the same rays, spread over the frame, traced one at a time on one thread "
            "through the normal query and through the counting one, alternating, CPU time per ray (medians; "
            "the linear list, one pass): %s. The renderer's passes use the uncounted query." % "; ".join(rows))


def ns(value):
    return "{:,.0f}".format(value) if value >= 100 else "%.1f" % value


def kind_of(entry, accel):
    return next(k for k in entry["kinds"] if k["accel"] == accel)


def targets_table(r):
    targets = r["targets"]
    max_ratio = targets["bvh_vs_embree_max"]
    max_ns = targets["linear_ns_per_test_max"]
    min_fps = targets["fly_bvh_median_fps_min"]
    max_bytes = targets["bytes_per_triangle_max"]
    min_scaling = targets["scaling_one_to_two_threads_min"]
    compare = r["compare"]["accelerators"]
    rows = ["| target (issue 8) | measured | |", "|---|---|---|"]
    for entry in compare:
        bvh = kind_of(entry, "bvh")
        rows.append("| BVH ≤ %.2f× Embree per frame, one thread, `%s` | %.2f× (wall-clock medians); %.2f× (thread "
                    "CPU-time medians) | %s |" % (max_ratio, entry["scene"], bvh["vs_embree"],
                                                 bvh["cpu_vs_embree"], verdict(bvh["vs_embree"], max_ratio)))
    default = compare[0]
    linear = kind_of(default, "linear")
    rows.append("| linear list ≤ %.1f ns per ray–shape test, one thread, `%s` | %.2f ns (%s ms for %s rays × %s "
                "shapes, one timed frame) | %s |" % (
                    max_ns, default["scene"], linear["ns_per_shape_test"], ms(linear["one_thread_median_ms"]),
                    count(default["width"] * default["height"]), count(default["shapes"]),
                    verdict(linear["ns_per_shape_test"], max_ns)))
    bvh, embree = kind_of(default, "bvh"), kind_of(default, "embree")
    rows.append("| BVH build ≤ Embree's, `%s` | %s ms against %s ms | %s |" % (
        default["scene"], ms(bvh["build_ms"]), ms(embree["build_ms"]), verdict(bvh["build_ms"], embree["build_ms"])))
    fly = r["fly"].get("bvh")
    if fly:
        rows.append("| `--fly` with the BVH ≥ %d fps median, %d×%d, %s | %.0f fps | %s |" % (
            min_fps, fly["width"], fly["height"], plural(fly["threads"], "thread"), fly["median_fps"],
            verdict(fly["median_fps"], min_fps, at_most=False)))
    mesh = r["mesh_memory"]
    if mesh["runs"]:
        per_triangle = {kind: run["bytes_per_triangle"] for kind, run in mesh["runs"].items()}
        rows.append("| a whole run, scene + accelerator, ≤ %d bytes per triangle, a %s-triangle mesh | %s | %s |" % (
            max_bytes, count(mesh["triangles"]),
            ", ".join("%s %.0f" % (NAMES[kind], per_triangle[kind]) for kind in KINDS if kind in per_triangle),
            verdict(max(per_triangle.values()), max_bytes)))
    loaded = any(e["load"]["too_loaded_to_tell"] for e in compare)
    scalings = ", ".join("%s %.2f×" % (NAMES[k["accel"]], k["scaling"]["speedup"]) for k in default["kinds"])
    rows.append("| 1 → 2 threads ≥ %.2f× on an idle machine, `%s` | %s | %s |" % (
        min_scaling, default["scene"], scalings,
        "the machine was too loaded to tell" if loaded else
        verdict(min(k["scaling"]["speedup"] for k in default["kinds"]), min_scaling, at_most=False)))
    return "\n".join(rows)


def memory_rows(bench):
    """Bytes per triangle at the largest N of the triangle sweep: the scene's shapes and each accelerator."""
    sweep = next((s for s in bench["sweeps"] if s["kind"] == "triangles"), None)
    if sweep is None or not sweep["points"]:
        return None
    top = sweep["points"][-1]
    scene_bytes = top["scene_memory"]["bytes_per_shape"]
    accels = [{"accel": a["accel"], "bytes": a["memory"]["bytes_per_shape"],
               "total": scene_bytes + a["memory"]["bytes_per_shape"], "trusted": a["memory"]["trusted"]}
              for a in top["accels"]]
    return {"n": top["n"], "scene": scene_bytes, "scene_trusted": top["scene_memory"]["trusted"], "accels": accels,
            "all_together": scene_bytes + sum(a["bytes"] for a in accels)}


def memory_section(r):
    max_bytes = r["targets"]["bytes_per_triangle_max"]
    mesh = r["mesh_memory"]
    rows = ["| accelerator | peak resident set | bytes per triangle | ≤ %d? |" % max_bytes, "|---|---:|---:|---|"]
    for kind in KINDS:
        if kind not in mesh["runs"]:
            continue
        run = mesh["runs"][kind]
        rows.append("| %s | %.0f MB | %.0f | %s |" % (
            NAMES[kind], run["max_resident_bytes"] / 1e6, run["bytes_per_triangle"],
            verdict(run["bytes_per_triangle"], max_bytes)))
    text = ("Whole runs of `raycast --write` on a sphere of %s triangles (`scripts/make_sphere_ply`, a binary PLY "
            "with normals, as a scanned model would be), one per accelerator, each measured by the kernel's peak "
            "resident set of the process (`report/peak_memory.py`): everything a machine must hold, the program "
            "and its libraries (about 60 MB whatever the scene) included:\n\n%s" % (count(mesh["triangles"]),
                                                                                     "\n".join(rows)))
    memory = memory_rows(r["bench"])
    if memory is None:
        return text
    parts = ["| | bytes per triangle | measured by |", "|---|---:|---|",
             "| the sweep scene's triangles | %.0f | %s |" % (memory["scene"], memory["scene_trusted"])]
    for m in memory["accels"]:
        parts.append("| %s | %.0f | %s |" % (NAMES[m["accel"]], m["bytes"], m["trusted"]))
    return text + ("\n\nWhat each part holds, from the triangle sweep at its largest N, %s random triangles: the "
                   "benchmark measured each structure as it built it, the larger of the heap's and the resident "
                   "set's growth per triangle (\"measured by\"; the sweep's `memory_note` in results.json says "
                   "why):\n\n%s" % (count(memory["n"]), "\n".join(parts)))


def fly_table(fly):
    rows = ["| accelerator | frames | median ms | 95th percentile ms | median fps | build ms |",
            "|---|---:|---:|---:|---:|---:|"]
    for kind in KINDS:
        if kind not in fly:
            continue
        f = fly[kind]
        rows.append("| %s | %d | %s | %s | %s | %s |" % (
            NAMES[kind], f["frames"], ms(f["median_ms"]), ms(f["p95_ms"]),
            "%.0f" % f["median_fps"] if f["median_fps"] >= 10 else "%.2g" % f["median_fps"], ms(f["build_ms"])))
    return "\n".join(rows)


def accel_ms(point, kind):
    """A sweep point's ms per frame for one accelerator, None where it was not timed."""
    for a in point["accels"]:
        if a["accel"] == kind:
            return a.get("ms") if a.get("timed") else None
    return None


def accel_build_ms(point, kind):
    return next((a["build_ms"] for a in point["accels"] if a["accel"] == kind), None)


def sweep_tables(bench):
    settings = bench["settings"]
    parts = []
    for sweep in bench["sweeps"]:
        parts.append("**%s**, ms per frame (%d×%d, one thread, median of %s) and build ms:" % (
            sweep["kind"].capitalize(), settings["width"], settings["height"],
            plural(settings["passes"], "pass", "passes")))
        parts.append("")
        parts.append("| N | size | pixels hit | linear list | KdBVH | BVH | Embree | linear / KdBVH | linear / BVH | "
                     "KdBVH boxes | KdBVH depth | build: KdBVH | BVH | Embree |")
        parts.append("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for p in sweep["points"]:
            frame = {k: accel_ms(p, k) for k in KINDS}
            ratio = lambda k: factor(frame["linear"] / frame[k]) if frame["linear"] and frame[k] else "—"
            parts.append("| %s | %.3g | %.0f %% | %s | %s | %s | %s | %s | %s | %s | %d | %s | %s | %s |" % (
                count(p["n"]), p["size"], 100.0 * p["hit_pixels"] / p["rays"],
                ms(frame["linear"]), ms(frame["kdbvh"]), ms(frame["bvh"]), ms(frame["embree"]),
                ratio("kdbvh"), ratio("bvh"), count(p["nodes"]), p["depth"],
                ms(accel_build_ms(p, "kdbvh")), ms(accel_build_ms(p, "bvh")), ms(accel_build_ms(p, "embree"))))
        parts.append("")
    parts.append("Size is the sphere radius, or the half-width of the cube the triangle's vertices are drawn "
                 "from; pixels hit is the share of the frame's rays that hit a shape; \"not timed\" marks the "
                 "linear list above the N where it is timed.")
    return "\n".join(parts)


def crossover_sentence(sweep, key="crossover", tree="KdBVH"):
    kind, c = sweep["kind"], sweep[key]
    if c["status"] == "between":
        return ("**%s: the %s is faster from N ≈ %.0f on** (slower at N = %s, faster at N = %s and at every "
                "larger N measured)." % (kind.capitalize(), tree, c["n"], count(c["below_n"]), count(c["above_n"])))
    if c["status"] == "at_first":
        return "**%s: the %s is faster at every N measured**, from N = %s on." % (kind.capitalize(), tree, count(c["n"]))
    return ("**%s: no crossover** for the %s: it is not faster than the linear list at the largest N where both were "
            "timed." % (kind.capitalize(), tree))


def course_verdict(bench, course):
    claim = course["crossover_objects"]
    found = [(s["kind"], s["crossover"]["n"]) for s in bench["sweeps"] if s["crossover"]["status"] == "between"]
    if not found:
        return "No crossover between two sweep points was measured, so the course's %d cannot be compared." % claim
    verdicts = []
    for kind, n in found:
        ratio = n / claim
        if 0.5 <= ratio <= 2:
            verdicts.append("for %s, N ≈ %.0f is within a factor of two of it" % (kind, n))
        elif ratio < 0.5:
            verdicts.append("for %s the tree pays off earlier, at N ≈ %.0f, %.1f times fewer" % (kind, n, 1 / ratio))
        else:
            verdicts.append("for %s it pays off later, at N ≈ %.0f, %.1f times more" % (kind, n, ratio))
    return ("Against the course's claim of %d objects: %s. The crossover is a property of the scene (how many "
            "rays miss everything, how costly one shape's test is) and of the tree's fixed cost per ray, so only "
            "its order of magnitude carries over from one ray caster to another." % (claim, "; ".join(verdicts)))


def loglog_slope(points, key, low_n):
    """Least-squares slope of log(time) against log(N) over the points with N >= low_n."""
    xy = [(math.log(p["n"]), math.log(p[key])) for p in points if p["n"] >= low_n and p[key]]
    if len(xy) < 2:
        return None
    mx = sum(x for x, _ in xy) / len(xy)
    my = sum(y for _, y in xy) / len(xy)
    sxx = sum((x - mx) ** 2 for x, _ in xy)
    return sum((x - mx) * (y - my) for x, y in xy) / sxx if sxx > 0 else None


def growth_words(slope):
    if slope is None:
        return "too few points to say"
    if slope > 1.15:
        return "faster than proportional"
    if slope >= 0.85:
        return "about proportional"
    if slope >= 0.4:
        return "well below proportional"
    return "far below proportional"


def discussion(r):
    one, everything = r["timing_one_thread"], r["timing_all_threads"]
    shapes = r["images"]["render"]["shapes"]
    rays = one["width"] * one["height"]
    bench = r["bench"]
    settings = bench["settings"]
    paragraphs = []

    per_test_ns = one["linear_avg_ms"] * 1e6 / (shapes * rays)
    per_ray = lambda kind: one[kind + "_avg_ms"] * 1e3 / rays
    paragraphs.append(
        "**Where the time goes on the default scene.** On one thread a frame takes %s ms through the linear "
        "list, %s ms through the KdBVH, %s ms through our BVH and %s ms through Embree. The linear list makes %s "
        "ray–shape tests per frame (%s rays × %s shapes), %.2f ns each on average including the frame's own "
        "work, whatever the ray hits; the KdBVH spends %.2f µs per ray, our BVH %.3f µs and Embree %.3f µs, "
        "opening only the boxes along the ray. Every column includes making the rays and storing the three "
        "values of each pixel, the same work for all; the comparison above times the closest-hit queries alone." % (
            ms(one["linear_avg_ms"]), ms(one["kdbvh_avg_ms"]), ms(one["bvh_avg_ms"]), ms(one["embree_avg_ms"]),
            count(shapes * rays), count(rays), count(shapes), per_test_ns, per_ray("kdbvh"), per_ray("bvh"),
            per_ray("embree")))

    builds = ", ".join("%s %s ms" % (NAMES[k], ms(one[k + "_build_ms"])) for k in ("kdbvh", "bvh", "embree"))
    saved_ms = one["linear_avg_ms"] - one["bvh_avg_ms"]
    if 0 < one["bvh_build_ms"] < saved_ms:
        payback = ("Our BVH's build is %.2g %% of the %s ms one single-threaded frame saves against the linear "
                   "list, so it pays for itself within the first frame" % (100.0 * one["bvh_build_ms"] / saved_ms,
                                                                            ms(saved_ms)))
    elif saved_ms > 0:
        payback = ("At this image size one frame through our BVH saves only %s ms against the linear list, less "
                   "than its build, so it pays for itself only after %.1f frames" % (
                       ms(saved_ms), one["bvh_build_ms"] / saved_ms))
    else:
        payback = "At this image size our BVH saves nothing against the linear list, so its build is never paid back"
    paragraphs.append(
        "**The builds.** Over the %s shapes of the default scene `raycast --time` measured %s (the KdBVH's build "
        "alone, by `raycast_bench --bvh-stats`: %s ms, median of %s). %s; what a build costs matters most for "
        "scenes that change, where it is paid every frame." % (
            count(shapes), builds, ms(bench["bvh_stats"]["build_median_ms"]), plural(bench["bvh_stats"]["builds"], "build"),
            payback))

    threads = everything["threads"]
    if threads > 1:
        scaling = {k: one[k + "_avg_ms"] / everything[k + "_avg_ms"] for k in KINDS}
        if min(scaling.values()) >= 0.9 * threads:
            words = "close to the ideal %d: the rows are independent, so the frame divides between the cores" % threads
        else:
            words = ("short of the ideal %d, although the rows are independent: the machine was not idle, its "
                     "cores are shared (nproc counts virtual CPUs), or a frame is too short for the threads' "
                     "hand-off to vanish (see the comparison's CPU shares)" % threads)
        paragraphs.append(
            "**Threads.** With %d threads, against one: %s, %s." % (
                threads, ", ".join("%s %.2f×" % (NAMES[k], scaling[k]) for k in KINDS), words))
    else:
        paragraphs.append("**Threads.** This machine has one core, so the second table repeats the first.")

    growth = []
    for sweep in bench["sweeps"]:
        points = [dict(p, **{k + "_frame_ms": accel_ms(p, k) for k in KINDS}) for p in sweep["points"]]
        slopes = []
        for k in KINDS:
            # Over the top two decades of the N where the structure was timed.
            timed_n = [p["n"] for p in points if p[k + "_frame_ms"] is not None]
            low_n = max(1, max(timed_n) // 100) if timed_n else 1
            slope = loglog_slope(points, k + "_frame_ms", low_n)
            slopes.append("%s N^%s (%s, N %s to %s)" % (
                NAMES[k], "%.2f" % slope if slope is not None else "?", growth_words(slope), count(low_n),
                count(max(timed_n)) if timed_n else "?"))
        sentence = "for %s, %s" % (sweep["kind"], ", ".join(slopes))
        timed = [p for p in points if p["linear_frame_ms"] is not None and p["n"] >= 10]
        if len(timed) >= 2:
            per_test = lambda p: p["linear_frame_ms"] * 1e6 / (p["n"] * p["rays"])
            sentence += "; the linear list takes %.1f ns per ray–shape test at N = %s and %.1f ns at N = %s" % (
                per_test(timed[0]), count(timed[0]["n"]), per_test(timed[-1]), count(timed[-1]["n"]))
        growth.append(sentence)
    paragraphs.append(
        "**How cost grows with N.** Fitting a straight line to log time against log N over the top two decades "
        "of N where each was timed: %s. A list that tests every shape must grow in proportion to N once the fixed cost of "
        "each ray is small beside its N tests; a balanced tree adds one level per doubling of N, and a ray opens "
        "more boxes when boxes overlap, so its cost grows with N but far more slowly." % "; ".join(growth))

    cache_items = sorted(r["machine"].get("caches", {}).items())
    cache_text = ("lscpu reports caches of " + ", ".join("%s %s" % item for item in cache_items)
                  if cache_items else "lscpu reports no cache sizes")
    paragraphs.append(
        "**Memory and the caches.** The linear list reads every packed primitive for every ray, so its cost per "
        "test depends on which level of memory they fit in (%s); the trees read only the few nodes and leaves "
        "each ray opens. The bytes each structure costs are in the memory section above." % cache_text)

    first = [s for s in bench["sweeps"] if s["points"] and accel_ms(s["points"][0], "linear") is not None]
    if first:
        sweep = first[0]
        p = sweep["points"][0]
        where = ("N ≈ %.0f" % sweep["crossover"]["n"]) if sweep["crossover"]["status"] == "between" else "more than two"
        kdbvh_ns, linear_ns = accel_ms(p, "kdbvh") * 1e6 / p["rays"], accel_ms(p, "linear") * 1e6 / p["rays"]
        bvh_ns = accel_ms(p, "bvh") * 1e6 / p["rays"]
        cost = ("The KdBVH has a fixed cost per ray that the list does not: each query builds Eigen's priority "
                "queue, which allocates on the heap; our BVH's traversal keeps its stack on the thread's own "
                "stack and costs %.0f ns per ray there." % bvh_ns)
        if kdbvh_ns > linear_ns:
            paragraphs.append(
                "**Why small scenes favour the list over the KdBVH.** At N = %s the KdBVH costs %.0f ns per ray "
                "against %.0f ns for the linear list (%s). %s The KdBVH must win that back by skipping shapes, "
                "which is why its crossover for %s lies at %s shapes rather than at two." % (
                    count(p["n"]), kdbvh_ns, linear_ns, sweep["kind"], cost, sweep["kind"], where))
        else:
            paragraphs.append(
                "**Small scenes.** At N = %s this run measured the KdBVH at %.0f ns per ray against %.0f ns for "
                "the linear list (%s), times so short that noise decides their order. %s" % (
                    count(p["n"]), kdbvh_ns, linear_ns, sweep["kind"], cost))

    course = r["course"]
    paragraphs.append(
        "**Against the course report.** Their factor was %s (%s ms against %s ms); ours, on this code's default "
        "scene at %d×%d, is %s for the KdBVH and %s for our BVH on one thread. The scenes, the machines and the "
        "code all differ, so the factors compare in order of magnitude only; what both show is that the linear "
        "list's time is set by the number of shapes, and a tree's by the few boxes each ray passes." % (
            thousands(course["speedup"]), thousands(course["linear_ms"]), thousands(course["kdbvh_ms"]),
            one["width"], one["height"], factor(one["kdbvh_speedup"]), factor(one["bvh_speedup"])))
    return "\n\n".join(paragraphs)


def cost_table(cost):
    """Each counting structure's mean and largest work per ray, from its cost pass."""
    rows = ["| structure | box tests per ray | shape tests per ray | tests per ray, mean | largest of one ray "
            "(box + shape) | time per ray, mean |", "|---|---:|---:|---:|---:|---:|"]
    for kind, render in cost.items():
        mean = render["box_tests_per_ray"] + render["shape_tests_per_ray"]
        rows.append("| %s | %.1f | %.1f | **%.1f** | %s + %s | %s ns |" % (
            kind, render["box_tests_per_ray"], render["shape_tests_per_ray"], mean,
            count(render["box_tests_per_ray_max"]), count(render["shape_tests_per_ray_max"]),
            count(round(render["ns_per_ray"]))))
    return "\n".join(rows)


def cost_images(cost):
    return " ".join("![cost, %s](cost_%s.png)" % (kind, kind) for kind in cost)


def boxes_table(levels):
    rows = ["| | " + " | ".join("level %d" % level for level in levels) + " |",
            "|---|" + "---|" * len(levels)]
    for kind in ("kdbvh", "bvh"):
        rows.append("| %s | " % kind + " | ".join("![%s boxes, level %d](boxes_%s_%d.png)" % (kind, level, kind, level)
                                                   for level in levels) + " |")
    return "\n".join(rows)


def values(r, root):
    report, machine, bench, scene = r["report"], r["machine"], r["bench"], r["scene"]
    one, everything, images = r["timing_one_thread"], r["timing_all_threads"], r["images"]
    settings, bvh, course = bench["settings"], bench["bvh_stats"], r["course"]
    sweeps = {s["kind"]: s for s in bench["sweeps"]}
    sphere_scene = sweeps["spheres"]["scene"]
    lo, hi = sphere_scene["region_min"], sphere_scene["region_max"]
    region = "x %g..%g, y %g..%g, z %g..%g" % (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    depth_near, depth_far = images["depth_range"]
    render = images["render"]
    if settings["linear_max_n"] is None:
        cap = ("The linear list is timed at every N up to %s: nothing is capped and nothing is extrapolated."
               % count(settings["max_n"]))
    else:
        cap = ("The linear list is timed only up to N = %s; above that it still traces the rays it checks the "
               "other three against (every ceil(N / %s)-th ray of the frame), but is not timed, and its column says "
               "so (nothing is extrapolated)." % (count(settings["linear_max_n"]), count(settings["linear_max_n"])))
    n_values = len(sweeps["spheres"]["points"])
    banner = ""
    if report["mode"] == "tiny":
        banner = ("\n> **A tiny run** (`report/generate --tiny`): a few N, one pass, small images, made to check "
                  "the generator. Its numbers are not the report's.\n")
    return {
        "banner": banner,
        "command": report["command"],
        "date": report["date_utc"],
        "commit": report["commit"],
        "src_state": ("src/ as committed" if report["src_uncommitted_files"] == 0 else
                      "src/ with uncommitted changes: %s" % plural(report["src_uncommitted_files"], "file")),
        "dirty": ("; other files outside report/ had uncommitted changes"
                  if report["uncommitted_changes"] and report["src_uncommitted_files"] == 0 else ""),
        "cpu_model": machine["cpu_model"],
        "caches": ", ".join("%s %s" % item for item in sorted(machine.get("caches", {}).items())) or "unknown",
        "cores": machine["cores"],
        "nproc": machine["nproc"],
        "compiler": machine["compiler"] + (" (`%s`)" % machine["compiler_path"] if machine.get("compiler_path") else ""),
        "build_type": machine["build_type"],
        "cxx_flags": machine["cxx_flags"],
        "flags_source": machine["flags_source"],
        "threads_one": one["threads"],
        "threads_all": everything["threads"],
        "threads_images": render["threads"],
        "camera_line": scene.get("camera", "?"),
        "screen_line": scene.get("screen", "?"),
        "ray_epsilon": "%g" % r["ray_epsilon"],
        "shapes_table": shapes_table(root),
        "scene": scene["path"],
        "scene_shapes": count(render["shapes"]),
        "scene_triangles": count(render["triangles"]),
        "bvh_nodes": count(bvh["nodes"]),
        "bvh_leaf_nodes": count(bvh["leaf_nodes"]),
        "bvh_objects": count(bvh["objects"]),
        "bvh_depth": bvh["depth"],
        "bvh_mean_depth": "%.1f" % bvh["mean_depth"],
        "bvh_build_ms": ms(bvh["build_median_ms"]),
        "bvh_builds": bvh["builds"],
        "timing_build_ms": ms(one["kdbvh_build_ms"]),
        "timing_size": "%d×%d" % (one["width"], one["height"]),
        "timing_passes": one["passes"],
        "timing_passes_text": plural(one["passes"], "pass", "passes"),
        "sweep_passes_text": plural(settings["passes"], "pass", "passes"),
        "timing_table_one": timing_table(one),
        "timing_table_all": timing_table(everything),
        "course_table": course_table(one, everything, course),
        "course_quote": course["crossover_quote"],
        "sweep_max_n": count(settings["max_n"]),
        "sweep_points_per_decade": settings["points_per_decade"],
        "sweep_count": n_values,
        "sweep_seed": settings["seed"],
        "sweep_region": region,
        "sweep_ry": "%g" % sphere_scene["camera_ry"],
        "sphere_size_at_one": "%g" % sphere_scene["size_at_n1"],
        "triangle_half_spread": "%g" % (sweeps["triangles"]["scene"]["size_at_n1"] / 2),
        "sweep_passes": settings["passes"],
        "sweep_size": "%d×%d" % (settings["width"], settings["height"]),
        "sweep_rays": count(settings["rays_per_frame"]),
        "sweep_min_pass_ms": "%g" % settings["min_pass_ms"],
        "linear_cap_sentence": cap,
        "crossover_png_link": "the same figure as [PNG](crossover.png)",
        "crossover_sentences": "\n\n".join(
            [crossover_sentence(s) for s in bench["sweeps"]]
            + [crossover_sentence(s, "crossover_bvh", "BVH") for s in bench["sweeps"]]
            + [course_verdict(bench, course)]),
        "compare_sections": compare_sections(r["compare"]),
        "compare_passes_text": plural(len(r["compare"]["accelerators"][0]["kinds"][-1]["one_thread_ms"]), "pass", "passes"),
        "targets_table": targets_table(r),
        "memory_section": memory_section(r),
        "fly_table": fly_table(r["fly"]),
        "fly_size": "%d×%d" % (r["fly"]["bvh"]["width"], r["fly"]["bvh"]["height"]),
        "fly_threads": r["fly"]["bvh"]["threads"],
        "fly_frames": r["fly"]["bvh"]["frames"],
        "fly_linear_frames_text": plural(r["fly"]["linear"]["frames"], "frame") if "linear" in r["fly"] else "no frames",
        "sweep_tables": sweep_tables(bench),
        "image_size": "%d×%d" % (render["width"], render["height"]),
        "depth_near": "%g" % depth_near,
        "depth_far": "%g" % depth_far,
        "discussion": discussion(r),
        "cost_table": cost_table(r["cost"]),
        "cost_images": cost_images(r["cost"]),
        "cost_kinds": ", ".join(r["cost"]),
        "boxes_table": boxes_table(r["box_levels"]),
        "box_levels": ", ".join(str(level) for level in r["box_levels"]),
    }


# A link into the repository as the template and the tables write it: from report/, where the
# committed page lives (](../src/scene/camera.cpp), ](../README.md#the-report)).
REPOSITORY_LINK = re.compile(r"\]\(\.\./([^)#]+)(#[^)]*)?\)")


def relink(page, root, out_dir):
    """The page's links into the repository, rewritten relative to the folder it is written to;
    its own figures are beside it and keep their bare names."""
    def relative(match):
        return "](%s%s)" % (os.path.relpath(root / match.group(1), out_dir), match.group(2) or "")
    return REPOSITORY_LINK.sub(relative, page)


def main():
    results = json.loads(pathlib.Path(sys.argv[1]).read_text())
    root = pathlib.Path(sys.argv[2]).resolve()
    out_dir = pathlib.Path(sys.argv[3]).resolve()
    template = string.Template((root / "report" / "README.template.md").read_text())
    page = template.substitute(values(results, root))
    for cited in sorted(set(m.group(1) for m in REPOSITORY_LINK.finditer(page))):
        if not (root / cited).exists():
            sys.exit("write_readme.py: the page links to %s, which does not exist" % cited)
    sys.stdout.write(relink(page, root, out_dir))


if __name__ == "__main__":
    main()
