#!/usr/bin/env python3
"""Print the centres of the blobs of one exact colour in an editor screen capture (PNG), one
"x y" line per blob, left to right; pixels within GAP pixels (8-neighbourhood grown by GAP) join
one blob. Only pixels inside the rectangle X0 Y0 X1 Y1 (window pixels) count. Exits non-zero
when there is none.
  find_colour.py CAPTURE.png R G B X0 Y0 X1 Y1 [GAP]"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_rgb import load  # noqa: E402


def main():
    path = sys.argv[1]
    colour = tuple(int(v) for v in sys.argv[2:5])
    x0, y0, x1, y1 = (int(v) for v in sys.argv[5:9])
    gap = int(sys.argv[9]) if len(sys.argv) > 9 else 3
    width, height, bpp, rows = load(path)
    hit = set()
    for y in range(max(0, y0), min(height, y1)):
        row = rows[y]
        for x in range(max(0, x0), min(width, x1)):
            if tuple(row[x * bpp:x * bpp + 3]) == colour:
                hit.add((x, y))
    blobs = []
    while hit:
        stack, blob = [hit.pop()], []
        while stack:
            x, y = stack.pop()
            blob.append((x, y))
            for j in range(-gap, gap + 1):
                for i in range(-gap, gap + 1):
                    p = (x + i, y + j)
                    if p in hit:
                        hit.remove(p)
                        stack.append(p)
        blobs.append(blob)
    if not blobs:
        sys.exit(f"find_colour: no pixel of colour {colour} in {x0},{y0}-{x1},{y1}")
    centres = sorted((sum(p[0] for p in b) / len(b), sum(p[1] for p in b) / len(b)) for b in blobs)
    for cx, cy in centres:
        print(round(cx), round(cy))


if __name__ == "__main__":
    main()
