#!/usr/bin/env python3
"""Merges one run's raw outputs and the machine's description into results.json (stdout).

Called by report/generate; reads bench.json (the sweeps), compare.json (the accelerator
comparison), yardstick.json (--yardstick), timing_one.json, timing_all.json, fly/KIND.json,
shapes_SCENE/render.json, images/render.json and walk_KIND/inspect.json from --work. Python 3
standard library only.
"""
import argparse
import datetime
import json
import os
import pathlib
import re
import subprocess
import sys

# The course report's own figures, quoted beside ours and always named as the course report's.
COURSE = {
    "source": "the course's \"Ray casting - Project 1\" report",
    "linear_ms": 21776,
    "kdbvh_ms": 147,
    "speedup": 148,
    "crossover_objects": 31,
    "crossover_quote": "only started to show effect after 31 objects",
}

# The project's performance targets, which the page states beside the measured values.
TARGETS = {
    "source": "the project's performance targets",
    "bvh_vs_embree_max": 1.25,              # one-thread frame time, default scene and bunny close-up
    "linear_ns_per_test_max": 2.0,          # one thread, default scene and the sweeps
    "fly_bvh_median_fps_min": 60,           # 400x300, 2 threads, default scene
    "fly_window_median_fps_min": 60,        # --fly 240 --size 800x600, 2 threads, default scene
    "bytes_per_triangle_max": 300,          # the scene with its structure
    "scaling_one_to_two_threads_min": 1.85,  # on an idle machine
    # --yardstick, one thread, the worst scene: Embree as its users use it.
    "query_vs_embree_intersect1_max": 1.0,  # our query frame against rtcIntersect1 at quality HIGH
    "renderer_vs_query_max": 1.05,           # the renderer's whole frame against its query (the packet frame)
    "packets_vs_embree_intersect8_max": 1.0,  # our packet frame against rtcIntersect8 on 4x2 tiles
    "build_vs_embree_medium_max": 1.0,      # our build against Embree's default one, every core
}

# Measured during development, not by the run: a mesh triangle's share of the scene's memory
# (24-byte Triangle, shared vertices and normals), quoted beside the sweep's random triangles.
DEVELOPMENT = {"mesh_scene_bytes_per_triangle": 84}


def mesh_memory(work, kinds):
    """The whole runs on the big mesh: its triangle count (from the render's record) and each
    accelerator's peak resident set, in bytes and per triangle."""
    triangles = None
    runs = {}
    for kind in kinds:
        peak = json.loads((work / "mesh_memory" / ("%s.json" % kind)).read_text())
        render = json.loads((work / ("mesh_%s" % kind) / "render.json").read_text())
        triangles = render["triangles"]
        runs[kind] = {"max_resident_bytes": peak["max_resident_bytes"]}
    for kind in runs:
        runs[kind]["bytes_per_triangle"] = runs[kind]["max_resident_bytes"] / triangles if triangles else None
    return {"triangles": triangles, "scene": "scripts/make_sphere_ply, raycast --write at 64x48 (linear 4x3)",
            "runs": runs}


def walk_results(work, scene, kinds):
    """One ray's walk through each tree (inspect.json of --headless --inspect), with what the page
    counts in it: the boxes by outcome, the shapes by outcome, the boxes tested before the first
    hit, the boxes opened although the ray enters them beyond the final hit, and the final hit's step."""
    walks = {}
    for kind in kinds:
        walk = json.loads((work / ("walk_%s" % kind) / "inspect.json").read_text())
        render = json.loads((work / ("walk_%s" % kind) / "render.json").read_text())
        steps, hit = walk["steps"], walk["hit"]
        boxes = [s for s in steps if s["kind"] == "box"]
        outcomes = lambda items, outcome: sum(1 for s in items if s["outcome"] == outcome)
        first_hit = next((i for i, s in enumerate(steps) if s["kind"] == "shape" and s["outcome"] == "hit"), len(steps))
        hit_step = max((i + 1 for i, s in enumerate(steps) if s["kind"] == "shape" and s["outcome"] == "hit"),
                       default=None)
        walk.update({
            "width": render["width"], "height": render["height"],
            "boxes_opened": outcomes(boxes, "opened"), "boxes_skipped": outcomes(boxes, "skipped"),
            "boxes_missed": outcomes(boxes, "missed"), "shapes_hit": outcomes(steps, "hit"),
            "shapes_farther": outcomes(steps, "farther"), "shapes_missed": outcomes(steps, "miss"),
            "boxes_before_first_hit": sum(1 for s in steps[:first_hit] if s["kind"] == "box"),
            "boxes_opened_beyond_hit": sum(1 for s in boxes if s["outcome"] == "opened" and hit is not None
                                           and s["t_enter"] > hit["t"]),
            "hit_step": hit_step, "step_count": len(steps), "tests": walk["box_tests"] + walk["shape_tests"],
        })
        walks[kind] = walk
    result = {"scene": scene, "kinds": walks}
    if "kdbvh" in walks and "bvh" in walks and walks["bvh"]["tests"]:
        result["kdbvh_vs_bvh_tests"] = walks["kdbvh"]["tests"] / walks["bvh"]["tests"]
    return result


