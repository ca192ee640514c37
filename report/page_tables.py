"""The report's tables, and the number formats they and the page's sentences share.

Each table function returns Markdown rows (and, where its columns depend on the run, its header);
a table whose header is fixed has it in README.template.md or sections/*.md. Standard library only.
"""

KINDS = ["linear", "kdbvh", "bvh", "embree"]
NAMES = {"linear": "linear list", "kdbvh": "KdBVH", "bvh": "BVH (ours)", "embree": "Embree"}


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


def count_or_fraction(value):
    return "{:,.0f}".format(value) if value >= 1000 else "%.1f" % value


def ns(value):
    return "{:,.0f}".format(value) if value >= 100 else "%.1f" % value


def size(entry):
    return "%d×%d" % (entry["width"], entry["height"])


def kind_of(entry, accel):
    return next(k for k in entry["kinds"] if k["accel"] == accel)


def accel_ms(point, kind):
    """A sweep point's ms per frame for one accelerator, None where it was not timed."""
    for a in point["accels"]:
        if a["accel"] == kind:
            return a.get("ms") if a.get("timed") else None
    return None


def accel_build_ms(point, kind):
    return next((a["build_ms"] for a in point["accels"] if a["accel"] == kind), None)


def timing_table(timing, derived=True):
    """The passes, their average and median, the builds and the factor of the averages (the
    course's table); with derived, also the factors the page computes (medians, vs the KdBVH)."""
    kinds = [k for k in KINDS if k + "_ms" in timing]
    cells = lambda f: " | ".join(f(k) for k in kinds)
    rows = ["| pass | " + cells(lambda k: NAMES[k] + ", ms") + " |", "|---:|" + "---:|" * len(kinds)]
    for i in range(timing["passes"]):
        rows.append("| %d | %s |" % (i + 1, cells(lambda k: ms(timing[k + "_ms"][i]))))
    rows.append("| average | %s |" % cells(lambda k: ms(timing[k + "_avg_ms"])))
    rows.append("| median | %s |" % cells(lambda k: ms(timing[k + "_median_ms"])))
    rows.append("| build, ms (apart from the passes) | %s |" % cells(lambda k: ms(timing[k + "_build_ms"])))
    rows.append("| **factor vs the linear list** (averages) | %s |" % cells(
        lambda k: "1" if k == "linear" else "**%s**" % factor(timing[k + "_speedup"])))
    if derived:
        rows.append("| factor vs the linear list (medians) | %s |" % cells(
            lambda k: "1" if k == "linear" else factor(timing["linear_median_ms"] / timing[k + "_median_ms"])))
        rows.append("| factor vs the KdBVH (averages) | %s |" % cells(
            lambda k: factor(timing["kdbvh_avg_ms"] / timing[k + "_avg_ms"])))
    return "\n".join(rows)


def compare_rows(entry):
    rows = []
    for k in entry["kinds"]:
        tests, scaling = k["tests_per_ray"], k["scaling"]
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


def sweep_rows(sweep):
    rows = []
    for p in sweep["points"]:
        frame = {k: accel_ms(p, k) for k in KINDS}
        ratio = lambda k: factor(frame["linear"] / frame[k]) if frame["linear"] and frame[k] else "—"
        rows.append("| %s | %.3g | %.0f %% | %s | %s | %s | %s | %s | %s | %s | %d | %s | %s | %s |" % (
            count(p["n"]), p["size"], 100.0 * p["hit_pixels"] / p["rays"],
            ms(frame["linear"]), ms(frame["kdbvh"]), ms(frame["bvh"]), ms(frame["embree"]),
            ratio("kdbvh"), ratio("bvh"), count(p["nodes"]), p["depth"],
            ms(accel_build_ms(p, "kdbvh")), ms(accel_build_ms(p, "bvh")), ms(accel_build_ms(p, "embree"))))
    return "\n".join(rows)


def fly_rows(fly):
    return "\n".join("| %s | %d | %s | %s | %s | %s |" % (
        NAMES[k], f["frames"], ms(f["median_ms"]), ms(f["p95_ms"]),
        "%.0f" % f["median_fps"] if f["median_fps"] >= 10 else "%.2g" % f["median_fps"], ms(f["build_ms"]))
        for k, f in ((k, fly[k]) for k in KINDS if k in fly))


def cost_rows(cost):
    """Each counting structure's mean and largest work per ray, from its cost pass."""
    return "\n".join("| %s | %.1f | %.1f | **%.1f** | %s + %s | %s ns |" % (
        kind, c["box_tests_per_ray"], c["shape_tests_per_ray"], c["box_tests_per_ray"] + c["shape_tests_per_ray"],
        count(c["box_tests_per_ray_max"]), count(c["shape_tests_per_ray_max"]), count(round(c["ns_per_ray"])))
        for kind, c in cost.items())


def boxes_table(levels):
    rows = ["| | " + " | ".join("level %d" % level for level in levels) + " |", "|---|" + "---|" * len(levels)]
    for kind in ("kdbvh", "bvh"):
        rows.append("| %s | " % kind + " | ".join("![%s boxes, level %d](boxes_%s_%d.png)" % (kind, level, kind, level)
                                                   for level in levels) + " |")
    return "\n".join(rows)
