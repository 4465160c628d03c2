#!/usr/bin/env bash
# New orbit's "Pick in scene" driven by a real click under Xvfb (xdotool): Ctrl+U stores the free
# camera's eye and view direction in the current key (Ctrl+S: saved as view.json), then Edit >
# New orbit..., the "Pick in scene" button, one left click on the ground in the 3D view, Enter,
# Ctrl+S. The saved orbit's centre (every key's look-at point) must be where the ray from the eye
# through the clicked pixel meets the ground (y = 0 in the test scene), computed here from the
# eye, the view direction, the 60 degree fov and the 3D view's rectangle (printed by a
# `--screenshot --look-through` run of the same layout), and not the default centre (the point
# under the view centre). Then Edit > Look at one point..., Pick in scene, a click elsewhere, Esc:
# Esc cancels the pick and leaves the window open (a second Esc closes it); the file is unchanged.
#   orbit_pick_test.sh EDITOR SCENE [SHOTS]
set -euo pipefail
editor=$1 scene=$2 shots=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
export XDG_CONFIG_HOME="$work/config"
here=$(cd "$(dirname "$0")" && pwd)

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3
GUI_TEST_NAME=orbit_pick_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
capture() { gui_capture "$1" 0; }
save() { gui_save "$work/scene.json"; }
# The 3D view's rectangle in the default layout (same window size, 1280x720).
"$editor" --screenshot "$work/layout.png" --frames 3 --look-through "$work/scene.json" | grep '^viewport ' > "$work/viewport.txt"
log "$(cat "$work/viewport.txt")"
read -r _ vx vy vw vh < "$work/viewport.txt"
# The pixels to click: near the 3D view's bottom, on the ground, left of the dialogs (in the
# window's middle) and right of them (the demo's start view, 938x314 at 0,73 in this layout).
px=$(python3 -c "print(round($vx + 0.32 * $vw))") py=$(python3 -c "print(round($vy + 0.94 * $vh))")
qx=$(python3 -c "print(round($vx + 0.96 * $vw))") qy=$py
echo "$px $py $qx $qy" > "$work/pixel.txt"
gui_start "$editor" "$work/scene.json"
xdotool mousemove --window "$wid" 1270 712; sleep 0.3
xdotool key ctrl+u; sleep 0.5
save
cp "$work/scene.json" "$work/view.json"
log "Ctrl+U, saved the view"
# Edit > New orbit... (see orbit_test.sh for the menu's layout).
xdotool mousemove --window "$wid" 45 10; sleep 0.5; xdotool click 1; sleep 0.8
xdotool mousemove --window "$wid" 80 372; sleep 0.5; xdotool click 1; sleep 1
capture "$work/dialog.png"
# "Pick in scene": right of "Use the point under the view centre" on the row under the centre
# (the window is centred in the 1280x720 window: 430..850 x 203..515).
xdotool mousemove --window "$wid" 730 269; sleep 0.5; xdotool click 1; sleep 0.8
capture "$work/waiting.png"
xdotool mousemove --window "$wid" "$px" "$py"; sleep 0.5; xdotool click 1; sleep 0.8
capture "$work/picked.png"
log "picked at $px,$py"
xdotool key Return; sleep 1
save
cp "$work/scene.json" "$work/orbit.json"
log "Enter, saved the orbit"
# Edit > Look at one point..., Pick in scene, Esc: the pick is cancelled and the window stays
# open; a click in the 3D view (at another ground pixel) then picks nothing, and Apply sets the
# default point (under the view centre) as typed. Ctrl+S.
xdotool mousemove --window "$wid" 45 10; sleep 0.5; xdotool click 1; sleep 0.8
xdotool mousemove --window "$wid" 80 392; sleep 0.5; xdotool click 1; sleep 1
capture "$work/lookat.png"
# its "Pick in scene" (the window: 450..830 x 294..420), later "Apply (Enter)"
xdotool mousemove --window "$wid" 750 360; sleep 0.5; xdotool click 1; sleep 0.8
capture "$work/lookat_waiting.png"
xdotool key Escape; sleep 0.8
capture "$work/cancelled.png"
xdotool mousemove --window "$wid" "$qx" "$qy"; sleep 0.5; xdotool click 1; sleep 0.8
xdotool mousemove --window "$wid" 504 406; sleep 0.5; xdotool click 1; sleep 0.8
save
log "Look at one point: Pick, Esc, a click in the view, Apply, saved"
gui_quit
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here"
if [ -n "$shots" ]; then
  for f in dialog waiting picked lookat lookat_waiting cancelled; do cp "$work/$f.png" "$shots/orbit_pick_$f.png" 2>/dev/null || true; done
