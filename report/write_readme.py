#!/usr/bin/env python3
"""Writes the report's two pages, README.md (the lab report) and BENCHMARKS.md (the engineering
record), from results.json, README.template.md, BENCHMARKS.template.md and sections/*.md.

Usage: write_readme.py results.json REPO_ROOT OUT_DIR [WRITE_DIR]

The pages are written into WRITE_DIR (OUT_DIR when not given), their links made for OUT_DIR.

All the pages' prose is Markdown: the pages themselves in the two templates, and the sentences that
depend on the run as named blocks in sections/*.md (the syntax of both is at the top of the
template). This file computes the values, formats the tables and picks which block says a thing;
it holds no sentence. A placeholder without a value, a value without a placeholder, or a block
missing from or unknown to sections/ stops the generation, so a typo cannot print a wrong page.
Every file the page links to and every test it quotes is checked to exist. The page will live in
OUT_DIR: its links into the repository are made relative to that folder. Standard library only.
"""
import json
import math
import os
import pathlib
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in report/ from the import below
import page_template  # noqa: E402
import walk_section  # noqa: E402
import yardstick_section  # noqa: E402
from page_tables import (KINDS, NAMES, accel_ms, boxes_table, compare_rows, cost_rows, count, factor,  # noqa: E402
                         fly_rows, kind_of, ms, ns, plural, size, sweep_rows, timing_table)

BLOCK_NAMES = """
    made.banner_tiny made.banner_full made.src_committed made.src_uncommitted made.other_files_changed
    made.no_other_files timing.ours_row comparison.scene comparison.counting_item targets.bvh_vs_embree
    targets.linear_ns targets.linear_ns_sweep targets.bvh_build targets.fly targets.mesh_bytes targets.scaling targets.met targets.missed
    targets.too_loaded targets.yardstick_query targets.yardstick_renderer targets.yardstick_packets
    targets.yardstick_build memory.runs memory.parts memory.no_parts crossover.linear_uncapped crossover.linear_capped
    crossover.between crossover.at_first crossover.not_reached crossover.course_none crossover.course_found
    crossover.course_within crossover.course_earlier crossover.course_later crossover.sweep_table
    crossover.sweep_note discussion.time discussion.builds discussion.payback_first_frame discussion.payback_later
    discussion.payback_never discussion.threads discussion.threads_ideal discussion.threads_short
    discussion.one_core discussion.growth discussion.growth_sweep discussion.growth_slope discussion.growth_per_test
    discussion.growth_unknown discussion.growth_faster discussion.growth_proportional discussion.growth_well_below
    discussion.growth_far_below discussion.caches discussion.caches_known discussion.caches_none
    discussion.small_favour_list discussion.small_noise discussion.kdbvh_fixed_cost discussion.crossover_at
    discussion.crossover_unknown discussion.course beyond.timing beyond.cost beyond.boxes beyond.fly""".split() + \
    walk_section.BLOCK_NAMES + yardstick_section.BLOCK_NAMES
TEMPLATES = page_template.Templates(pathlib.Path(__file__).resolve().parent, BLOCK_NAMES)
block, fail = TEMPLATES.block, page_template.fail


def passes(n):
    return plural(n, "pass", "passes")


def course_rows(one, everything):
    return "\n".join(block("timing.ours_row", size=size(one), threads=plural(t["threads"], "thread"),
                           passes=passes(t["passes"]), **{k + "_ms": ms(t[k + "_avg_ms"]) for k in KINDS},
                           **{k + "_factor": factor(t[k + "_speedup"]) for k in KINDS[1:]})
                     for t in (one, everything))


def verdict(value, target, at_most=True):
    if value <= target if at_most else value >= target:
        return block("targets.met")
    return block("targets.missed", percent="%.0f" % (100.0 * (value / target - 1) if at_most else
                                                     100.0 * (1 - value / target)))


def compare_sections(compare):
    return "\n\n".join(block(
        "comparison.scene", scene=e["scene"], size=size(e), shapes=count(e["shapes"]), triangles=count(e["triangles"]),
        hit_pixels=count(e["hit_pixels"]), pixels=count(e["width"] * e["height"]),
        passes=passes(len(e["kinds"][-1]["one_thread_ms"])), threads=e["threads"], rows=compare_rows(e),
        load_note=e["load"]["note"], counting="; ".join(block(
            "comparison.counting_item", name=NAMES[k["accel"]], uncounted=ns(k["uncounted_median_ns"]),
            counted=ns(k["counted_median_ns"]), ratio="%.2f" % (k["counted_median_ns"] / k["uncounted_median_ns"]),
            rays=count(k["counting_rays"])) for k in e["kinds"] if k["counted_median_ns"] is not None))
        for e in compare["accelerators"])


