#!/usr/bin/env python3
"""Writes the report's README.md (stdout) from results.json and README.template.md.

Usage: write_readme.py results.json REPO_ROOT

The template holds the prose that does not depend on numbers; everything else, numbers and the
sentences built around them, is made here from results.json. Every file and test the page
cites is checked to exist, so the page cannot drift from the code. Standard library only.
"""
import json
import math
import pathlib
import re
import string
import sys

# shape, .scn command, intersection, bounding box, source, test file, the tests that check it
SHAPES = [
    ("sphere", "sphere C r",
     "‖o + t d − C‖² = r², a quadratic in t; the root that adds two same-signed terms is computed "
     "first and the other from Vieta's product, so neither cancels",
     "C − (r, r, r) to C + (r, r, r)", "src/shapes/sphere.cpp", "tests/sphere_test.cpp",
     ["Sphere: bounds are the centre plus and minus the radius",
      "Sphere: a ray from outside hits the near side with the outward normal"]),
    ("box", "box P D",
     "slab test: the overlap of the three t-ranges between each pair of face planes, entered at "
     "the largest entry and left at the smallest exit",
     "min(P, P + D) to max(P, P + D), component-wise", "src/shapes/box.cpp", "tests/box_test.cpp",
     ["Box: bounds are the two corners, ordered", "Box: a negative diagonal spans the same box"]),
    ("cylinder", "cylinder B A r",
     "the side is a quadratic in the plane perpendicular to the axis, kept where 0 ≤ (p − B)·â ≤ ‖A‖; "
     "the two end discs are planes kept within r of their centres; the nearest candidate wins",
     "min(B, B + A) − (r, r, r) to max(B, B + A) + (r, r, r): both end centres grown by r, loose for "
     "a tilted axis but never too small", "src/shapes/cylinder.cpp", "tests/cylinder_test.cpp",
     ["Cylinder: bounds are the end centres grown by the radius",
      "Cylinder: a ray along the axis hits the near cap"]),
    ("triangle", "mesh FILE …",
     "Möller–Trumbore: o + t d = a + u e₁ + v e₂ solved by Cramer's rule, inside when u, v ≥ 0 and "
     "u + v ≤ 1; the normal blends the vertex normals by (1 − u − v, u, v)",
     "min(a, b, c) to max(a, b, c), component-wise", "src/shapes/triangle.cpp", "tests/triangle_test.cpp",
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


def timing_table(timing):
    rows = ["| pass | linear list, ms | KdBVH, ms |", "|---:|---:|---:|"]
    for i, (linear, kdbvh) in enumerate(zip(timing["linear_ms"], timing["kdbvh_ms"])):
        rows.append("| %d | %s | %s |" % (i + 1, ms(linear), ms(kdbvh)))
    rows.append("| average | %s | %s |" % (ms(timing["linear_avg_ms"]), ms(timing["kdbvh_avg_ms"])))
    rows.append("| median | %s | %s |" % (ms(timing["linear_median_ms"]), ms(timing["kdbvh_median_ms"])))
    median_factor = timing["linear_median_ms"] / timing["kdbvh_median_ms"]
    rows.append("")
    rows.append("Speed-up factor **%s** (of the averages; %s of the medians). KdBVH build %s ms, apart "
                "from the passes." % (factor(timing["kdbvh_speedup"]), factor(median_factor), ms(timing["kdbvh_build_ms"])))
    return "\n".join(rows)


def course_table(one, everything, course):
    size = "%d×%d" % (one["width"], one["height"])
    rows = ["| | linear list, ms | KdBVH, ms | factor |", "|---|---:|---:|---:|"]
    for timing in (one, everything):
        rows.append("| ours: %s, %s, average of %s | %s | %s | %s |" % (
            size, plural(timing["threads"], "thread"), plural(timing["passes"], "pass", "passes"),
            ms(timing["linear_avg_ms"]), ms(timing["kdbvh_avg_ms"]), factor(timing["kdbvh_speedup"])))
    rows.append("| **theirs**: the course report | %s | %s | %s |" % (
        thousands(course["linear_ms"]), thousands(course["kdbvh_ms"]), thousands(course["speedup"])))
    return "\n".join(rows)


def sweep_tables(bench):
    settings = bench["settings"]
    parts = []
    for sweep in bench["sweeps"]:
        parts.append("**%s**, ms per frame (%d×%d, one thread, median of %s):" % (
            sweep["kind"].capitalize(), settings["width"], settings["height"],
            plural(settings["passes"], "pass", "passes")))
        parts.append("")
        parts.append("| N | size | pixels hit | linear list | KdBVH | linear / KdBVH | boxes | depth |")
        parts.append("|---:|---:|---:|---:|---:|---:|---:|---:|")
        for p in sweep["points"]:
            parts.append("| %s | %.3g | %.0f %% | %s | %s | %s | %s | %d |" % (
                count(p["n"]), p["size"], 100.0 * p["hit_pixels"] / p["rays"], ms(p["linear_ms"]), ms(p["kdbvh_ms"]),
                factor(p["speedup"]) if p["speedup"] is not None else "—", count(p["nodes"]), p["depth"]))
        parts.append("")
    parts.append("Size is the sphere radius, or the half-width of the cube the triangle's vertices are drawn "
                 "from; pixels hit is the share of the frame's rays that hit a shape.")
    return "\n".join(parts)


def crossover_sentence(sweep):
    kind, c = sweep["kind"], sweep["crossover"]
    if c["status"] == "between":
        return ("**%s: the KdBVH is faster from N ≈ %.0f on** (slower at N = %s, faster at N = %s and at every "
                "larger N measured)." % (kind.capitalize(), c["n"], count(c["below_n"]), count(c["above_n"])))
    if c["status"] == "at_first":
        return "**%s: the KdBVH is faster at every N measured**, from N = %s on." % (kind.capitalize(), count(c["n"]))
    return ("**%s: no crossover**: the KdBVH is not faster than the linear list at the largest N where both were "
            "timed." % kind.capitalize())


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
    per_ray_kdbvh_us = one["kdbvh_avg_ms"] * 1e3 / rays
    paragraphs.append(
        "**Where the time goes on the default scene.** On one thread a frame takes %s ms through the linear "
        "list and %s ms through the KdBVH, a factor of %s. The linear list makes %s ray–shape tests per frame "
        "(%s rays × %s shapes), %.1f ns each on average, whatever the ray hits; the KdBVH spends %.1f µs per ray, "
        "opening only the boxes along it. Both columns include making the rays and storing the three values of "
        "each pixel, the same work for both." % (
            ms(one["linear_avg_ms"]), ms(one["kdbvh_avg_ms"]), factor(one["kdbvh_speedup"]), count(shapes * rays),
            count(rays), count(shapes), per_test_ns, per_ray_kdbvh_us))

    build_ms = bench["bvh_stats"]["build_median_ms"]
    saved_ms = one["linear_avg_ms"] - one["kdbvh_avg_ms"]
    if build_ms < saved_ms:
        payback = ("it costs %.1f %% of the %s ms one single-threaded frame saves against the linear list, so it "
                   "pays for itself within the first frame" % (100.0 * build_ms / saved_ms, ms(saved_ms)))
    else:
        payback = ("at this image size one frame saves only %s ms against the linear list, less than the build, "
                   "so the tree pays for itself only after %.1f frames" % (ms(saved_ms), build_ms / saved_ms))
    paragraphs.append(
        "**The build.** Building the tree over the %s shapes took %s ms (median of %s); %s." % (
            count(shapes), ms(build_ms), plural(bench["bvh_stats"]["builds"], "build"), payback))

    threads = everything["threads"]
    if threads > 1:
        linear_scaling = one["linear_avg_ms"] / everything["linear_avg_ms"]
        kdbvh_scaling = one["kdbvh_avg_ms"] / everything["kdbvh_avg_ms"]
        if min(linear_scaling, kdbvh_scaling) >= 0.7 * threads:
            verdict = "close to the ideal %d: the rows are independent, so the frame divides between the cores" % threads
        else:
            verdict = ("short of the ideal %d, although the rows are independent: the machine was not idle, its "
                       "cores are shared (nproc counts virtual CPUs), or the frame is too short for the threads' "
                       "start-up to vanish" % threads)
        paragraphs.append(
            "**Threads.** With %d threads the linear list is %.2f times and the KdBVH %.2f times as fast as on "
            "one, %s. The factor between the two structures is %s with %d threads against %s on one." % (
                threads, linear_scaling, kdbvh_scaling, verdict, factor(everything["kdbvh_speedup"]), threads,
                factor(one["kdbvh_speedup"])))
    else:
        paragraphs.append("**Threads.** This machine has one core, so the second table repeats the first.")

    low_n = max(1, settings["max_n"] // 100)
    growth = []
    for sweep in bench["sweeps"]:
        points = sweep["points"]
        timed = [p for p in points if p["linear_ms"] is not None]
        top = timed[-1] if timed else None
        linear_slope = loglog_slope(points, "linear_ms", low_n)
        kdbvh_slope = loglog_slope(points, "kdbvh_ms", low_n)
        sentence = "for %s the linear list grows as N^%s (%s)" % (
            sweep["kind"], "%.2f" % linear_slope if linear_slope is not None else "?", growth_words(linear_slope))
        if top:
            bottom = next(p for p in timed if p["n"] >= low_n)
            per_test = lambda p: p["linear_ms"] * 1e6 / (p["n"] * p["rays"])
            sentence += ", %.1f ns per ray–shape test at N = %s and %.1f ns at N = %s" % (
                per_test(bottom), count(bottom["n"]), per_test(top), count(top["n"]))
        sentence += ", and the KdBVH as N^%s (%s), its depth going from %s to %s boxes" % (
            "%.2f" % kdbvh_slope if kdbvh_slope is not None else "?", growth_words(kdbvh_slope),
            points[0]["depth"], points[-1]["depth"])
        growth.append(sentence)
    paragraphs.append(
        "**How cost grows with N.** Fitting a straight line to log time against log N over N ≥ %s: %s. A list "
        "that tests every shape must grow in proportion to N once the fixed cost of each ray is small beside "
        "its N tests; a balanced tree adds one level per doubling of N, and a ray opens more boxes when boxes "
        "overlap, so its cost grows with N but far more slowly." % (count(low_n), "; ".join(growth)))

    footprints = []
    for sweep in bench["sweeps"]:
        top = sweep["points"][-1]
        total = top["n"] * sweep["shape_bytes"]
        size = "%.2g MB" % (total / 1e6) if total >= 1e6 else "%.0f kB" % (total / 1e3) if total >= 1e3 else "%d bytes" % total
        footprints.append("%s for %s %s (%d bytes each)" % (size, count(top["n"]), sweep["kind"], sweep["shape_bytes"]))
    cache_items = sorted(r["machine"].get("caches", {}).items())
    cache_text = ("lscpu reports caches of " + ", ".join("%s %s" % item for item in cache_items)
                  if cache_items else "lscpu reports no cache sizes")
    paragraphs.append(
        "**Memory.** At the largest N the shape objects alone take %s, not counting the heap's overhead per "
        "object; %s. The linear list reads every shape for every ray, so its cost per "
        "test depends on which level of memory the shapes fit in, and the tree reads only the few it opens."
        % (" and ".join(footprints), cache_text))

    first = [s for s in bench["sweeps"] if s["points"] and s["points"][0]["linear_ms"] is not None]
    if first:
        sweep = first[0]
        p = sweep["points"][0]
        where = ("N ≈ %.0f" % sweep["crossover"]["n"]) if sweep["crossover"]["status"] == "between" else "more than two"
        kdbvh_ns, linear_ns = p["kdbvh_ms"] * 1e6 / p["rays"], p["linear_ms"] * 1e6 / p["rays"]
        cost = ("The tree has a fixed cost per ray that the list does not: each query builds Eigen's priority "
                "queue, which allocates on the heap, and every box it tests rounds its entry distance down to "
                "float through two calls of std::nextafter.")
        if kdbvh_ns > linear_ns:
            paragraphs.append(
                "**Why small scenes favour the list.** At N = %s the KdBVH costs %.0f ns per ray against %.0f ns "
                "for the linear list (%s). %s The tree must win that back by skipping shapes, which is why the "
                "crossover for %s lies at %s shapes rather than at two." % (
                    count(p["n"]), kdbvh_ns, linear_ns, sweep["kind"], cost, sweep["kind"], where))
        else:
            paragraphs.append(
                "**Small scenes.** At N = %s this run measured the KdBVH at %.0f ns per ray against %.0f ns for "
                "the linear list (%s), times so short that noise decides their order. %s" % (
                    count(p["n"]), kdbvh_ns, linear_ns, sweep["kind"], cost))

    course = r["course"]
    paragraphs.append(
        "**Against the course report.** Their factor was %s (%s ms against %s ms); ours, on this code's default "
        "scene at %d×%d, is %s on one thread. The scenes, the machines and the code all differ, so "
        "the factors compare in order of magnitude only; what both show is that the linear list's time is set "
        "by the number of shapes, and the tree's by the few boxes each ray passes." % (
            thousands(course["speedup"]), thousands(course["linear_ms"]), thousands(course["kdbvh_ms"]),
            one["width"], one["height"], factor(one["kdbvh_speedup"])))
    return "\n\n".join(paragraphs)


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
        cap = ("The linear list is timed only up to N = %s; above that it still traces one frame per N to validate "
               "the KdBVH, but is not timed, and its column says so (nothing is extrapolated)." % count(settings["linear_max_n"]))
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
        "dirty": " (with uncommitted changes outside report/)" if report["uncommitted_changes"] else "",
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
        "crossover_sentences": "\n\n".join([crossover_sentence(s) for s in bench["sweeps"]] + [course_verdict(bench, course)]),
        "sweep_tables": sweep_tables(bench),
        "image_size": "%d×%d" % (render["width"], render["height"]),
        "depth_near": "%g" % depth_near,
        "depth_far": "%g" % depth_far,
        "discussion": discussion(r),
    }


def main():
    results = json.loads(pathlib.Path(sys.argv[1]).read_text())
    root = pathlib.Path(sys.argv[2])
    template = string.Template((root / "report" / "README.template.md").read_text())
    page = template.substitute(values(results, root))
    for cited in sorted(set(re.findall(r"\]\(\.\./([^)#]+)", page))):
        if not (root / cited).exists():
            sys.exit("write_readme.py: the page links to %s, which does not exist" % cited)
    sys.stdout.write(page)


if __name__ == "__main__":
    main()