fi

python3 - "$work" <<'PY'
import json, math, os, sys
work = sys.argv[1]
def fail(msg):
    print("orbit_pick_test: FAIL:", msg); sys.exit(1)
_, vx, vy, vw, vh = open(os.path.join(work, "viewport.txt")).read().split()
vx, vy, vw, vh = (float(v) for v in (vx, vy, vw, vh))
px, py, qx, qy = (float(v) for v in open(os.path.join(work, "pixel.txt")).read().split())
view = json.load(open(os.path.join(work, "view.json")))
orbit = json.load(open(os.path.join(work, "orbit.json")))
final = json.load(open(os.path.join(work, "scene.json")))
current = view["keyframes"][0]  # Ctrl+U updated the current key, the first on opening
eye = current["position"]
d = [b - a for a, b in zip(eye, current["lookAt"])]
n = math.sqrt(sum(c * c for c in d)); f = [c / n for c in d]
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def unit(a): l = math.sqrt(sum(c * c for c in a)); return [c / l for c in a]
right = unit(cross(f, [0, 1, 0])); up = cross(right, f)
def ground_under(px, py):
    x = (px - vx) / vw * 2 - 1; y = 1 - (py - vy) / vh * 2
    t = math.tan(math.radians(60) / 2); aspect = vw / vh
    ray = unit([f[i] + right[i] * x * t * aspect + up[i] * y * t for i in range(3)])
    if ray[1] >= 0: fail(f"the ray of pixel {px},{py} ({ray}) does not go down to the ground")
    s = -eye[1] / ray[1]
    return [eye[i] + s * ray[i] for i in range(3)], s
expected, s = ground_under(px, py)
keys = orbit["keyframes"]
if len(keys) != 8: fail(f"{len(keys)} keys in the orbit, not 8")
centre = keys[0]["lookAt"]
for i, k in enumerate(keys):
    if max(abs(a - b) for a, b in zip(k["lookAt"], centre)) > 1e-9: fail(f"key {i} looks at {k['lookAt']}, not {centre}")
err = math.dist(centre, expected)
print(f"orbit_pick_test: clicked {px:.0f},{py:.0f}: centre {centre}, the ground under the pixel {expected} (off by {err:.3g}, {s:.1f} units away)")
if abs(centre[1]) > 1e-9: fail(f"the centre is not on the ground: y = {centre[1]}")
if err > 1e-4 * s: fail(f"the centre is {err} from the ground point under the clicked pixel")
# Not the default (the point under the view centre, along f from the eye).
along = sum((c - e) * fi for c, e, fi in zip(centre, eye, f))
off_axis = math.dist(centre, [eye[i] + along * f[i] for i in range(3)])
if off_axis < 0.05 * s: fail(f"the centre is on the view axis (the default, not the click): {off_axis}")
# Look at one point: Esc cancelled the pick (the click at qx,qy picked nothing) and kept the
# window (Apply set the default point, on the view axis, to the selection: the current key).
other, _ = ground_under(qx, qy)
changed = [i for i, (a, b) in enumerate(zip(orbit["keyframes"], final["keyframes"])) if a != b]
if not changed: fail("Apply in Look at one point changed nothing: Esc closed the window?")
for i in changed:
    p = final["keyframes"][i]["lookAt"]
    if math.dist(p, other) < 1e-3 * s: fail(f"key {i} looks at the ground under the click after Esc: the pick was not cancelled")
    a = sum((c - e) * fi for c, e, fi in zip(p, eye, f))
    if math.dist(p, [eye[j] + a * f[j] for j in range(3)]) > 1e-6 * max(1.0, a):
        fail(f"key {i} looks at {p}, not the default point under the view centre")
print(f"orbit_pick_test: Esc cancelled the pick; Apply set key(s) {changed} to the point under the view centre")
print("orbit_pick_test: ok")
PY
