#!/usr/bin/env bash
# The viewport's gizmo driven by the mouse under Xvfb (xdotool, no window manager): Ctrl+A selects
# every key, the gizmo's X translate arrow is found in a screen capture by its colour
# (find_gizmo_axis.py), dragged 80 px along itself (mousedown, mousemove in steps, mouseup), then
# Ctrl+S. The saved file must have every selected key (all of them) moved by the same offset, along
# x only, with its look-at point moved with it, and the offset must not be zero.
#   gizmo_test.sh EDITOR SCENE [KEEP_DIR]   (KEEP_DIR: keep the screen captures there)
set -euo pipefail
editor=$1 scene=$2 keep=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
cp "$scene" "$work/original.json"
export XDG_CONFIG_HOME="$work/config"
here=$(cd "$(dirname "$0")" && pwd)

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3
GUI_TEST_NAME=gizmo_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
capture() { gui_capture "$1" 0; }
gui_start "$editor" "$work/scene.json"
xdotool mousemove --window "$wid" 469 278; sleep 0.5   # over the 3D view: it has the keyboard
xdotool key ctrl+a; sleep 1
xdotool mousemove --window "$wid" 1270 712; sleep 1    # away: no hover highlight on the gizmo
capture "$work/gizmo.png"
read -r gx gy dx dy < <(python3 "$here/find_gizmo_axis.py" "$work/gizmo.png")
log "X arrow at $gx,$gy, direction $dx,$dy"
xdotool mousemove --window "$wid" "$gx" "$gy"; sleep 0.7
capture "$work/hover.png"
xdotool mousedown 1; sleep 0.5
for i in 1 2 3 4 5 6 7 8; do
  read -r mx my < <(python3 -c "print(round($gx + 10 * $i * $dx), round($gy + 10 * $i * $dy))")
  xdotool mousemove --window "$wid" "$mx" "$my"; sleep 0.2
done
sleep 0.5
capture "$work/dragging.png"
xdotool mouseup 1; sleep 0.7
log "dragged the arrow 80 px"
gui_save "$work/scene.json"
gui_quit
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here"
if [ -n "$keep" ]; then mkdir -p "$keep"; cp "$work"/*.png "$work/scene.json" "$keep"/; fi
python3 - "$work" <<'CHECK'
import json, sys
work = sys.argv[1]
a = json.load(open(f"{work}/original.json"))["keyframes"]
b = json.load(open(f"{work}/scene.json"))["keyframes"]
assert len(a) == len(b), f"{len(a)} keys before, {len(b)} after"
offset = [q - p for p, q in zip(a[0]["position"], b[0]["position"])]
print(f"gizmo_test: key 1 moved by {offset}")
assert abs(offset[0]) > 1e-3, "the drag did not move the keys along x"
assert abs(offset[1]) < 1e-6 and abs(offset[2]) < 1e-6, "the X arrow moved the keys off the x axis"
for i, (p, q) in enumerate(zip(a, b)):
    for field in ("position", "lookAt"):
        d = [y - x for x, y in zip(p[field], q[field])]
        assert all(abs(u - v) < 1e-4 for u, v in zip(d, offset)), f"key {i + 1} {field} moved by {d}, not {offset}"
print(f"gizmo_test: all {len(a)} keys and their look-at points moved by the same offset")
CHECK
