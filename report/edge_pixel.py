#!/usr/bin/env python3
"""Prints the pixel the report's walk section follows, as X,Y for raycast --inspect: the last pixel
of a mesh along the row two fifths of the way down the image, where its ray grazes the silhouette.

Usage: edge_pixel.py ID_PFM TRIANGLES

ID_PFM is the id.pfm of a render of a scene whose first line of shapes is the mesh (its triangles
are then scene indices 0 to TRIANGLES - 1, raycast's numbering). The row is counted from the top,
as --inspect counts it; rows that hold no triangle are passed over, downwards and then upwards.
Exits 1, naming the file, when the image holds no triangle at all. Standard library only.
"""
import struct
import sys


def read_pfm(path):
    """The image's width, height and floats, rows from the top (a PFM stores them from the bottom)."""
    data = open(path, "rb").read()
    fields, start = [], 0
    while len(fields) < 4:  # the magic, the width, the height and the scale, split by white space
        while data[start:start + 1].isspace():
            start += 1
        end = start
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[start:end].decode("ascii"))
        start = end
    start += 1  # the one white-space byte after the scale
    magic, width, height, scale = fields[0], int(fields[1]), int(fields[2]), float(fields[3])
    if magic != "Pf":
        sys.exit("edge_pixel.py: %s: expected a one-channel PFM (Pf), found '%s'" % (path, magic))
    order = "<" if scale < 0 else ">"
    floats = struct.unpack(order + "%df" % (width * height), data[start:start + 4 * width * height])
    rows = [floats[(height - 1 - y) * width:(height - y) * width] for y in range(height)]
    return width, height, rows


def main():
    path, triangles = sys.argv[1], int(sys.argv[2])
    width, height, rows = read_pfm(path)
    first = (2 * height) // 5
    for y in list(range(first, height)) + list(range(first - 1, -1, -1)):
        on_mesh = [x for x in range(width) if 0 <= rows[y][x] < triangles]
        if on_mesh:
            print("%d,%d" % (on_mesh[-1], y))
            return
    sys.exit("edge_pixel.py: %s: no pixel of the image shows one of the mesh's %d triangles" % (path, triangles))


if __name__ == "__main__":
    main()