def run(args, cwd=None):
    """A command's stdout, stripped, or "" when it cannot run."""
    try:
        return subprocess.run(args, cwd=cwd, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def cpu_model():
    for line in run(["lscpu"]).splitlines():
        if line.startswith("Model name:"):
            return line.split(":", 1)[1].strip()
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def caches():
    """lscpu's cache lines, e.g. {"L2": "4 MiB (2 instances)"}."""
    found = {}
    for line in run(["lscpu"]).splitlines():
        match = re.match(r"^(L[0-9][a-z]?) cache:\s*(.+)$", line)
        if match:
            found[match.group(1)] = match.group(2).strip()
    return found


def find_build_dir(binary):
    """The CMake build folder a binary was built in: the nearest parent with a CMakeCache.txt."""
    for folder in pathlib.Path(binary).resolve().parents:
        if (folder / "CMakeCache.txt").is_file():
            return folder
    return None


def cmake_cache(build_dir):
    values = {}
    for line in (build_dir / "CMakeCache.txt").read_text().splitlines():
        match = re.match(r"^([A-Za-z_0-9]+):[A-Z]+=(.*)$", line)
        if match:
            values[match.group(1)] = match.group(2)
    return values


def build_description(binary):
    """Compiler and the flags the renderer library was really compiled with."""
    build_dir = find_build_dir(binary)
    if build_dir is None:
        version = run(["g++", "--version"]).splitlines()
        return {"build_dir": None, "build_type": "unknown", "cxx_flags": "unknown",
                "flags_source": "no CMakeCache.txt above " + str(binary),
                "compiler": version[0] if version else "unknown", "compiler_path": "g++"}
    cache = cmake_cache(build_dir)
    build_type = cache.get("CMAKE_BUILD_TYPE", "")
    # The generators write the exact compile line's flags per target; the tracing code lives in
    # raycast_accel, so its flags are the ones that matter for the timings.
    flags, source = None, None
    flags_make = build_dir / "src" / "CMakeFiles" / "raycast_accel.dir" / "flags.make"
    build_ninja = build_dir / "build.ninja"
    if flags_make.is_file():
        for line in flags_make.read_text().splitlines():
            if line.startswith("CXX_FLAGS = "):
                flags, source = line[len("CXX_FLAGS = "):].strip(), "raycast_accel's flags.make"
    elif build_ninja.is_file():
        # The object's build statement, then its indented variables up to the next statement.
        statement = re.search(r"^build src/CMakeFiles/raycast_accel\.dir/accel/bvh\.cpp\.o:.*\n((?:[ ]+.*\n)*)",
                              build_ninja.read_text(), re.MULTILINE)
        found = statement and re.search(r"^[ ]+FLAGS = (.*)$", statement.group(1), re.MULTILINE)
        if found:
            flags, source = found.group(1).strip(), "build.ninja's FLAGS of accel/bvh.cpp"
    if flags is None:
        parts = [cache.get("CMAKE_CXX_FLAGS", ""), cache.get("CMAKE_CXX_FLAGS_" + build_type.upper(), "")]
        flags, source = " ".join(p for p in parts if p), "CMakeCache.txt (CMAKE_CXX_FLAGS and CMAKE_CXX_FLAGS_%s)" % build_type.upper()
    compiler = cache.get("CMAKE_CXX_COMPILER", "c++")
    version = run([compiler, "--version"]).splitlines()
    return {"build_dir": str(build_dir), "build_type": build_type, "cxx_flags": flags, "flags_source": source,
            "compiler": version[0] if version else compiler, "compiler_path": compiler}


def git_description(root):
    """The commit, whether anything outside report/ had uncommitted changes, and how many files of
    what the binaries are built from (src/ and the top CMakeLists.txt) did, new files included."""
    commit = run(["git", "rev-parse", "HEAD"], cwd=root) or "unknown"
    # The report's own files change when it is regenerated; anything else changed is worth saying.
    changes = run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".", ":!report"], cwd=root)
    src_changes = run(["git", "status", "--porcelain", "--", "src", "CMakeLists.txt"], cwd=root)
    return commit, bool(changes), len(src_changes.splitlines())


def scene_lines(root, scene):
    """The scene file's screen and camera lines, quoted in the report as written."""
    lines = {}
    for line in (pathlib.Path(root) / scene).read_text().splitlines():
        words = line.split()
        if words and words[0] in ("screen", "camera") and words[0] not in lines:
            lines[words[0]] = " ".join(words)
    return lines


