#!/usr/bin/env python3
"""Prints the pixel of the report's "one ray's walk", X,Y from the top left: the rightmost pixel of
the scene's first mesh in the row two fifths down the image, where the bunny's back meets the
background in the close-up. Reads the id.pfm and render.json of a --write run (the mesh must be
the scene's first shape command, so that its triangles are the shapes 0 to triangles - 1).

Usage: edge_pixel.py DIR. Standard library only.
"""
import json
import pathlib
import struct
import sys


def read_pfm(path):
    """A PFM's width, height, channels and floats (bottom row first)."""
    data = path.read_bytes()
    header, rest = data.split(b"\n", 3)[:3], data.split(b"\n", 3)[3]
    channels = 3 if header[0].strip() == b"PF" else 1
    width, height = (int(v) for v in header[1].split())
    order = "<" if float(header[2]) < 0 else ">"
    return width, height, channels, struct.unpack(order + "f" * (width * height * channels), rest[:width * height * channels * 4])


def main():
    folder = pathlib.Path(sys.argv[1])
    width, height, _, ids = read_pfm(folder / "id.pfm")
    triangles = json.loads((folder / "render.json").read_text())["triangles"]
    y = height * 2 // 5
    row = height - 1 - y
    mesh = [x for x in range(width) if 0 <= ids[row * width + x] < triangles]
    if not mesh:
        sys.exit("edge_pixel.py: no pixel of the mesh in row %d of %s" % (y, folder / "id.pfm"))
    print("%d,%d" % (mesh[-1], y))


if __name__ == "__main__":
    main()
