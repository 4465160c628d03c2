#!/usr/bin/env python3
"""Print the window pixel centres of the two tangent handles in an editor screen capture (PNG, RGB or
RGBA, 8 bit, no interlace): "x1 y1 x2 y2", the first being the handle nearer the lower right.

The handles are discs of radius 6 in kTangentColour (path_renderer.h: 0.2, 1.0, 0.45 -> 51, 255,
115); the tangent line between them has the same colour but is 2 px wide, so only pixels whose 5x5
neighbourhood is all that colour (disc interiors) are kept, then grouped into connected blobs."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_rgb import load  # noqa: E402

COLOUR = (51, 255, 115)


def main():
    width, height, bpp, rows = load(sys.argv[1])
    hit = [[tuple(rows[y][x * bpp:x * bpp + 3]) == COLOUR for x in range(width)] for y in range(height)]
    inner = set()
    for y in range(2, height - 2):
        for x in range(2, width - 2):
            if hit[y][x] and all(hit[y + j][x + i] for j in range(-2, 3) for i in range(-2, 3)):
                inner.add((x, y))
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
    blobs.sort(key=len, reverse=True)
    if len(blobs) < 2:
        sys.exit(f"find_handles: found {len(blobs)} handle(s), expected 2")
    centres = [(sum(p[0] for p in b) / len(b), sum(p[1] for p in b) / len(b)) for b in blobs[:2]]
    centres.sort(key=lambda c: c[0] + c[1], reverse=True)
    print(" ".join(str(round(v)) for c in centres for v in c))


if __name__ == "__main__":  # also imported for load() (mouse_test.sh dock)
    main()
