"""The values of the lab report's "one ray's walk": one pixel's inspect.json from each tree, as a
table of what the walk did and as each walk's steps. Standard library only."""
from page_tables import NAMES, count


def t_text(t):
    return "—" if t is None else "%.4g" % t


def outcomes(steps, kind):
    tally = {}
    for step in steps:
        if step["kind"] == kind:
            tally[step["outcome"]] = tally.get(step["outcome"], 0) + 1
    return tally


def summary(walk):
    """What one walk came to: its tests by outcome, where the hit was found, and the boxes it
    opened that lie wholly beyond the hit (the ray enters them farther than the hit's t)."""
    steps = walk["steps"]
    hit_t = walk["hit"]["t"] if walk["hit"] else None
    boxes, shapes = outcomes(steps, "box"), outcomes(steps, "shape")
    found = [i for i, step in enumerate(steps) if step["kind"] == "shape" and step["outcome"] == "hit"]
    opened = [s for s in steps if s["kind"] == "box" and s["outcome"] == "opened"]
    beyond = [s for s in opened if hit_t is not None and s["t_enter"] > hit_t]
    first_hit = found[0] if found else len(steps)
    return {
        "boxes": walk["box_tests"], "shapes": walk["shape_tests"],
        "opened": boxes.get("opened", 0), "skipped": boxes.get("skipped", 0), "missed": boxes.get("missed", 0),
        "hit": shapes.get("hit", 0), "farther": shapes.get("farther", 0), "miss": shapes.get("miss", 0),
        "last_hit_step": found[-1] + 1 if found else None, "steps": len(steps),
        "opened_before_hit": sum(1 for s in steps[:first_hit] if s["kind"] == "box" and s["outcome"] == "opened"),
        "opened_beyond": len(beyond),
        "deepest": max((s["level"] for s in steps if s["kind"] == "box"), default=0),
        "hit_t": hit_t, "hit_shape": walk["hit"]["shape"] if walk["hit"] else None,
    }


def summary_table(walks):
    kinds = list(walks)
    rows = [
        ("boxes tested: opened, skipped, missed",
         lambda s: "%s: %s, %s, %s" % (count(s["boxes"]), count(s["opened"]), count(s["skipped"]), count(s["missed"]))),
        ("shapes tested: hit, farther, missed",
         lambda s: "%s: %s, %s, %s" % (count(s["shapes"]), count(s["hit"]), count(s["farther"]), count(s["miss"]))),
        ("boxes opened before the first hit", lambda s: count(s["opened_before_hit"])),
        ("boxes opened that lie beyond the hit", lambda s: count(s["opened_beyond"])),
        ("the hit found at step", lambda s: "%s of %s" % (count(s["last_hit_step"]) if s["last_hit_step"] else "—",
                                                          count(s["steps"]))),
        ("deepest level reached", lambda s: str(s["deepest"])),
        ("the hit: shape, t", lambda s: "%s, %s" % (count(s["hit_shape"]) if s["hit_shape"] is not None else "none",
                                                    t_text(s["hit_t"]))),
    ]
    lines = ["| | " + " | ".join(NAMES[k] for k in kinds) + " |", "|---|" + "---:|" * len(kinds)]
    for label, cell in rows:
        lines.append("| %s | %s |" % (label, " | ".join(cell(walks[k]["summary"]) for k in kinds)))
    return "\n".join(lines)


def step_table(walk):
    """Every step as the terminal's table prints it (raycast --inspect)."""
    lines = ["| step | kind | id | level | t | outcome | best so far |", "|---:|---|---:|---:|---:|---|---:|"]
    box = 0
    for number, step in enumerate(walk["steps"], 1):
        if step["kind"] == "box":
            box += 1
            lines.append("| %d | box | %d | %d | %s | %s | %s |" % (number, box, step["level"], t_text(step["t_enter"]),
                                                                    step["outcome"], t_text(step["best"])))
        else:
            lines.append("| %d | shape | %s | | %s | %s | %s |" % (number, count(step["shape"]), t_text(step["t"]),
                                                                   step["outcome"], t_text(step["best"])))
    return "\n".join(lines)


def walk_values(walk_results, block):
    """The placeholders of the section, from results.json's "walk"."""
    walks = walk_results["walks"]
    for walk in walks.values():
        walk["summary"] = summary(walk["inspect"])
    kd, ours = walks["kdbvh"]["summary"], walks["bvh"]["summary"]
    more = "walk.kdbvh_more" if kd["boxes"] > ours["boxes"] else "walk.bvh_not_fewer"
    return {
        "walk_scene": walk_results["scene"], "walk_size": "%d×%d" % tuple(walk_results["size"]),
        "walk_pixel": "%d,%d" % tuple(walk_results["pixel"]),
        "walk_pictures": " ".join("![%s's walk](walk_%s.png)" % (NAMES[k], k) for k in walks),
        "walk_summary_table": summary_table(walks),
        "walk_difference": block(more, kd_boxes=count(kd["boxes"]), bvh_boxes=count(ours["boxes"]),
                                 kd_before=count(kd["opened_before_hit"]), kd_beyond=count(kd["opened_beyond"]),
                                 bvh_skipped=count(ours["skipped"]), bvh_beyond=count(ours["opened_beyond"])),
        "walk_steps_kdbvh": count(kd["steps"]), "walk_steps_bvh": count(ours["steps"]),
        "walk_table_kdbvh": step_table(walks["kdbvh"]["inspect"]),
        "walk_table_bvh": step_table(walks["bvh"]["inspect"]),
    }
