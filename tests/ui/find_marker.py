#!/usr/bin/env python3
"""Print "x y", the window pixel centre of the current key's point on the velocity curve, found in
an editor screen capture (PNG): a disc of radius 6 in kCurrentMarkerRgb (velocity_curves_panel.h:
255, 196, 0). Only pixels whose 5x5 neighbourhood is all that colour (the disc's interior, not its
anti-aliased rim) count; they must form exactly one connected blob, else it exits non-zero.
  find_marker.py CAPTURE.png"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_rgb import load  # noqa: E402

COLOUR = (255, 196, 0)


def main():
    width, height, bpp, rows = load(sys.argv[1])
    hit = set()
    for y in range(height):
        row = rows[y]
        for x in range(width):
            if row[x * bpp] == COLOUR[0] and tuple(row[x * bpp:x * bpp + 3]) == COLOUR:
                hit.add((x, y))
    inner = {(x, y) for (x, y) in hit if all((x + i, y + j) in hit for j in range(-2, 3) for i in range(-2, 3))}
    blobs = []
    while inner:
        stack, blob = [inner.pop()], []
        while stack:
            x, y = stack.pop()
            blob.append((x, y))
            for p in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if p in inner:
                    inner.remove(p)
                    stack.append(p)
        blobs.append(blob)
    if len(blobs) != 1:
        sys.exit(f"find_marker: found {len(blobs)} blobs of the current key's colour {COLOUR}, expected 1")
    blob = blobs[0]
    print(round(sum(p[0] for p in blob) / len(blob)), round(sum(p[1] for p in blob) / len(blob)))


main()
