#!/usr/bin/env python3
"""Writes torus_knot.obj: a round tube along a (2, 3) torus knot (a trefoil).

The test scene needs one mesh large enough (over 10,000 triangles) for the KdBVH to
matter, and smooth enough that the normal image shows interpolated vertex normals.

    python3 make_torus_knot.py [OUTPUT]      (default: torus_knot.obj beside this script)

Standard library only. The knot lies around the z axis, centred on the origin, within a
radius of about 1.07 and a height of +-0.42; the scene scales and places it.
"""

import math
import os
import sys

P, Q = 2, 3                # turns around the z axis, turns around the torus's core circle
CORE_RADIUS = 0.65         # radius of the torus core circle the knot winds about
WIND_RADIUS = 0.30         # how far the knot strays from that core circle
TUBE_RADIUS = 0.12         # radius of the tube; small enough that the tube misses itself
SEGMENTS_ALONG = 360       # rings along the knot
SEGMENTS_AROUND = 16       # vertices around each ring
# Triangles: 2 * SEGMENTS_ALONG * SEGMENTS_AROUND = 11,520.


def knot_point(phi):
    """The centre line of the tube at parameter phi in [0, 2 pi)."""
    radius = CORE_RADIUS + WIND_RADIUS * math.cos(Q * phi)
    return (radius * math.cos(P * phi),
            radius * math.sin(P * phi),
            WIND_RADIUS * math.sin(Q * phi))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def normalized(a):
    length = math.sqrt(dot(a, a))
    return tuple(x / length for x in a)


def ring_frame(phi):
    """Tangent, normal and binormal of the centre line (the Frenet frame).

    The trefoil's curvature never vanishes, so the Frenet frame is defined everywhere
    and, being a function of the curve alone, closes up at phi = 2 pi without a twist.
    Derivatives are central differences, accurate to about h^2 = 1e-8.
    """
    h = 1e-4
    before, here, after = knot_point(phi - h), knot_point(phi), knot_point(phi + h)
    velocity = sub(after, before)
    acceleration = tuple(a - 2 * c + b for a, c, b in zip(after, here, before))
    tangent = normalized(velocity)
    normal = normalized(sub(acceleration, tuple(dot(acceleration, tangent) * t for t in tangent)))
    binormal = cross(tangent, normal)
    return here, normal, binormal


def build_tube():
    """Vertices and unit normals ring by ring, and triangles as 0-based index triples."""
    positions, normals = [], []
    for i in range(SEGMENTS_ALONG):
        centre, normal, binormal = ring_frame(2 * math.pi * i / SEGMENTS_ALONG)
        for j in range(SEGMENTS_AROUND):
            theta = 2 * math.pi * j / SEGMENTS_AROUND
            # The outward direction of the tube at this vertex is also its normal.
            out = tuple(math.cos(theta) * n + math.sin(theta) * b for n, b in zip(normal, binormal))
            positions.append(tuple(c + TUBE_RADIUS * o for c, o in zip(centre, out)))
            normals.append(out)

    triangles = []
    for i in range(SEGMENTS_ALONG):
        next_i = (i + 1) % SEGMENTS_ALONG  # the last ring joins the first: the knot is closed
        for j in range(SEGMENTS_AROUND):
            next_j = (j + 1) % SEGMENTS_AROUND
            a, b = i * SEGMENTS_AROUND + j, i * SEGMENTS_AROUND + next_j
            c, d = next_i * SEGMENTS_AROUND + next_j, next_i * SEGMENTS_AROUND + j
            # Counter-clockwise seen from outside (the tangent x normal x binormal frame is
            # right-handed), so face normals agree with the vertex normals.
            triangles.append((a, b, c))
            triangles.append((a, c, d))
    return positions, normals, triangles


def number(x):
    """About 5 significant digits: plenty for a 400 x 300 image, and keeps the file small."""
    text = f"{x:.5g}"
    return "0" if text == "-0" else text


def write_obj(path, positions, normals, triangles):
    with open(path, "w", encoding="ascii", newline="\n") as out:
        out.write("# (2,3) torus knot tube, written by make_torus_knot.py\n")
        out.write(f"# {len(positions)} vertices, {len(triangles)} triangles; "
                  f"vertex k uses normal k\n")
        for p in positions:
            out.write("v " + " ".join(number(x) for x in p) + "\n")
        for n in normals:
            out.write("vn " + " ".join(number(x) for x in n) + "\n")
        for tri in triangles:
            out.write("f " + " ".join(f"{k + 1}//{k + 1}" for k in tri) + "\n")  # OBJ counts from 1


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "torus_knot.obj")
    positions, normals, triangles = build_tube()
    write_obj(path, positions, normals, triangles)
    print(f"wrote {path}: {len(positions)} vertices, {len(triangles)} triangles")


if __name__ == "__main__":
    main()
