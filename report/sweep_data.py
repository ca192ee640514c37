#!/usr/bin/env python3
"""Writes each sweep of results.json as a whitespace table for gnuplot: DIR/KIND.dat with
columns N, then ms per frame of linear, kdbvh, bvh and embree (NaN where not timed), then their
build ms in the same order; and DIR/KIND.crossover and DIR/KIND.crossover_bvh holding the
crossover N of the linear list with the KdBVH and with the BVH (empty when there is none).
Usage: sweep_data.py results.json DIR
"""
import json
import pathlib
import sys

KINDS = ["linear", "kdbvh", "bvh", "embree"]


def number(value):
    return "NaN" if value is None else repr(value)


def main():
    results = json.loads(pathlib.Path(sys.argv[1]).read_text())
    out = pathlib.Path(sys.argv[2])
    for sweep in results["bench"]["sweeps"]:
        rows = ["# N " + " ".join(k + "_ms" for k in KINDS) + " " + " ".join(k + "_build_ms" for k in KINDS)]
        for point in sweep["points"]:
            accels = {a["accel"]: a for a in point["accels"]}
            frame = [accels[k].get("ms") if k in accels and accels[k].get("timed") else None for k in KINDS]
            build = [accels[k]["build_ms"] if k in accels else None for k in KINDS]
            rows.append("%d %s" % (point["n"], " ".join(number(v) for v in frame + build)))
        (out / (sweep["kind"] + ".dat")).write_text("\n".join(rows) + "\n")
        for key, suffix in (("crossover", "crossover"), ("crossover_bvh", "crossover_bvh")):
            crossover = sweep[key]
            value = crossover["n"] if crossover["status"] == "between" else ""
            (out / (sweep["kind"] + "." + suffix)).write_text("%s\n" % value)


if __name__ == "__main__":
    main()