def ray_epsilon(root):
    text = (pathlib.Path(root) / "src" / "core" / "math.h").read_text()
    match = re.search(r"kRayEpsilon\s*=\s*([0-9.eE+-]+)", text)
    return float(match.group(1)) if match else None


def median(values):
    ordered = sorted(values)
    middle = len(ordered) // 2
    return ordered[middle] if len(ordered) % 2 else (ordered[middle - 1] + ordered[middle]) / 2


def compare_results(compare, scenes, work):
    """raycast_bench --compare's scenes, each named as in the repository (a tiny run traces copies
    from the work folder), with its shape count and the ratios to Embree added."""
    found = compare["accelerators"]
    if len(found) != len(scenes):
        sys.exit("collect_results.py: %d comparison scenes in compare.json, %d expected" % (len(found), len(scenes)))
    for entry, scene in zip(found, scenes):
        entry["traced_scene"], entry["scene"] = entry["scene"], scene
        render = json.loads((work / ("shapes_%s" % pathlib.Path(scene).stem) / "render.json").read_text())
        entry["shapes"], entry["triangles"] = render["shapes"], render["triangles"]
        kinds = {k["accel"]: k for k in entry["kinds"]}
        for kind in entry["kinds"]:
            kind["one_thread_cpu_median_ms"] = median(kind["one_thread_cpu_ms"])
            counting = kind["counted_ns_per_ray"]  # one ray at a time, with and without counting
            kind["counted_median_ns"] = median(counting) if counting else None
            kind["uncounted_median_ns"] = median(kind["uncounted_ns_per_ray"]) if counting else None
        embree = kinds.get("embree")
        for kind in entry["kinds"]:
            kind["vs_embree"] = kind["one_thread_median_ms"] / embree["one_thread_median_ms"] if embree else None
            kind["cpu_vs_embree"] = (kind["one_thread_cpu_median_ms"] / embree["one_thread_cpu_median_ms"]
                                     if embree else None)
            kind["ns_per_shape_test"] = (kind["one_thread_median_ms"] * 1e6 / (entry["width"] * entry["height"] * entry["shapes"])
                                         if kind["accel"] == "linear" else None)
    return compare


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--work", required=True)
    parser.add_argument("--root", required=True)
    parser.add_argument("--mode", choices=["full", "tiny"], required=True)
    parser.add_argument("--command", required=True)
    parser.add_argument("--bench", required=True)
    parser.add_argument("--raycast", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--threads-all", type=int, required=True)
    parser.add_argument("--depth-range", type=float, nargs=2, required=True)
    parser.add_argument("--compare-scenes", nargs="+", required=True,
                        help="the comparison scenes as the repository names them, in --compare's order")
    parser.add_argument("--fly-kinds", nargs="+", required=True)
    parser.add_argument("--cost-kinds", nargs="+", required=True)
    parser.add_argument("--box-levels", type=int, nargs="+", required=True)
    parser.add_argument("--walk-scene", required=True, help="the walk's scene as the repository names it")
    parser.add_argument("--walk-kinds", nargs="+", required=True)
    args = parser.parse_args()

    work = pathlib.Path(args.work)
    load = lambda name: json.loads((work / name).read_text())
    commit, dirty, src_changed_files = git_description(args.root)
    results = {
        "report": {
            "mode": args.mode,
            "command": args.command,
            "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "commit": commit,
            "uncommitted_changes": dirty,
            "src_uncommitted_files": src_changed_files,
        },
        "machine": dict(cpu_model=cpu_model(), cores=os.cpu_count(), nproc=args.threads_all, caches=caches(),
                        **build_description(args.bench)),
        "scene": dict(path=args.scene, **scene_lines(args.root, args.scene)),
        "ray_epsilon": ray_epsilon(args.root),
        "bench": load("bench.json"),
        "compare": compare_results(load("compare.json"), args.compare_scenes, work),
        "yardstick": load("yardstick.json")["yardstick"],
        "fly": {kind: load("fly/%s.json" % kind) for kind in args.fly_kinds},
        "fly_window": load("fly_window.json"),
        "mesh_memory": mesh_memory(work, args.fly_kinds),
        "timing_one_thread": load("timing_one.json"),
        "timing_all_threads": load("timing_all.json"),
        "images": {
            "render": load("images/render.json"),
            "depth_range": args.depth_range,
            "files": ["diffuse.png", "depth.png", "normal.png"],
        },
        # Each counting structure's cost pass (render.json of --headless --keys 4), and the
        # trees' box levels drawn (window.json and the boxes' count are in the images).
        "cost": {kind: load("cost_%s/render.json" % kind) for kind in args.cost_kinds},
        "box_levels": args.box_levels,
        "walk": walk_results(work, args.walk_scene, args.walk_kinds),
        "course": COURSE,
        "targets": TARGETS,
        "development": DEVELOPMENT,
    }
    json.dump(results, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
