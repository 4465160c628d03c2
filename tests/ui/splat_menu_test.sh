#!/usr/bin/env bash
# View > Splats as points / as splats driven by the mouse under Xvfb (xdotool, no window manager),
# on the splat wall of splat_wall.py opened with --look-through (the path camera's view, 4 units in
# front of the wall). The menu items are found from the menu's check marks in a capture, not at
# fixed pixels: the lowest one is the checked item of the radio pair "Splats as points" / "Splats
# as splats" (the other item is the one above or below it). Each step is judged from a capture of the viewport's middle:
#   1. at start (as splats): the wall covers the middle, red left and blue right (> 90 %);
#   2. View > Splats as points: dots of both colours over the sky (each < 50 %);
#   3. Ctrl+Q, start again: still points (the choice is kept in editor.ini: splatsAsPoints);
#   4. View > Splats as splats: the wall again (> 90 %).
#   splat_menu_test.sh EDITOR OUT_FOLDER   (OUT_FOLDER keeps the captures)
set -euo pipefail
editor=$1 out=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
python3 "$here/splat_wall.py" "$work"
export XDG_CONFIG_HOME="$work/config"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3 out=$4
GUI_TEST_NAME=splat_menu_test
source "$here/../support/gui_driver.sh"
# Open the View menu and click the item STEP items below its lowest check mark (-1: the one above).
chooseSplatItem() {
  xdotool mousemove --window "$wid" 97 10 click 1; sleep 1
  gui_capture "$work/menu.png" 0
  local marks lowest x y
  marks=$(python3 "$here/find_colour.py" "$work/menu.png" 255 255 255 300 25 340 400 2)
  lowest=$(echo "$marks" | sort -k2 -n | tail -1)
  read -r x y <<< "$lowest"
  gui_log "lowest check mark of the View menu at $x,$y"
  xdotool mousemove --window "$wid" 140 $((y + 20 * $1)) click 1; sleep 1.5
}
view() {  # capture the window, the mouse away over the status bar
  xdotool mousemove --window "$wid" 1270 712; sleep 1.5
  gui_capture "$out/$1.png" 0
}
gui_start "$editor" --look-through "$work/wall.json"
view 1-splats
chooseSplatItem -1
view 2-points
gui_quit
gui_start "$editor" --look-through "$work/wall.json"
view 3-points-after-restart
chooseSplatItem 1
view 4-splats
gui_quit
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here" "$out"
grep -q "splatsAsPoints" "$work/config/camera-editor/editor.ini" || { echo "splat_menu_test: editor.ini has no splatsAsPoints"; exit 1; }

PYTHONPATH=$here python3 - "$out" <<'PY'
import sys
from splat_wall import fractions
out = sys.argv[1]
# The default layout's 3D view (menu bar, toolbar, viewport tab; the timeline below it): x 0..938,
# y 73..388; the wall spans +-0.11 of its width and +-0.21 of its height around the centre.
vx, vy, vw, vh = 0, 73, 938, 315
failed = []
for name, splats in (("1-splats", True), ("2-points", False), ("3-points-after-restart", False), ("4-splats", True)):
    left = fractions(f"{out}/{name}.png", vx, vy, vw, vh, 0.5 - 0.09, 0.5 - 0.02, 0.4, 0.6)
    right = fractions(f"{out}/{name}.png", vx, vy, vw, vh, 0.5 + 0.02, 0.5 + 0.09, 0.4, 0.6)
    ok = (left["red"] > 0.9 and right["blue"] > 0.9) if splats else \
         (0.01 < left["red"] < 0.5 and 0.01 < right["blue"] < 0.5)
    print(("ok  " if ok else "FAIL"), name, "red left %.3f, blue right %.3f" % (left["red"], right["blue"]))
    if not ok:
        failed.append(name)
sys.exit(1 if failed else 0)
PY
echo "splat_menu_test: ok"
