#!/usr/bin/env bash
# Issue 21 in the real binary under Xvfb: a document names a synthetic 3DGS PLY (written here; up
# axis z, scale 2), drawn by --screenshot as splats (the default) and with --splats-as-points, and
# by `render --scene` as splats. The splats are a wall of opaque Gaussians facing the camera, red
# on the file's -x half and blue on its +x half: as splats the wall covers the middle of the view
# in those colours (red left, blue right); as points it is dots over the sky; two renders of the
# same frames are byte-identical (exact order).
#   splat_view_test.sh EDITOR WORKDIR
set -euo pipefail
editor=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
export XDG_CONFIG_HOME=$work/config
python3 "$here/splat_wall.py" "$work"

shot() {  # shot OUT.png [extra options]: the path camera's view at t = 0; prints the viewport rectangle
    local out=$1; shift
    timeout 120 "$here/../support/with_xvfb.sh" "$editor" --screenshot "$out" --frames 3 --look-through --time 0 "$@" \
        "$work/wall.json" | grep '^viewport'
}
splats_rect=$(shot "$work/splats.png")
points_rect=$(shot "$work/points.png" --splats-as-points)
test "$splats_rect" = "$points_rect"
timeout 120 "$here/../support/with_xvfb.sh" "$editor" render "$work/wall.json" --fps 4 --size 320x240 --frames 0:2 \
    --scene "$work/wall.ply" -o "$work/render1" >/dev/null
timeout 120 "$here/../support/with_xvfb.sh" "$editor" render "$work/wall.json" --fps 4 --size 320x240 --frames 0:2 \
    --scene "$work/wall.ply" -o "$work/render2" >/dev/null
cmp "$work/render1/frame_000000.png" "$work/render2/frame_000000.png"
cmp "$work/render1/frame_000001.png" "$work/render2/frame_000001.png"

PYTHONPATH=$here python3 - "$work" $splats_rect <<'PY'
import sys
from splat_wall import fractions as counts
work = sys.argv[1]
vx, vy, vw, vh = (float(v) for v in sys.argv[3:7])

failed = []
def check(what, cond):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond: failed.append(what)

# The wall spans world x in [-1, 1], y in [-0.8, 0.8] at distance 4 with a 50 degree vertical field
# of view: +-0.21 of the view's height around the centre, +-0.11 of its width in the editor's wide
# viewport (aspect 2.3), +-0.2 in the 4:3 render. Sample well inside each half.
for name in ("splats", "points"):
    left = counts(f"{work}/{name}.png", vx, vy, vw, vh, 0.5 - 0.09, 0.5 - 0.02, 0.4, 0.6)
    right = counts(f"{work}/{name}.png", vx, vy, vw, vh, 0.5 + 0.02, 0.5 + 0.09, 0.4, 0.6)
    outside = counts(f"{work}/{name}.png", vx, vy, vw, vh, 0.05, 0.2, 0.05, 0.2)
    print(name, "left", left, "right", right, "corner", outside)
    if name == "splats":
        check("splats: the left half of the wall is red", left["red"] > 0.9)
        check("splats: the right half of the wall is blue", right["blue"] > 0.9)
    else:
        check("points: dots of the wall's colours on the left and right", left["red"] > 0.01 and right["blue"] > 0.01)
        check("points: mostly sky between the dots", left["red"] < 0.5 and right["blue"] < 0.5)
    check(name + ": no wall colour in the view's corner", outside["red"] == 0 and outside["blue"] == 0)
for f in ("frame_000000", "frame_000001"):
    left = counts(f"{work}/render1/{f}.png", 0, 0, 320, 240, 0.34, 0.46, 0.4, 0.6)
    right = counts(f"{work}/render1/{f}.png", 0, 0, 320, 240, 0.54, 0.66, 0.4, 0.6)
    print(f, "left", left, "right", right)
    check(f"render {f}: red left, blue right (drawn as splats)", left["red"] > 0.9 and right["blue"] > 0.9)
sys.exit(1 if failed else 0)
PY
