"""The engineering record's section on our BVH against Embree as its users use it, from
results.json's "yardstick" (raycast_bench --yardstick) and the blocks of sections/yardstick.md,
and the rows of the targets table that it settles. Standard library only.
"""
import os

from page_tables import count, ms, plural, size

BLOCK_NAMES = "yardstick.section yardstick.row yardstick.worst_item".split()

FRAMES = {  # the keys the blocks use, by the benchmark's frame names
    "bvh query": "query", "bvh packets 4x2": "packets", "embree rtcIntersect1 high": "high", "embree rtcIntersect1 medium": "medium",
    "embree rtcIntersect8 4x2 high": "packet8", "embree rtcIntersect16 4x4 high": "packet16",
    "bvh renderer": "renderer", "embree renderer (--accel embree)": "embree_renderer",
}
BUILDS = {"bvh": "bvh_build", "embree medium": "medium_build", "embree high": "high_build"}
RATIO_WORDS = {
    "query_vs_embree_intersect1_high": "query frame / rtcIntersect1 HIGH",
    "query_vs_embree_intersect1_medium": "query frame / rtcIntersect1 MEDIUM",
    "query_vs_embree_intersect8": "query frame / rtcIntersect8",
    "query_vs_embree_intersect16": "query frame / rtcIntersect16",
    "packets_vs_embree_intersect8": "packet frame / rtcIntersect8",
    "packets_vs_query": "packet frame / query frame",
    "renderer_vs_query": "renderer frame / query frame",
    "renderer_vs_packets": "renderer frame / packet frame",
    "build_vs_embree_medium": "build / Embree's MEDIUM build",
}


def scene_name(path):
    return os.path.basename(path)


def ratio_text(value):
    return "-" if value is None else "%.2f×" % value


def medians(entries, names):
    return {names[e["name"]]: e["median_ms"] for e in entries if e["name"] in names}


def row(block, scene):
    frames, builds, ratios = medians(scene["frames"], FRAMES), medians(scene["builds"], BUILDS), scene["ratios"]
    return block("yardstick.row", scene=scene_name(scene["scene"]), size=size(scene), shapes=count(scene["shapes"]),
                 hit="%.0f %%" % (100.0 * scene["hit_pixels"] / (scene["width"] * scene["height"])),
                 **{key: ms(value) for key, value in frames.items()}, **{key: ms(value) for key, value in builds.items()},
                 vs_high=ratio_text(ratios["query_vs_embree_intersect1_high"]),
                 vs_packet8=ratio_text(ratios["packets_vs_embree_intersect8"]),
                 renderer_vs_query=ratio_text(ratios["renderer_vs_packets"]),
                 build_ratio=ratio_text(ratios["build_vs_embree_medium"]))


def worst(yardstick, name):
    return next((w for w in yardstick["worst"] if w["ratio"] == name), None)


def section(block, yardstick):
    scenes = yardstick["scenes"]
    other = max(f["other_shape_pixels"] for s in scenes for f in s["frames"])
    return block("yardstick.section", passes=plural(len(scenes[0]["frames"][0]["wall_ms"]), "pass", "passes"),
                 rows="\n".join(row(block, s) for s in scenes), other_pixels=count(other),
                 worst="; ".join(block("yardstick.worst_item", what=RATIO_WORDS[w["ratio"]], ratio=ratio_text(w["value"]),
                                       scene=scene_name(w["scene"])) for w in yardstick["worst"]))


def target_rows(block, verdict, yardstick, targets):
    """The four targets the yardstick settles, each on its worst scene."""
    rows = []
    for name, target_key, label in (
            ("query_vs_embree_intersect1_high", "query_vs_embree_intersect1_max", "targets.yardstick_query"),
            ("renderer_vs_packets", "renderer_vs_query_max", "targets.yardstick_renderer"),
            ("packets_vs_embree_intersect8", "packets_vs_embree_intersect8_max", "targets.yardstick_packets"),
            ("build_vs_embree_medium", "build_vs_embree_medium_max", "targets.yardstick_build")):
        w = worst(yardstick, name)
        if w:
            rows.append(block(label, max_ratio="%.2f" % targets[target_key], ratio=ratio_text(w["value"]),
                              scene=scene_name(w["scene"]), scenes=count(len(yardstick["scenes"])),
                              verdict=verdict(w["value"], targets[target_key])))
    return rows
