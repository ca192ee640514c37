#!/usr/bin/env python3
"""Writes the benchmark's fixed set of scenes the structures were never tuned on.

    scenes/bench/make_scenes.py OUT_DIR

The structures' parameters were chosen on raycast's own two scenes (the test room and the
bunny close-up). These five scenes ask other things of them, so that `raycast_bench --yardstick`
on each shows whether the choices hold up beyond the scenes they were made on:

  bunny_far.scn         the bunny alone, whole, on a third of a 1024x768 view: most rays
                        miss, many pass close to the silhouette
  floor_grazing.scn     a view along a tessellated floor (floor_grid.obj, 180,000 triangles)
                        from just above it: long rays meeting the floor at grazing angles
  room_inside.scn       inside a closed room: every ray hits, meshes and primitives mixed
  random_triangles.scn  1,000,000 small random triangles in a cube (random_triangles.ply)
  spheres_10k.scn       10,000 random spheres of varied radii in a cube

OUT_DIR is created if need be. The script writes only the files named above and the meshes
they draw (floor_grid.obj and random_triangles.ply, which it makes, and bunny.ply and
torus_knot.obj, copied from scenes/), so the folder is self-contained; each file goes to a
temporary file in OUT_DIR first and is renamed into place with os.replace, overwriting an
older copy and nothing else.

The set is deterministic: each scene draws from its own random.Random seeded with a fixed
number, never the module's global generator, and only through random(), whose sequence
Python keeps the same from version to version; numbers are written with fixed formats, so
every run writes the same bytes. The set is made once and never changed to suit the code.

Python 3, standard library only; it takes a few seconds, most of them the random triangles.
"""

import array
import math
import os
import random
import shutil
import struct
import sys
from pathlib import Path

SCENES_DIR = Path(__file__).resolve().parent.parent  # where bunny.ply and torus_knot.obj lie

# One fixed seed per scene: never change them (see the module docstring).
SEED_FLOOR = 1001
SEED_ROOM = 1002
SEED_TRIANGLES = 1003
SEED_SPHERES = 1004

# The meshes of scenes/, as the scenes place them (see scenes/README.md).
# bunny.ply is y-up; `x 90` maps a file point (x, y, z) to (x, -z, y). Its box in the file is
# x -0.0946899..0.0610091, y 0.0329874..0.187321, z -0.0618736..0.0587997.
BUNNY_SCALE = 6.0  # about 0.93 tall once upright
BUNNY_FILE_MIN = (-0.0946899, 0.0329874, -0.0618736)
BUNNY_FILE_MAX = (0.0610091, 0.187321, 0.0587997)
# torus_knot.obj lies around its z axis within x -0.87462..1.07, y -1.0158..1.0158,
# z -0.41807..0.41807; `x 90` at scale 0.5 stands it up about 1 across and 1.02 tall.
KNOT_SCALE = 0.5
KNOT_FILE_Y_MAX = 1.0158


# --- writing files -------------------------------------------------------------------------

def temporary_path(out_dir, name):
    return out_dir / ".{}.{}.tmp".format(name, os.getpid())


def write_file(out_dir, name, write):
    """Calls write(binary file) on a temporary file in out_dir, then renames it to name."""
    tmp = temporary_path(out_dir, name)
    try:
        with open(tmp, "xb") as f:
            write(f)
        os.replace(tmp, out_dir / name)
    except BaseException:
        if tmp.exists():
            tmp.unlink()
        raise


def write_text(out_dir, name, text):
    write_file(out_dir, name, lambda f: f.write(text.encode("ascii")))


def copy_mesh(out_dir, name):
    """Copies scenes/NAME into out_dir (through a temporary file and os.replace)."""
    tmp = temporary_path(out_dir, name)
    try:
        shutil.copyfile(SCENES_DIR / name, tmp)
        os.replace(tmp, out_dir / name)
    except BaseException:
        if tmp.exists():
            tmp.unlink()
        raise


def num(x):
    """x with at most six decimals, no trailing zeros, never '-0'."""
    text = "{:.6f}".format(x).rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def line(command, *values):
    return " ".join([command] + [v if isinstance(v, str) else num(v) for v in values])


