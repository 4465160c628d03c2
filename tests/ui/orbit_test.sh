#!/usr/bin/env bash
# Edit > New orbit... driven as a person would under Xvfb (xdotool): open the Edit menu, click
# "New orbit...", press Enter (the defaults: radius 5, height 2, 8 keys, 1 turn, 10 s, closed,
# centre = the point under the view centre), Ctrl+S, Ctrl+Q. The saved file is checked by python:
# 8 keys on a circle of radius 5 (horizontal distance to the shared look-at point), all at one
# height, viewInterpolation "lookAt", closed, duration 10; and the CLI `sample` at 30 fps: every
# frame's camera at the radius within 1e-3 and its look-at the centre (so the view hits it).
# Screen captures of the dialog and of the result go to SHOTS (when given).
#   orbit_test.sh EDITOR SCENE [SHOTS]
set -euo pipefail
editor=$1 scene=$2 shots=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
export XDG_CONFIG_HOME="$work/config"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3
GUI_TEST_NAME=orbit_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
capture() { xdotool mousemove --window "$wid" 1270 712; sleep 1; gui_capture "$1" 0; }
gui_start "$editor" "$work/scene.json"
# The Edit menu (menu bar y 0..21, "Edit" at x ~45); its items 20 px apart from y 37, a separator
# adds 5: Undo 37, Redo 57, Insert from view 82, Update 102, Insert on the path 122, Insert empty
# 142, Select all 167 ... Set for selection 327, Transform selection... 347, New orbit... 372,
# Look at one point... 392.
xdotool mousemove --window "$wid" 45 10; sleep 0.5; xdotool click 1; sleep 0.8
xdotool mousemove --window "$wid" 80 372; sleep 0.5; xdotool click 1; sleep 1
capture "$work/dialog.png"
log "Edit > New orbit..."
xdotool mousemove --window "$wid" 640 360; sleep 0.3
xdotool key Return; sleep 1
capture "$work/orbit.png"
log "pressed Enter"
gui_save "$work/scene.json"
gui_quit
DRIVE
chmod +x "$work/drive.sh"
here=$(cd "$(dirname "$0")" && pwd)
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here"
if [ -n "$shots" ]; then cp "$work"/dialog.png "$work"/orbit.png "$shots"/ 2>/dev/null || true; fi
"$editor" sample "$work/scene.json" --fps 30 > "$work/sample.csv"

python3 - "$work/scene.json" "$work/sample.csv" <<'PY'
import csv, json, math, sys
doc = json.load(open(sys.argv[1]))
s, keys = doc["settings"], doc["keyframes"]
def fail(msg):
    print("orbit_test: FAIL:", msg); sys.exit(1)
if len(keys) != 8: fail(f"{len(keys)} keys saved, not the 8 of the default orbit")
if s.get("viewInterpolation") != "lookAt": fail(f"viewInterpolation {s.get('viewInterpolation')}")
if s.get("tangentMode") != "catmullRom" or not s.get("closed") or abs(s.get("duration", 0) - 10) > 1e-9:
    fail(f"settings {s}")
c = keys[0]["lookAt"]
for i, k in enumerate(keys):
    if max(abs(a - b) for a, b in zip(k["lookAt"], c)) > 1e-9: fail(f"key {i} looks at {k['lookAt']}, not {c}")
    r = math.hypot(k["position"][0] - c[0], k["position"][2] - c[2])
    if abs(r - 5) > 1e-9: fail(f"key {i} at horizontal distance {r}")
    if abs(k["position"][1] - c[1] - 2) > 1e-9: fail(f"key {i} at height {k['position'][1] - c[1]}")
rows = list(csv.DictReader(open(sys.argv[2])))
if len(rows) < 300: fail(f"only {len(rows)} frames sampled")
worst_r = worst_l = 0.0
for row in rows:
    p = [float(row[n]) for n in ("px", "py", "pz")]
    l = [float(row[n]) for n in ("lx", "ly", "lz")]
    worst_r = max(worst_r, abs(math.hypot(p[0] - c[0], p[2] - c[2]) - 5))
    worst_l = max(worst_l, max(abs(a - b) for a, b in zip(l, c)))
print(f"orbit_test: {len(rows)} frames, radius error {worst_r:.3g}, look-at off the centre by {worst_l:.3g}")
if worst_r > 1e-3: fail(f"radius error {worst_r}")
if worst_l > 1e-6: fail(f"look-at off the centre by {worst_l}")
print("orbit_test: ok")
PY
