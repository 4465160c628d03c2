#!/usr/bin/env python3
"""Print a grab point on the gizmo's X translate arrow in an editor screen capture (PNG) and the
arrow's screen direction (unit, from the gizmo's centre outwards): "x y dx dy".

ImGuizmo draws the X axis in Colors[DIRECTION_X] (0.666, 0, 0 -> 170, 0, 0), a 3 px line ending
in a filled arrow head; the arrow's pixels are those within 12 of that colour. The grab point is
the pixel of the arrow at 60 % of the way from its inner end to its tip (on the shaft)."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_rgb import load  # noqa: E402

COLOUR = (170, 0, 0)


def main():
    width, height, bpp, rows = load(sys.argv[1])
    pts = [(x, y) for y in range(height) for x in range(width)
           if all(abs(a - b) <= 12 for a, b in zip(rows[y][x * bpp:x * bpp + 3], COLOUR))]
    if len(pts) < 20:
        sys.exit(f"find_gizmo_axis: {len(pts)} pixels of the X arrow's colour, expected a line")
    cx = sum(p[0] for p in pts) / len(pts)
    cy = sum(p[1] for p in pts) / len(pts)
    # Principal direction of the pixels (the shaft).
    sxx = sum((p[0] - cx) ** 2 for p in pts)
    syy = sum((p[1] - cy) ** 2 for p in pts)
    sxy = sum((p[0] - cx) * (p[1] - cy) for p in pts)
    angle = 0.5 * math.atan2(2 * sxy, sxx - syy)
    dx, dy = math.cos(angle), math.sin(angle)
    along = [(p[0] - cx) * dx + (p[1] - cy) * dy for p in pts]
    lo, hi = min(along), max(along)
    # The tip (the arrow head, more pixels) is the heavier end: orient the direction towards it.
    heavy = sum(1 for a in along if a > (lo + hi) / 2) >= sum(1 for a in along if a < (lo + hi) / 2)
    if not heavy:
        dx, dy, lo, hi = -dx, -dy, -hi, -lo
    t = lo + 0.6 * (hi - lo)
    best = min(pts, key=lambda p: abs((p[0] - cx) * dx + (p[1] - cy) * dy - t) +
               abs(-(p[0] - cx) * dy + (p[1] - cy) * dx))
    print(best[0], best[1], f"{dx:.4f}", f"{dy:.4f}")


if __name__ == "__main__":
    main()