# Below this many shapes a frame of the list is mostly the per-ray cost, not its tests.
LINEAR_SWEEP_MIN_N = 1000


def worst_linear_sweep_point(bench):
    """The sweep point (either kind, from LINEAR_SWEEP_MIN_N shapes on) where the linear list took
    the longest per ray-shape test, or None when the list was timed at none."""
    rays = bench["settings"]["width"] * bench["settings"]["height"]
    points = [{"kind": sweep["kind"], "n": p["n"], "ns": p["linear_ms"] * 1e6 / (rays * p["n"])}
              for sweep in bench["sweeps"] for p in sweep["points"]
              if p.get("linear_timed") and p["n"] >= LINEAR_SWEEP_MIN_N]
    return max(points, key=lambda p: p["ns"]) if points else None


def target_rows(r):
    targets, compare, fly, mesh = r["targets"], r["compare"]["accelerators"], r["fly"].get("bvh"), r["mesh_memory"]
    max_ratio, min_scaling = targets["bvh_vs_embree_max"], targets["scaling_one_to_two_threads_min"]
    rows = [block("targets.bvh_vs_embree", max_ratio="%.2f" % max_ratio, scene=e["scene"],
                  ratio="%.2f" % kind_of(e, "bvh")["vs_embree"], cpu_ratio="%.2f" % kind_of(e, "bvh")["cpu_vs_embree"],
                  verdict=verdict(kind_of(e, "bvh")["vs_embree"], max_ratio)) for e in compare]
    rows += yardstick_section.target_rows(block, verdict, r["yardstick"], targets)
    default = compare[0]
    linear, bvh, embree = (kind_of(default, k) for k in ("linear", "bvh", "embree"))
    rows.append(block("targets.linear_ns", max_ns="%.1f" % targets["linear_ns_per_test_max"], scene=default["scene"],
                      measured_ns="%.2f" % linear["ns_per_shape_test"], frame_ms=ms(linear["one_thread_median_ms"]),
                      rays=count(default["width"] * default["height"]), shapes=count(default["shapes"]),
                      verdict=verdict(linear["ns_per_shape_test"], targets["linear_ns_per_test_max"])))
    worst = worst_linear_sweep_point(r["bench"])
    if worst:
        settings = r["bench"]["settings"]
        rows.append(block("targets.linear_ns_sweep", max_ns="%.1f" % targets["linear_ns_per_test_max"],
                          min_n=count(LINEAR_SWEEP_MIN_N), size="%dx%d" % (settings["width"], settings["height"]),
                          measured_ns="%.2f" % worst["ns"], kind=worst["kind"], n=count(worst["n"]),
                          verdict=verdict(worst["ns"], targets["linear_ns_per_test_max"])))
    rows.append(block("targets.bvh_build", scene=default["scene"], bvh_ms=ms(bvh["build_ms"]),
                      embree_ms=ms(embree["build_ms"]), verdict=verdict(bvh["build_ms"], embree["build_ms"])))
    for run, min_fps in ((fly, targets["fly_bvh_median_fps_min"]),
                         (r.get("fly_window"), targets["fly_window_median_fps_min"])):
        if run:
            rows.append(block("targets.fly", min_fps=min_fps, size=size(run), threads=plural(run["threads"], "thread"),
                              fps="%.0f" % run["median_fps"], verdict=verdict(run["median_fps"], min_fps, at_most=False)))
    if mesh["runs"]:
        per_triangle = {kind: run["bytes_per_triangle"] for kind, run in mesh["runs"].items()}
        rows.append(block("targets.mesh_bytes", max_bytes=targets["bytes_per_triangle_max"],
                          triangles=count(mesh["triangles"]), measured=", ".join(
                              "%s %.0f" % (NAMES[k], per_triangle[k]) for k in KINDS if k in per_triangle),
                          verdict=verdict(max(per_triangle.values()), targets["bytes_per_triangle_max"])))
    loaded = any(e["load"]["too_loaded_to_tell"] for e in compare)
    rows.append(block("targets.scaling", min_scaling="%.2f" % min_scaling, scene=default["scene"], measured=", ".join(
        "%s %.2f×" % (NAMES[k["accel"]], k["scaling"]["speedup"]) for k in default["kinds"]),
        verdict=block("targets.too_loaded") if loaded else
        verdict(min(k["scaling"]["speedup"] for k in default["kinds"]), min_scaling, at_most=False)))
    return "\n".join(rows)


