#!/usr/bin/env python3
"""The synthetic 3DGS scene of the splat GUI tests, and how to read a capture of it.

As a program: splat_wall.py DIR writes DIR/wall.ply (a binary 3DGS PLY: a wall of 546 opaque
Gaussians facing a camera on the world's +z; red on the file's -x half, blue on its +x half, a gap
between) and DIR/wall.ply's document DIR/wall.json (up axis z, scale 2; two keys 4 units in front of
the wall, looking at it, fov 50).
As a module: fractions() of red, blue and other pixels in part of a capture."""
import json
import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_rgb import load  # noqa: E402

C0 = 0.28209479177387814  # the SH degree-0 basis constant: colour = 0.5 + C0 * f_dc


def write(work):
    rows = []
    # File plane y = 0 (with up axis z it is the world's x-y plane, facing a camera on the world's
    # +z): x in [-0.5, 0.5], z in [-0.4, 0.4], 0.04 apart; sigma 0.03 file units (0.06 in the world).
    for i in range(26):
        for k in range(21):
            x, z = -0.5 + i * 0.04, -0.4 + k * 0.04
            if abs(x) < 0.02:
                continue  # a gap between the halves
            rgb = (0.9, 0.1, 0.1) if x < 0 else (0.1, 0.2, 0.9)
            dc = [(c - 0.5) / C0 for c in rgb]
            rows.append(struct.pack("<14f", x, 0.0, z, *dc, 6.0, math.log(0.03), math.log(0.03), math.log(0.03),
                                    1.0, 0.0, 0.0, 0.0))
    props = ["x", "y", "z", "f_dc_0", "f_dc_1", "f_dc_2", "opacity", "scale_0", "scale_1", "scale_2",
             "rot_0", "rot_1", "rot_2", "rot_3"]
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\n" % len(rows) +
            "".join("property float %s\n" % p for p in props) + "end_header\n")
    with open(os.path.join(work, "wall.ply"), "wb") as f:
        f.write(head.encode() + b"".join(rows))

    def key(x):
        return {"position": [x, 0.0, 4.0], "lookAt": [x, 0.0, 0.0], "velocity": 0.1, "tangentLength": 0.03,
                "fov": 50, "roll": 0}
    doc = {"version": 1, "scene": {"file": "wall.ply", "upAxis": "z", "scale": 2.0}, "keyframes": [key(0.0), key(0.1)]}
    with open(os.path.join(work, "wall.json"), "w") as f:
        json.dump(doc, f, indent=1)


def classify(p):
    r, g, b = p[0], p[1], p[2]
    if r > 150 and g < 90 and b < 90:
        return "red"
    if b > 150 and r < 90 and g < 110:
        return "blue"
    return "other"


def fractions(path, x0, y0, w, h, fx0, fx1, fy0, fy1):
    """Fractions of "red", "blue" and "other" pixels in the part [fx0, fx1] x [fy0, fy1] (fractions
    of w and h) of the rectangle x0, y0, w, h of the capture at `path`."""
    width, height, bpp, rows = load(path)
    got = {"red": 0, "blue": 0, "other": 0}
    for y in range(int(y0 + fy0 * h), int(y0 + fy1 * h)):
        for x in range(int(x0 + fx0 * w), int(x0 + fx1 * w)):
            got[classify(rows[y][x * bpp:x * bpp + 3])] += 1
    total = sum(got.values())
    return {k: v / total for k, v in got.items()}


if __name__ == "__main__":
    write(sys.argv[1])
