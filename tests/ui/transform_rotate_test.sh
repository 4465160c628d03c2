#!/usr/bin/env bash
# Edit > Transform selection... rotating every key by a typed angle, driven by the keyboard and
# mouse under Xvfb (xdotool): Ctrl+A, Edit > Transform selection..., click the angle field, type
# 90, Tab, Apply, Close, Ctrl+S. The saved keys must be the original ones rotated by 90 degrees
# about +Y (the default axis, right-hand rule) about the selection's centre (the mean of the keys'
# positions), look-at points with them, every other field unchanged.
#   transform_rotate_test.sh EDITOR SCENE
set -euo pipefail
editor=$1 scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
cp "$scene" "$work/original.json"
export XDG_CONFIG_HOME="$work/config"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3
GUI_TEST_NAME=transform_rotate_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
gui_start "$editor" "$work/scene.json"
xdotool mousemove --window "$wid" 469 278; sleep 0.5; xdotool key ctrl+a; sleep 0.5
# Edit > Transform selection... (y 347, see orbit_test.sh); the modal is centred: its angle field
# at 510,354, Apply at 413,458 and Close at 464,458 in the default 1280x720 layout.
xdotool mousemove --window "$wid" 45 10; sleep 0.5; xdotool click 1; sleep 0.8
xdotool mousemove --window "$wid" 80 347; sleep 0.5; xdotool click 1; sleep 1
xdotool mousemove --window "$wid" 510 354; sleep 0.5; xdotool click 1; sleep 0.5
xdotool key ctrl+a; sleep 0.2; xdotool type --delay 80 "90"; sleep 0.3; xdotool key Tab; sleep 0.5
xdotool mousemove --window "$wid" 413 458; sleep 0.5; xdotool click 1; sleep 0.8
xdotool mousemove --window "$wid" 464 458; sleep 0.5; xdotool click 1; sleep 0.8
log "rotated by 90 degrees"
gui_save "$work/scene.json"
gui_quit
DRIVE
chmod +x "$work/drive.sh"
here=$(cd "$(dirname "$0")" && pwd)
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here"

python3 - "$work/original.json" "$work/scene.json" <<'PY'
import json, math, sys
a = json.load(open(sys.argv[1]))["keyframes"]
b = json.load(open(sys.argv[2]))["keyframes"]
def fail(msg):
    print("transform_rotate_test: FAIL:", msg); sys.exit(1)
if len(a) != len(b): fail(f"{len(b)} keys saved, {len(a)} before")
c = [sum(k["position"][i] for k in a) / len(a) for i in range(3)]
def rotated(p):  # 90 degrees about +Y through c: x' = z, z' = -x (relative to c)
    x, y, z = (p[i] - c[i] for i in range(3))
    return [c[0] + z, c[1] + y, c[2] - x]
worst = 0.0
for i, (k0, k1) in enumerate(zip(a, b)):
    for field in ("position", "lookAt"):
        worst = max(worst, math.dist(rotated(k0[field]), k1[field]))
    for field in set(k0) | set(k1):
        if field not in ("position", "lookAt") and k0.get(field) != k1.get(field):
            fail(f"key {i}'s {field} changed: {k0.get(field)} -> {k1.get(field)}")
moved = max(math.dist(k0["position"], k1["position"]) for k0, k1 in zip(a, b))
print(f"transform_rotate_test: {len(b)} keys, about the centre {c}: off the expected rotation by {worst:.3g} (keys moved up to {moved:.3g})")
if moved < 1.0: fail("the keys did not move")
if worst > 1e-6: fail(f"the keys are {worst} off the rotation about the selection's centre")
print("transform_rotate_test: ok")
PY