def memory_parts(bench):
    """Bytes per triangle at the largest N of the triangle sweep: the scene's shapes and each accelerator."""
    sweep = next((s for s in bench["sweeps"] if s["kind"] == "triangles"), None)
    if sweep is None or not sweep["points"]:
        return block("memory.no_parts")
    top = sweep["points"][-1]
    rows = "\n".join("| %s | %.0f | %s |" % (NAMES[a["accel"]], a["memory"]["bytes_per_shape"], a["memory"]["trusted"])
                     for a in top["accels"])
    return block("memory.parts", n=count(top["n"]), scene_bytes="%.0f" % top["scene_memory"]["bytes_per_shape"],
                 scene_measured_by=top["scene_memory"]["trusted"], rows=rows)


def memory_runs(r):
    max_bytes, mesh = r["targets"]["bytes_per_triangle_max"], r["mesh_memory"]
    rows = ["| %s | %.0f MB | %.0f | %s |" % (NAMES[k], run["max_resident_bytes"] / 1e6, run["bytes_per_triangle"],
                                              verdict(run["bytes_per_triangle"], max_bytes))
            for k, run in ((k, mesh["runs"][k]) for k in KINDS if k in mesh["runs"])]
    return block("memory.runs", triangles=count(mesh["triangles"]), max_bytes=max_bytes, rows="\n".join(rows))


def sweep_tables(bench):
    settings = bench["settings"]
    return "\n\n".join([block("crossover.sweep_table", kind=s["kind"].capitalize(), size=size(settings),
                              passes=passes(settings["passes"]), rows=sweep_rows(s)) for s in bench["sweeps"]]
                       + [block("crossover.sweep_note")])


def crossover_sentences(bench, course):
    """Where each tree overtakes the list in each sweep, then how that compares with the course's claim."""
    sentences = []
    for key, tree in (("crossover", "KdBVH"), ("crossover_bvh", "BVH")):
        for sweep in bench["sweeps"]:
            kind, c = sweep["kind"].capitalize(), sweep[key]
            sentences.append(
                block("crossover.between", kind=kind, tree=tree, n="%.0f" % c["n"], below_n=count(c["below_n"]),
                      above_n=count(c["above_n"])) if c["status"] == "between" else
                block("crossover.at_first", kind=kind, tree=tree, n=count(c["n"])) if c["status"] == "at_first" else
                block("crossover.not_reached", kind=kind, tree=tree))
    claim = course["crossover_objects"]
    verdicts = []
    for sweep in (s for s in bench["sweeps"] if s["crossover"]["status"] == "between"):
        n = sweep["crossover"]["n"]
        ratio, numbers = n / claim, {"kind": sweep["kind"], "n": "%.0f" % n}
        verdicts.append(block("crossover.course_within", **numbers) if 0.5 <= ratio <= 2 else
                        block("crossover.course_earlier", **numbers) if ratio < 0.5 else
                        block("crossover.course_later", **numbers))
    sentences.append(block("crossover.course_found", claim=claim, verdicts="; ".join(verdicts)) if verdicts
                     else block("crossover.course_none", claim=claim))
    return "\n\n".join(sentences)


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
        return block("discussion.growth_unknown")
    return block("discussion.growth_" + ("faster" if slope > 1.15 else "proportional" if slope >= 0.85 else
                                         "well_below" if slope >= 0.4 else "far_below"))


