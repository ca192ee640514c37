"""The report's section on one ray's walk through both trees, and its steps for the engineering
record, from results.json's "walk" (collect_results.py) and the blocks of sections/walk.md.
Standard library only.
"""
from page_tables import NAMES, count, size

BLOCK_NAMES = """walk.section walk.row walk.hit walk.no_hit walk.difference walk.kdbvh_dearer walk.kdbvh_not_dearer
    walk.beyond walk.beyond_kdbvh walk.beyond_none walk.steps walk.step_table walk.step_row walk.steps_more""".split()
MAX_STEP_ROWS = 300  # a table a tree; results.json keeps every step


def t_text(t):
    return "-" if t is None else "%.3f" % t


def hit_text(block, walk):
    hit = walk["hit"]
    return block("walk.hit", shape=count(hit["shape"]), t=t_text(hit["t"])) if hit else block("walk.no_hit")


def row(block, kind, walk):
    return block("walk.row", tree=NAMES[kind], box_tests=count(walk["box_tests"]), opened=count(walk["boxes_opened"]),
                 skipped=count(walk["boxes_skipped"]), missed=count(walk["boxes_missed"]),
                 shape_tests=count(walk["shape_tests"]), hit=count(walk["shapes_hit"]),
                 farther=count(walk["shapes_farther"]), missed_shapes=count(walk["shapes_missed"]),
                 before_first_hit=count(walk["boxes_before_first_hit"]),
                 beyond_hit=count(walk["boxes_opened_beyond_hit"]), hit_text=hit_text(block, walk),
                 hit_step=count(walk["hit_step"]) if walk["hit_step"] else "-", steps=count(walk["step_count"]))


def beyond(block, walks):
    sentences = []
    for kind, walk in walks.items():
        n = walk["boxes_opened_beyond_hit"]
        if n and kind == "kdbvh":
            sentences.append(block("walk.beyond_kdbvh", n=count(n)))
        elif n:
            sentences.append(block("walk.beyond", tree=NAMES[kind], n=count(n)))
    return " ".join(sentences) or block("walk.beyond_none")


def section(block, walk):
    walks = walk["kinds"]
    kdbvh, bvh = walks["kdbvh"], walks["bvh"]
    first = next(iter(walks.values()))
    difference = block("walk.difference", kdbvh_tests=count(kdbvh["tests"]), bvh_tests=count(bvh["tests"]),
                       ratio="%.2f" % walk["kdbvh_vs_bvh_tests"],
                       reason=block("walk.kdbvh_dearer" if kdbvh["tests"] > bvh["tests"] else "walk.kdbvh_not_dearer"),
                       beyond=beyond(block, walks))
    return block("walk.section", x=first["pixel"][0], y=first["pixel"][1], scene=walk["scene"], size=size(first),
                 rows="\n".join(row(block, kind, w) for kind, w in walks.items()), difference=difference)


def step_row(block, number, step, boxes_so_far):
    is_box = step["kind"] == "box"
    return block("walk.step_row", step=count(number), kind=step["kind"],
                 id=count(boxes_so_far) if is_box else count(step["shape"]),
                 level=step["level"] if is_box else "", t=t_text(step["t_enter"] if is_box else step["t"]),
                 outcome=step["outcome"], best="—" if step["best"] is None else t_text(step["best"]))


def step_table(block, kind, walk):
    rows, boxes = [], 0
    for number, step in enumerate(walk["steps"][:MAX_STEP_ROWS], start=1):
        boxes += step["kind"] == "box"
        rows.append(step_row(block, number, step, boxes))
    left = len(walk["steps"]) - len(rows)
    return block("walk.step_table", tree=NAMES[kind], steps="%s steps" % count(walk["step_count"]),
                 rows="\n".join(rows), more=block("walk.steps_more", n=count(left)) if left else "")


def steps(block, walk):
    first = next(iter(walk["kinds"].values()))
    return block("walk.steps", x=first["pixel"][0], y=first["pixel"][1], scene=walk["scene"], size=size(first),
                 tables="\n\n".join(step_table(block, kind, w) for kind, w in walk["kinds"].items()))