def brdf(kd, ks=(0, 0, 0), alpha=1):
    return line("brdf", *kd, *ks, alpha)


# --- the camera ----------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(a):
    n = math.sqrt(dot(a, a))
    return (a[0] / n, a[1] / n, a[2] / n)


def look_angles(eye, target):
    """(yaw, pitch) in degrees such that `z YAW x PITCH` looks from eye at target, z up.

    `x PITCH` turns the camera's -z to (0, sin PITCH, -cos PITCH) (PITCH 90: along +y), and
    `z YAW` then turns that about z, so the view direction is
    (-sin YAW sin PITCH, cos YAW sin PITCH, -cos PITCH)."""
    d = normalize(sub(target, eye))
    pitch = math.degrees(math.acos(max(-1.0, min(1.0, -d[2]))))
    yaw = math.degrees(math.atan2(-d[0], d[1]))
    return round(yaw, 3), round(pitch, 3)


def fitting_ry(eye, target, points, aspect, margin):
    """The least ry that shows every point (times margin), the camera looking at target."""
    f = normalize(sub(target, eye))
    r = normalize(cross(f, (0.0, 0.0, 1.0)))
    u = cross(r, f)
    need = 0.0
    for p in points:
        v = sub(p, eye)
        depth = dot(v, f)
        need = max(need, abs(dot(v, u)) / depth, abs(dot(v, r)) / depth / aspect)
    return round(need * margin, 4)


def camera_line(eye, target, ry):
    yaw, pitch = look_angles(eye, target)
    return line("camera", *eye, ry, "z", yaw, "x", pitch)


def box_corners(lo, hi):
    return [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]


def bunny_mesh_line(cx, cy, base_z):
    """The bunny upright (x 90, scale 6), its box centred on (cx, cy), its lowest point at base_z."""
    s = BUNNY_SCALE
    tx = cx - s * (BUNNY_FILE_MIN[0] + BUNNY_FILE_MAX[0]) / 2
    ty = cy + s * (BUNNY_FILE_MIN[2] + BUNNY_FILE_MAX[2]) / 2  # world y = -file z
    tz = base_z - s * BUNNY_FILE_MIN[1]
    return line("mesh", "bunny.ply", tx, ty, tz, s, "x", 90)


def bunny_half_size():
    s = BUNNY_SCALE
    return (s * (BUNNY_FILE_MAX[0] - BUNNY_FILE_MIN[0]) / 2,
            s * (BUNNY_FILE_MAX[2] - BUNNY_FILE_MIN[2]) / 2,
            s * (BUNNY_FILE_MAX[1] - BUNNY_FILE_MIN[1]))  # the last: its full height


def knot_mesh_line(cx, cy, base_z):
    """The torus knot standing upright (x 90, scale 0.5), its lowest point at base_z."""
    return line("mesh", "torus_knot.obj", cx, cy, base_z + KNOT_SCALE * KNOT_FILE_Y_MAX,
                KNOT_SCALE, "x", 90)


# --- 1. bunny_far --------------------------------------------------------------------------

def bunny_far(out_dir):
    # The bunny upright, its box centred on the z axis, standing on z = 0 (nothing else there).
    # Seen from its left side and a little above, 12 units away, the view centred on the
    # bunny's picture (a little below its box's centre, z 0.46); ry leaves it a margin of 5%
    # of the height above and below, and makes it cover about a third of the pixels.
    eye = (-4.2, -11.2, 2.6)
    target = (0.0, 0.0, 0.44)
    ry = 0.0455
    text = "\n".join([
        "# Benchmark scene (fixed set, see README.md): the Stanford bunny (69,451 triangles)",
        "# alone, seen whole from 12 units away at 1024x768. It covers about a third of the",
        "# pixels, so most rays miss everything and many pass close to its silhouette, where a",
        "# structure's boxes are loose. No slab, no floor. z is up.",
        "# Written by make_scenes.py; never edit it by hand.",
        "",
        line("screen", 1024, 768),
        camera_line(eye, target, ry),
        "",
        brdf((0.8, 0.65, 0.45), (0.1, 0.1, 0.1), 10),
        bunny_mesh_line(0.0, 0.0, 0.0),
        "",
    ])
    write_text(out_dir, "bunny_far.scn", text)
    copy_mesh(out_dir, "bunny.ply")
    return 69451


