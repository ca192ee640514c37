#!/usr/bin/env python3
"""Writes each sweep of results.json as a whitespace table for gnuplot: DIR/KIND.dat with
columns N, linear ms per frame (NaN where not timed), KdBVH ms per frame, and DIR/KIND.crossover
holding the crossover N (empty when there is none). Usage: sweep_data.py results.json DIR
"""
import json
import pathlib
import sys


def main():
    results = json.loads(pathlib.Path(sys.argv[1]).read_text())
    out = pathlib.Path(sys.argv[2])
    for sweep in results["bench"]["sweeps"]:
        rows = ["# N linear_ms kdbvh_ms"]
        for point in sweep["points"]:
            linear = point["linear_ms"] if point["linear_ms"] is not None else "NaN"
            rows.append("%d %r %r" % (point["n"], linear, point["kdbvh_ms"]))
        (out / (sweep["kind"] + ".dat")).write_text("\n".join(rows) + "\n")
        crossover = sweep["crossover"]
        value = crossover["n"] if crossover["status"] == "between" else ""
        (out / (sweep["kind"] + ".crossover")).write_text("%s\n" % value)


if __name__ == "__main__":
    main()