def growth_sentence(sweep):
    points = [dict(p, **{k + "_frame_ms": accel_ms(p, k) for k in KINDS}) for p in sweep["points"]]
    slopes = []
    for k in KINDS:
        # Over the top two decades of the N where the structure was timed.
        timed_n = [p["n"] for p in points if p[k + "_frame_ms"] is not None]
        low_n = max(1, max(timed_n) // 100) if timed_n else 1
        slope = loglog_slope(points, k + "_frame_ms", low_n)
        slopes.append(block("discussion.growth_slope", name=NAMES[k], words=growth_words(slope), low_n=count(low_n),
                            slope="%.2f" % slope if slope is not None else "?",
                            high_n=count(max(timed_n)) if timed_n else "?"))
    timed = [p for p in points if p["linear_frame_ms"] is not None and p["n"] >= 10]
    per_test = lambda p: "%.1f" % (p["linear_frame_ms"] * 1e6 / (p["n"] * p["rays"]))
    return block("discussion.growth_sweep", kind=sweep["kind"], slopes=", ".join(slopes), per_test=block(
        "discussion.growth_per_test", first_ns=per_test(timed[0]), first_n=count(timed[0]["n"]),
        last_ns=per_test(timed[-1]), last_n=count(timed[-1]["n"])) if len(timed) >= 2 else "")


def builds_paragraph(one, bench, shapes):
    saved_ms = one["linear_avg_ms"] - one["bvh_avg_ms"]
    if 0 < one["bvh_build_ms"] < saved_ms:
        payback = block("discussion.payback_first_frame", saved_ms=ms(saved_ms),
                        share="%.2g" % (100.0 * one["bvh_build_ms"] / saved_ms))
    elif saved_ms > 0:
        payback = block("discussion.payback_later", saved_ms=ms(saved_ms),
                        frames="%.1f" % (one["bvh_build_ms"] / saved_ms))
    else:
        payback = block("discussion.payback_never")
    return block("discussion.builds", shapes=count(shapes), payback=payback, builds=", ".join(
        "%s %s ms" % (NAMES[k], ms(one[k + "_build_ms"])) for k in ("kdbvh", "bvh", "embree")),
        stats_ms=ms(bench["bvh_stats"]["build_median_ms"]), stats_builds=plural(bench["bvh_stats"]["builds"], "build"))


def threads_paragraph(one, everything):
    threads = everything["threads"]
    if threads == 1:
        return block("discussion.one_core")
    scaling = {k: one[k + "_avg_ms"] / everything[k + "_avg_ms"] for k in KINDS}
    words = block("discussion.threads_ideal" if min(scaling.values()) >= 0.9 * threads else "discussion.threads_short",
                  threads=threads)
    return block("discussion.threads", threads=threads, words=words,
                 scalings=", ".join("%s %.2f×" % (NAMES[k], scaling[k]) for k in KINDS))


def small_scenes_paragraph(bench):
    first = [s for s in bench["sweeps"] if s["points"] and accel_ms(s["points"][0], "linear") is not None]
    if not first:
        return None
    sweep, p = first[0], first[0]["points"][0]
    per_ray = {k: accel_ms(p, k) * 1e6 / p["rays"] for k in ("linear", "kdbvh", "bvh")}
    numbers = dict(n=count(p["n"]), kdbvh_ns="%.0f" % per_ray["kdbvh"], linear_ns="%.0f" % per_ray["linear"],
                   kind=sweep["kind"], cost=block("discussion.kdbvh_fixed_cost", bvh_ns="%.0f" % per_ray["bvh"]))
    if per_ray["kdbvh"] <= per_ray["linear"]:
        return block("discussion.small_noise", **numbers)
    where = (block("discussion.crossover_at", n="%.0f" % sweep["crossover"]["n"])
             if sweep["crossover"]["status"] == "between" else block("discussion.crossover_unknown"))
    return block("discussion.small_favour_list", where=where, **numbers)


def discussion(r):
    one, everything, bench, course = r["timing_one_thread"], r["timing_all_threads"], r["bench"], r["course"]
    shapes = r["images"]["render"]["shapes"]
    rays = one["width"] * one["height"]
    caches = sorted(r["machine"].get("caches", {}).items())
    paragraphs = [
        block("discussion.time", **{k + "_ms": ms(one[k + "_avg_ms"]) for k in KINDS},
              tests=count(shapes * rays), rays=count(rays), shapes=count(shapes),
              per_test_ns="%.2f" % (one["linear_avg_ms"] * 1e6 / (shapes * rays)),
              kdbvh_us="%.2f" % (one["kdbvh_avg_ms"] * 1e3 / rays), bvh_us="%.3f" % (one["bvh_avg_ms"] * 1e3 / rays),
              embree_us="%.3f" % (one["embree_avg_ms"] * 1e3 / rays)),
        builds_paragraph(one, bench, shapes),
        threads_paragraph(one, everything),
        block("discussion.growth", sweeps="; ".join(growth_sentence(s) for s in bench["sweeps"])),
        block("discussion.caches", caches=block("discussion.caches_known", caches=", ".join(
            "%s %s" % item for item in caches)) if caches else block("discussion.caches_none")),
        small_scenes_paragraph(bench),
        block("discussion.course", speedup=count(course["speedup"]), linear_ms=count(course["linear_ms"]),
              kdbvh_ms=count(course["kdbvh_ms"]), size=size(one), kdbvh_factor=factor(one["kdbvh_speedup"]),
              bvh_factor=factor(one["bvh_speedup"]))]
    return "\n\n".join(p for p in paragraphs if p is not None)


def beyond_rows(r):
    """The lab report's one table of what the project adds, each row linking to its full figures."""
    one, fly, levels = r["timing_one_thread"], r["fly"].get("bvh"), r["box_levels"]
    rows = [block("beyond.timing", **{k + "_ms": ms(one[k + "_avg_ms"]) for k in KINDS})]
    if r["cost"]:
        rows.append(block("beyond.cost", tests_per_ray=", ".join(
            "%s %s + %s" % (NAMES[kind], tests_per_ray(c["box_tests_per_ray"]), tests_per_ray(c["shape_tests_per_ray"]))
            for kind, c in r["cost"].items())))
    if levels:
        rows.append(block("beyond.boxes", level=middle_level(levels), levels=", ".join(str(n) for n in levels)))
    if fly:
        rows.append(block("beyond.fly", fps="%.0f" % fly["median_fps"], size=size(fly),
                          threads=plural(fly["threads"], "thread")))
    return "\n".join(rows)


def tests_per_ray(tests):
    return "%.1f" % tests if tests < 1000 else count(round(tests))


def middle_level(levels):
    return levels[len(levels) // 2]


def values(r):
    """The template's placeholders, grouped in the order of the page."""
    report, machine, bench, scene, cost = r["report"], r["machine"], r["bench"], r["scene"], r["cost"]
    one, everything, images, fly = r["timing_one_thread"], r["timing_all_threads"], r["images"], r["fly"]
    settings, bvh, render, course = bench["settings"], bench["bvh_stats"], images["render"], r["course"]
    sweeps = {s["kind"]: s for s in bench["sweeps"]}
    region, uncommitted = sweeps["spheres"]["scene"], report["src_uncommitted_files"]
    lo, hi = region["region_min"], region["region_max"]
    v = {k: machine[k] for k in ("cpu_model", "cores", "nproc", "build_type", "cxx_flags", "flags_source")}
    v.update({
        "banner": block("made.banner_tiny" if report["mode"] == "tiny" else "made.banner_full"),
        "command": report["command"], "date": report["date_utc"], "commit": report["commit"],
        "src_state": block("made.src_uncommitted", files=plural(uncommitted, "file")) if uncommitted
        else block("made.src_committed"),
        "dirty": block("made.other_files_changed" if report["uncommitted_changes"] and not uncommitted
                       else "made.no_other_files"),
        "caches": ", ".join("%s %s" % item for item in sorted(machine.get("caches", {}).items())) or "unknown",
        "compiler": machine["compiler"] + (" (`%s`)" % machine["compiler_path"] if "compiler_path" in machine else ""),
        "threads_one": one["threads"], "threads_all": everything["threads"], "threads_images": render["threads"],
        "camera_line": scene.get("camera", "?"), "screen_line": scene.get("screen", "?"),
        "ray_epsilon": "%g" % r["ray_epsilon"],
        "scene": scene["path"], "scene_shapes": count(render["shapes"]), "scene_triangles": count(render["triangles"]),
        "bvh_nodes": count(bvh["nodes"]), "bvh_leaf_nodes": count(bvh["leaf_nodes"]),
        "bvh_objects": count(bvh["objects"]), "bvh_depth": bvh["depth"], "bvh_mean_depth": "%.1f" % bvh["mean_depth"],
        "bvh_build_ms": ms(bvh["build_median_ms"]), "bvh_builds": bvh["builds"],
        "timing_build_ms": ms(one["kdbvh_build_ms"]),
        "timing_size": size(one), "timing_passes": one["passes"], "timing_passes_text": passes(one["passes"]),
        "timing_table_course": timing_table(one, derived=False), "timing_table_one": timing_table(one),
        "timing_table_all": timing_table(everything),
        "course_rows": course_rows(one, everything), "course_linear_ms": count(course["linear_ms"]),
        "course_kdbvh_ms": count(course["kdbvh_ms"]), "course_speedup": count(course["speedup"]),
        "compare_passes_text": passes(len(r["compare"]["accelerators"][0]["kinds"][-1]["one_thread_ms"])),
        "compare_sections": compare_sections(r["compare"]), "target_rows": target_rows(r),
        "course_quote": course["crossover_quote"],
        "sweep_max_n": count(settings["max_n"]), "sweep_points_per_decade": settings["points_per_decade"],
        "sweep_count": len(sweeps["spheres"]["points"]), "sweep_seed": settings["seed"],
        "sweep_region": "x %g..%g, y %g..%g, z %g..%g" % (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]),
        "sweep_ry": "%g" % region["camera_ry"], "sphere_size_at_one": "%g" % region["size_at_n1"],
        "triangle_half_spread": "%g" % (sweeps["triangles"]["scene"]["size_at_n1"] / 2),
        "sweep_passes_text": passes(settings["passes"]), "sweep_size": size(settings),
        "sweep_rays": count(settings["rays_per_frame"]), "sweep_min_pass_ms": "%g" % settings["min_pass_ms"],
        "linear_cap_sentence": block("crossover.linear_uncapped", max_n=count(settings["max_n"]))
        if settings["linear_max_n"] is None else
        block("crossover.linear_capped", cap_n=count(settings["linear_max_n"])),
        "crossover_sentences": crossover_sentences(bench, course), "sweep_tables": sweep_tables(bench),
        "memory_runs": memory_runs(r), "memory_parts": memory_parts(bench),
        "fly_rows": fly_rows(fly), "fly_size": size(fly["bvh"]), "fly_threads": fly["bvh"]["threads"],
        "fly_frames": fly["bvh"]["frames"],
        "fly_linear_frames_text": plural(fly["linear"]["frames"], "frame") if "linear" in fly else "no frames",
        "image_size": size(render), "depth_near": "%g" % images["depth_range"][0],
        "depth_far": "%g" % images["depth_range"][1],
        "cost_images": " ".join("![cost, %s](cost_%s.png)" % (kind, kind) for kind in cost),
        "cost_rows": cost_rows(cost), "cost_kinds": ", ".join(cost),
        "boxes_table": boxes_table(r["box_levels"]), "box_levels": ", ".join(str(n) for n in r["box_levels"]),
        "discussion": discussion(r),
        "beyond_rows": beyond_rows(r),
        "yardstick_section": yardstick_section.section(block, r["yardstick"]),
        "walk_section": walk_section.section(block, r["walk"]), "walk_steps": walk_section.steps(block, r["walk"]),
        "beyond_pictures": " ".join("![%s boxes, level %d](boxes_%s_%d.png)" % (kind, middle_level(r["box_levels"]), kind,
                                                                             middle_level(r["box_levels"]))
                                    for kind in ("kdbvh", "bvh")) if r["box_levels"] else "",
    })
    return v


# A link into the repository as the template and the tables write it: from report/, where the
# committed page lives (](../src/scene/camera.cpp), ](../README.md#the-report)).
REPOSITORY_LINK = re.compile(r"\]\(\.\./([^)#]+)(#[^)]*)?\)")
TEST_NAME = re.compile(r'"([A-Z][A-Za-z ]*: [^"]+)"')


def check_citations(page, root):
    """Every file the page links to exists, and every test it quotes is in a test file linked
    beside the quote (in the same paragraph or table row)."""
    for cited in sorted(set(m.group(1) for m in REPOSITORY_LINK.finditer(page))):
        if not (root / cited).exists():
            fail("the page links to %s, which does not exist" % cited)
    for unit in re.split(r"\n\s*\n|\n(?=\|)", page):
        files = [m.group(1) for m in REPOSITORY_LINK.finditer(unit) if m.group(1).startswith("tests/")]
        for name in (" ".join(quoted.split()) for quoted in TEST_NAME.findall(unit)):
            if not any('"%s"' % name in (root / f).read_text() for f in files):
                fail("the page quotes the test \"%s\", which is in none of %s" % (name, files or "(none linked)"))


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
    write_dir = pathlib.Path(sys.argv[4] if len(sys.argv) > 4 else sys.argv[3])
    for name, page in TEMPLATES.pages(values(results)).items():
        check_citations(page, root)
        (write_dir / (name + ".md")).write_text(relink(page, root, out_dir))


if __name__ == "__main__":
    main()