# --- 2. floor_grazing ----------------------------------------------------------------------

FLOOR_SIZE = 20.0     # the floor spans x and y from -10 to 10
FLOOR_QUADS = 300     # quads along each side: 300 x 300 quads, 180,000 triangles
FLOOR_RELIEF = 0.002  # the largest height, as a fraction of FLOOR_SIZE (0.04 units)


class ValueNoise:
    """Seeded smooth noise: random values on a few coarse lattices, smoothstep-interpolated."""

    OCTAVES = ((4, 1.0), (9, 0.5), (19, 0.25))  # cells across the floor, weight

    def __init__(self, rng, size):
        self.size = size
        self.lattices = []
        for cells, weight in self.OCTAVES:
            values = [[2 * rng.random() - 1 for _ in range(cells + 1)] for _ in range(cells + 1)]
            self.lattices.append((cells, weight, values))

    def __call__(self, x, y):
        u0 = (x / self.size) + 0.5  # 0..1 across the floor
        v0 = (y / self.size) + 0.5
        total = 0.0
        for cells, weight, values in self.lattices:
            u = min(max(u0, 0.0), 1.0) * cells
            v = min(max(v0, 0.0), 1.0) * cells
            i = min(int(u), cells - 1)
            j = min(int(v), cells - 1)
            fu = u - i
            fv = v - j
            fu = fu * fu * (3 - 2 * fu)
            fv = fv * fv * (3 - 2 * fv)
            a = values[j][i] + (values[j][i + 1] - values[j][i]) * fu
            b = values[j + 1][i] + (values[j + 1][i + 1] - values[j + 1][i]) * fu
            total += weight * (a + (b - a) * fv)
        return total


