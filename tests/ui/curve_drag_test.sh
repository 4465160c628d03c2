#!/usr/bin/env bash
# The velocity curve driven by the mouse under Xvfb (xdotool, real pointer events): Page Down x4
# makes key 5 current; its point on v(t) is found in a screen capture by its colour
# (find_marker.py), not at a fixed pixel, so the test follows the panel wherever the layout puts
# it. Dragged 30 px down (a capture taken mid-drag is kept as OUT/curve_drag.png), the point is
# found again 30 px lower (the axis did not move); Ctrl+S: the saved key 5 is slower (still > 0)
# and every other value unchanged;
# Ctrl+Z, Ctrl+S: the whole drag was one undo step (the file is the original again).
#   curve_drag_test.sh EDITOR SCENE OUT_FOLDER
set -euo pipefail
editor=$1 scene=$2 out=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
cp "$scene" "$work/original.json"
export XDG_CONFIG_HOME="$work/config"
here=$(cd "$(dirname "$0")" && pwd)

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3 out=$4
GUI_TEST_NAME=curve_drag_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
gui_start "$editor" "$work/scene.json"
xdotool mousemove --window "$wid" 1270 5; sleep 0.3  # over the menu bar: no hover effects
for i in 1 2 3 4; do xdotool key Next; sleep 0.3; done
sleep 0.5
gui_capture "$work/before.png"
read -r x y < <(python3 "$here/find_marker.py" "$work/before.png")
log "key 5's point at $x,$y"
xdotool mousemove --window "$wid" "$x" "$y"; sleep 0.5
xdotool mousedown 1; sleep 0.4
for i in 1 2 3 4 5 6; do xdotool mousemove --window "$wid" "$x" $((y + 5 * i)); sleep 0.2; done
sleep 0.5
gui_capture "$out/curve_drag.png"
xdotool mouseup 1; sleep 0.5
xdotool mousemove --window "$wid" 1270 5; sleep 0.8
gui_capture "$work/after.png"
read -r x2 y2 < <(python3 "$here/find_marker.py" "$work/after.png")
log "after the drag at $x2,$y2"
# (x moves too: a slower key 5 is reached later)
[ $((y2 - y)) -ge 28 ] && [ $((y2 - y)) -le 32 ] ||
  { log "the point did not move 30 px down"; exit 1; }
gui_save "$work/scene.json"
cp "$work/scene.json" "$work/dragged.json"
log "saved"
xdotool key ctrl+z; sleep 0.5
gui_save "$work/scene.json"
log "undid, saved"
gui_quit
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here" "$out"

python3 - "$work" <<'CHECK'
import json, sys
work = sys.argv[1]
old = json.load(open(f"{work}/original.json"))["keyframes"]
new = json.load(open(f"{work}/dragged.json"))["keyframes"]
undone = json.load(open(f"{work}/scene.json"))["keyframes"]
assert len(new) == len(old), f"expected {len(old)} keyframes, found {len(new)}"
print(f"curve_drag_test: key 5's velocity {old[4]['velocity']} -> {new[4]['velocity']}")
assert 0 < new[4]["velocity"] < old[4]["velocity"] - 0.2, "key 5 did not get slower"
for i, (a, b) in enumerate(zip(old, new)):
    for field in a:
        if (i, field) != (4, "velocity"):
            assert a[field] == b[field], f"keyframes[{i}].{field} changed: {a[field]} -> {b[field]}"
assert undone == old, "Ctrl+Z after the drag did not restore the file: the drag was not one undo step"
print("curve_drag_test: ok")
CHECK