def floor_grazing(out_dir):
    rng = random.Random(SEED_FLOOR)
    noise = ValueNoise(rng, FLOOR_SIZE)
    n = FLOOR_QUADS
    step = FLOOR_SIZE / n
    coords = [-FLOOR_SIZE / 2 + k * step for k in range(n + 1)]
    raw = [[noise(x, y) for x in coords] for y in coords]
    peak = max(abs(h) for row in raw for h in row)
    scale = FLOOR_RELIEF * FLOOR_SIZE / peak

    def height(x, y):
        return noise(x, y) * scale

    def write_grid(f):
        out = ["# floor_grid.obj, written by make_scenes.py: a {0}x{0} grid of quads, two".format(n),
               "# triangles each, over x, y in -{0}..{0}, z a gentle seeded height (|z| <= {1}).".format(
                   num(FLOOR_SIZE / 2), num(FLOOR_RELIEF * FLOOR_SIZE)),
               "# {} vertices, {} triangles; no normals (the loader makes smooth ones).".format(
                   (n + 1) ** 2, 2 * n * n)]
        for j, y in enumerate(coords):
            for i, x in enumerate(coords):
                out.append("v {:.6f} {:.6f} {:.6f}".format(x, y, raw[j][i] * scale))
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i + 1  # OBJ counts from 1; a b above c d, counter-clockwise from +z
                b = a + 1
                c = a + n + 1
                d = c + 1
                out.append("f {} {} {}".format(a, b, d))
                out.append("f {} {} {}".format(a, d, c))
        f.write(("\n".join(out) + "\n").encode("ascii"))

    write_file(out_dir, "floor_grid.obj", write_grid)

    # The camera stands near one corner, 1% of the floor's width above it, and looks along the
    # diagonal 1.3 degrees down through a narrow lens (ry 0.065, 7.4 degrees top to bottom).
    # The horizon lies two thirds of the way up the picture; the rays below it meet the floor
    # at most 5 degrees from grazing, from 2.3 units away to the far edge 26 units off, half of
    # them beyond 3.7 units (18 times the eye's height). The bunny and the knot stand far enough
    # off (19 and 21.5 units) that their tops, above the eye, stay inside the picture.
    eye_xy = (-8.5, -8.5)
    eye = (eye_xy[0], eye_xy[1], height(*eye_xy) + 0.01 * FLOOR_SIZE)
    ahead = normalize((1.0, 1.0, 0.0))
    tilt = math.tan(math.radians(1.3))
    target = (eye[0] + ahead[0], eye[1] + ahead[1], eye[2] - tilt)
    ry = 0.065

    def along(distance, sideways):
        """The floor point distance ahead of the eye and sideways to its right."""
        return (eye_xy[0] + ahead[0] * distance + ahead[1] * sideways,
                eye_xy[1] + ahead[1] * distance - ahead[0] * sideways)

    bunny_xy = along(19.0, -0.75)
    knot_xy = along(21.5, 0.75)
    sink = 0.01  # both stand a hair into the floor, so no gap shows under them
    text = "\n".join([
        "# Benchmark scene (fixed set, see README.md): a grazing view along a floor at 800x600.",
        "# The floor is floor_grid.obj: {0}x{0} quads, 180,000 triangles, {1} units square, with".format(
            n, num(FLOOR_SIZE)),
        "# seeded height noise of at most {} units, so that it is not perfectly flat. The bunny and".format(
            num(FLOOR_RELIEF * FLOOR_SIZE)),
        "# the torus knot stand on it. The eye is {} units (1% of the width) above the floor and".format(
            num(0.01 * FLOOR_SIZE)),
        "# looks along the diagonal 1.3 degrees down through a narrow lens: most rays travel far",
        "# (the floor's hits half beyond 3.7 units) and meet it within 5 degrees of grazing,",
        "# crossing many of its boxes on the way. z is up.",
        "# Written by make_scenes.py; never edit it by hand.",
        "",
        line("screen", 800, 600),
        camera_line(eye, target, ry),
        "",
        "# the floor",
        brdf((0.55, 0.6, 0.5)),
        line("mesh", "floor_grid.obj", 0, 0, 0, 1),
        "",
        "# the bunny and the torus knot standing on it",
        brdf((0.85, 0.8, 0.7), (0.1, 0.1, 0.1), 10),
        bunny_mesh_line(bunny_xy[0], bunny_xy[1], height(*bunny_xy) - sink),
        brdf((0.95, 0.55, 0.1), (0.4, 0.4, 0.4), 30),
        knot_mesh_line(knot_xy[0], knot_xy[1], height(*knot_xy) - sink),
        "",
    ])
    write_text(out_dir, "floor_grazing.scn", text)
    copy_mesh(out_dir, "bunny.ply")
    copy_mesh(out_dir, "torus_knot.obj")
    return 2 * n * n + 69451 + 11520


# --- 3. room_inside ------------------------------------------------------------------------

def room_inside(out_dir):
    rng = random.Random(SEED_ROOM)
    # The room's inside is x -4..4, y -3..3, z 0..3. Each wall, the floor and the ceiling is a
    # box 0.2 thick outside it; the walls reach into the floor and ceiling and into each other,
    # so the room is closed on every side and every ray from inside hits.
    X, Y, Z, T = 4.0, 3.0, 3.0, 0.2
    shapes = 0
    out = [
        "# Benchmark scene (fixed set, see README.md): a view from inside a closed room at 800x600.",
        "# Six boxes make the walls, floor and ceiling, closed on every side, so that every ray",
        "# hits; inside are a table of boxes and cylinders, spheres, the bunny (69,451 triangles)",
        "# and the torus knot (11,520). Shapes of every kind, large and small, near and far. z is up.",
        "# Written by make_scenes.py; never edit it by hand.",
        "",
        line("screen", 800, 600),
    ]
    eye = (0.6, -2.55, 1.65)
    target = (-0.3, 3.0, 0.75)
    out += [camera_line(eye, target, 0.72), ""]

    out += ["# floor and ceiling", brdf((0.55, 0.45, 0.35)),
            line("box", -X - T, -Y - T, -T, 2 * (X + T), 2 * (Y + T), T),
            brdf((0.9, 0.9, 0.85)),
            line("box", -X - T, -Y - T, Z, 2 * (X + T), 2 * (Y + T), T),
            "# the walls: back (+y), front (-y), left (-x), right (+x)",
            brdf((0.75, 0.75, 0.8)),
            line("box", -X - T, Y, -T, 2 * (X + T), T, Z + 2 * T),
            brdf((0.7, 0.8, 0.7)),
            line("box", -X - T, -Y - T, -T, 2 * (X + T), T, Z + 2 * T),
            brdf((0.55, 0.7, 0.85)),
            line("box", -X - T, -Y - T, -T, T, 2 * (Y + T), Z + 2 * T),
            brdf((0.85, 0.75, 0.55)),
            line("box", X, -Y - T, -T, T, 2 * (Y + T), Z + 2 * T),
            ""]
    shapes += 6

    # The table: top 2.4 x 1.4 at 0.8..0.88, four cylinder legs; a low box shelf under it.
    tx0, ty0, tw, td, th = -1.4, 0.2, 2.4, 1.4, 0.8
    out += ["# the table: a box top on four cylinder legs, a shelf box under it",
            brdf((0.6, 0.35, 0.15), (0.2, 0.2, 0.2), 20),
            line("box", tx0, ty0, th, tw, td, 0.08),
            brdf((0.35, 0.2, 0.1))]
    for lx in (tx0 + 0.1, tx0 + tw - 0.1):
        for ly in (ty0 + 0.1, ty0 + td - 0.1):
            out.append(line("cylinder", lx, ly, 0, 0, 0, th, 0.05))
    out += [brdf((0.45, 0.3, 0.15)),
            line("box", tx0 + 0.15, ty0 + 0.15, 0.25, tw - 0.3, td - 0.3, 0.04), ""]
    shapes += 6

    # The bunny and small spheres on the table top (z 0.88).
    top = th + 0.08
    out += ["# on the table: the bunny and small spheres", brdf((0.85, 0.85, 0.8), (0.1, 0.1, 0.1), 10),
            bunny_mesh_line(tx0 + 0.8, ty0 + 0.75, top)]
    colours = [(0.9, 0.1, 0.1), (0.1, 0.75, 0.15), (0.15, 0.25, 0.9), (0.9, 0.85, 0.1), (0.7, 0.2, 0.8)]
    for k, colour in enumerate(colours):
        r = 0.05 + 0.04 * rng.random()
        x = tx0 + 1.4 + 0.21 * k + 0.02 * rng.random()
        y = ty0 + 0.25 + 0.9 * rng.random()
        out += [brdf(colour, (0.5, 0.5, 0.5), 40), line("sphere", x, y, top + r, r)]
    out.append("")
    shapes += len(colours)  # the bunny's triangles are counted at the end

    # On the floor: a large sphere, the torus knot, a stack of two boxes, a few balls.
    out += ["# on the floor: a large sphere, the torus knot, two boxes, balls",
            brdf((0.2, 0.45, 0.7), (0.6, 0.6, 0.6), 60),
            line("sphere", 2.6, 1.9, 0.7, 0.7),
            brdf((0.95, 0.55, 0.1), (0.4, 0.4, 0.4), 30),
            knot_mesh_line(-2.2, 0.6, 0.0),
            brdf((0.3, 0.6, 0.55)),
            line("box", 2.6, -1.2, 0, 0.9, 0.9, 0.9),
            brdf((0.75, 0.3, 0.3)),
            line("box", 2.75, -1.05, 0.9, 0.6, 0.6, 0.6)]
    shapes += 3  # and the knot's triangles at the end
    for k in range(4):
        r = 0.1 + 0.1 * rng.random()
        x = -3.3 + 0.5 * k
        y = 1.5 + 0.8 * rng.random()
        out += [brdf(colours[k]), line("sphere", x, y, r, r)]
    shapes += 4
    out.append("")

    # A lamp hanging from the ceiling: a cord and a glowing sphere.
    out += ["# a lamp over the table: a cord and a glowing sphere",
            brdf((0.1, 0.1, 0.1)),
            line("cylinder", tx0 + tw / 2, ty0 + td / 2, 2.25, 0, 0, Z - 2.25, 0.015),
            line("light", 3, 3, 2.7),
            line("sphere", tx0 + tw / 2, ty0 + td / 2, 2.15, 0.12),
            ""]
    shapes += 2

    write_text(out_dir, "room_inside.scn", "\n".join(out))
    copy_mesh(out_dir, "bunny.ply")
    copy_mesh(out_dir, "torus_knot.obj")
    return shapes + 69451 + 11520


# --- 4. random_triangles -------------------------------------------------------------------

TRIANGLES = 1000000
CUBE = 1.0  # the cubes of scenes 4 and 5 span -1..1 on each axis: side 2


def random_triangles(out_dir):
    """1,000,000 triangles, edges about 1% of the cube's side, in a binary little-endian PLY.

    Each vertex carries its triangle's normal (float nx ny nz beside x y z): without normals
    Assimp makes smooth ones itself, and for 3,000,000 vertices that takes longer than the
    mesh loader's time limit for the file (5 s plus 1 s per 10 MB), so the scene would not
    load. With them the file is 85 MB and loads in about 4 s."""
    rng = random.Random(SEED_TRIANGLES)
    rand = rng.random
    side = 2 * CUBE
    edge = 0.01 * side
    radius = edge / math.sqrt(3)  # an equilateral triangle of side `edge` has this circumradius
    reach = 1.2 * radius          # the farthest a vertex lies from its triangle's centre
    span = side - 2 * reach
    lo = -CUBE + reach
    c120, s120 = -0.5, math.sqrt(3) / 2
    two_pi = 2 * math.pi
    header = ("ply\nformat binary_little_endian 1.0\n"
              "comment random_triangles.ply, written by make_scenes.py: {0} random triangles,\n"
              "comment edges about {1} (1% of the cube -1..1), three vertices each, none shared,\n"
              "comment each with its triangle's normal\n"
              "element vertex {2}\nproperty float x\nproperty float y\nproperty float z\n"
              "property float nx\nproperty float ny\nproperty float nz\n"
              "element face {0}\nproperty list uchar int vertex_indices\nend_header\n").format(
                  TRIANGLES, num(edge), 3 * TRIANGLES).encode("ascii")
    face = struct.Struct("<B3i").pack
    chunk = 100000

    def write(f):
        f.write(header)
        for start in range(0, TRIANGLES, chunk):
            values = []
            extend = values.extend
            for _ in range(min(chunk, TRIANGLES - start)):
                cx = lo + span * rand()
                cy = lo + span * rand()
                cz = lo + span * rand()
                # A random unit normal (nx, ny, nz) and two unit vectors e, g across it with
                # e x g = n (Duff et al., "Building an orthonormal basis, revisited").
                nz = 2 * rand() - 1
                phi = two_pi * rand()
                rxy = math.sqrt(max(0.0, 1 - nz * nz))
                nx = rxy * math.cos(phi)
                ny = rxy * math.sin(phi)
                sign = 1.0 if nz >= 0 else -1.0
                a = -1 / (sign + nz)
                b = nx * ny * a
                ex, ey, ez = 1 + sign * nx * nx * a, sign * b, -sign * nx
                gx, gy, gz = b, sign + ny * ny * a, -ny
                # Three vertices 120 degrees apart around the centre, each at 0.8..1.2 times
                # the circumradius: nearly equilateral, never degenerate, counter-clockwise
                # about n, which is each vertex's normal.
                theta = two_pi * rand()
                c0, s0 = math.cos(theta), math.sin(theta)
                c1, s1 = c0 * c120 - s0 * s120, s0 * c120 + c0 * s120
                c2, s2 = c1 * c120 - s1 * s120, s1 * c120 + c1 * s120
                r0 = radius * (0.8 + 0.4 * rand())
                r1 = radius * (0.8 + 0.4 * rand())
                r2 = radius * (0.8 + 0.4 * rand())
                u0, v0 = r0 * c0, r0 * s0
                u1, v1 = r1 * c1, r1 * s1
                u2, v2 = r2 * c2, r2 * s2
                extend((cx + u0 * ex + v0 * gx, cy + u0 * ey + v0 * gy, cz + u0 * ez + v0 * gz,
                        nx, ny, nz,
                        cx + u1 * ex + v1 * gx, cy + u1 * ey + v1 * gy, cz + u1 * ez + v1 * gz,
                        nx, ny, nz,
                        cx + u2 * ex + v2 * gx, cy + u2 * ey + v2 * gy, cz + u2 * ez + v2 * gz,
                        nx, ny, nz))
            floats = array.array("f", values)
            if sys.byteorder != "little":
                floats.byteswap()
            f.write(floats.tobytes())
        for start in range(0, TRIANGLES, chunk):
            f.write(b"".join(face(3, 3 * k, 3 * k + 1, 3 * k + 2)
                             for k in range(start, min(start + chunk, TRIANGLES))))

    write_file(out_dir, "random_triangles.ply", write)

    eye = (3.3, -4.6, 2.9)
    target = (0.0, 0.0, 0.0)
    ry = fitting_ry(eye, target, box_corners((-CUBE,) * 3, (CUBE,) * 3), 800 / 600, 1.08)
    text = "\n".join([
        "# Benchmark scene (fixed set, see README.md): 1,000,000 small random triangles in the",
        "# cube -1..1 (random_triangles.ply: edges about 0.02, 1% of the cube's side, each",
        "# triangle with three vertices of its own, carrying its normal), seen whole from outside",
        "# at 800x600. A soup with no surface to follow: boxes overlap everywhere, and a ray",
        "# through the middle meets about twenty triangles on its way. z is up.",
        "# Written by make_scenes.py; never edit it by hand.",
        "",
        line("screen", 800, 600),
        camera_line(eye, target, ry),
        "",
        brdf((0.75, 0.6, 0.35), (0.2, 0.2, 0.2), 20),
        line("mesh", "random_triangles.ply", 0, 0, 0, 1),
        "",
    ])
    write_text(out_dir, "random_triangles.scn", text)
    return TRIANGLES


# --- 5. spheres_10k ------------------------------------------------------------------------

SPHERES = 10000


def spheres_10k(out_dir):
    """10,000 spheres in the cube -1..1, radii 0.2% to 2% of its side (log-uniform)."""
    rng = random.Random(SEED_SPHERES)
    side = 2 * CUBE
    r_min, r_max = 0.002 * side, 0.02 * side
    colours = [(0.9, 0.25, 0.2), (0.2, 0.7, 0.3), (0.2, 0.4, 0.9), (0.95, 0.8, 0.2), (0.75, 0.75, 0.75)]
    groups = [[] for _ in colours]
    for _ in range(SPHERES):
        r = r_min * (r_max / r_min) ** rng.random()
        x, y, z = (-CUBE + r + (side - 2 * r) * rng.random() for _ in range(3))
        groups[min(int(len(colours) * rng.random()), len(colours) - 1)].append(
            "sphere {:.5f} {:.5f} {:.5f} {:.5f}".format(x, y, z, r))

    eye = (-3.6, -4.4, 2.4)
    target = (0.0, 0.0, 0.0)
    ry = fitting_ry(eye, target, box_corners((-CUBE,) * 3, (CUBE,) * 3), 800 / 600, 1.08)
    out = [
        "# Benchmark scene (fixed set, see README.md): 10,000 random spheres in the cube -1..1,",
        "# radii from 0.004 to 0.04 (0.2% to 2% of its side, log-uniform, so most are small),",
        "# seen whole from outside at 800x600: primitives of mixed sizes, overlapping freely,",
        "# where a ray passes close to many before it hits one or leaves. z is up.",
        "# Written by make_scenes.py; never edit it by hand.",
        "",
        line("screen", 800, 600),
        camera_line(eye, target, ry),
    ]
    for colour, spheres in zip(colours, groups):
        out += ["", brdf(colour, (0.3, 0.3, 0.3), 30)] + spheres
    out.append("")
    write_text(out_dir, "spheres_10k.scn", "\n".join(out))
    return SPHERES


def main(argv):
    if len(argv) != 2 or argv[1].startswith("-"):
        sys.stderr.write("usage: make_scenes.py OUT_DIR\n")
        return 2
    out_dir = Path(argv[1])
    out_dir.mkdir(parents=True, exist_ok=True)
    for make in (bunny_far, floor_grazing, room_inside, random_triangles, spheres_10k):
        shapes = make(out_dir)
        print("{}: {:,} shapes".format(make.__name__ + ".scn", shapes))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
