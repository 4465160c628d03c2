#!/usr/bin/env bash
# "As a person would": start the real editor on a copy of SCENE under Xvfb, hold W to fly forward,
# press Ctrl+N (insert a keyframe from the view), Ctrl+S, Ctrl+Q, and check the saved file: one
# more keyframe, right after the current one (the first: the editor opens with key 1 current and the
# free camera at it), at a position that moved forward along key 1's view direction.
#   person_test.sh EDITOR SCENE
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
GUI_TEST_NAME=person_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
gui_start "$editor" "$work/scene.json"
log "window is up"
xdotool mousemove 300 250
sleep 0.5
xdotool keydown w
sleep 1.5
xdotool keyup w
sleep 1
log "flew forward"
xdotool key ctrl+n
sleep 1
log "pressed Ctrl+N"
gui_save "$work/scene.json"
log "pressed Ctrl+S"
gui_quit
log "the editor quit"
DRIVE
chmod +x "$work/drive.sh"
here=$(cd "$(dirname "$0")" && pwd)
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here"

python3 - "$work/original.json" "$work/scene.json" <<'CHECK'
import json, math, sys
old = json.load(open(sys.argv[1]))["keyframes"]
new = json.load(open(sys.argv[2]))["keyframes"]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def unit(a):
    n = math.sqrt(dot(a, a)); return [x / n for x in a]
assert len(new) == len(old) + 1, f"expected {len(old) + 1} keyframes, found {len(new)}"
assert new[0] == old[0], "key 1 changed"
assert new[2:] == old[1:], "the keys after the new one are not the old keys 2..n"
k, first = new[1], old[0]
view = unit(sub(first["lookAt"], first["position"]))
moved = sub(k["position"], first["position"])
forward = dot(moved, view)
sideways = math.sqrt(max(0.0, dot(moved, moved) - forward * forward))
look = unit(sub(k["lookAt"], k["position"]))
print(f"person_test: new key 2 at {k['position']}, moved {forward:.2f} forward, {sideways:.3f} sideways; "
      f"view alignment {dot(look, view):.5f}")
assert forward > 1.0, f"the new key did not move forward (moved {forward:.3f} along the view)"
assert sideways < 0.05 * forward + 0.01, f"the new key moved sideways ({sideways:.3f})"
assert dot(look, view) > 0.999, "the new key does not look where the camera looked"
assert k["velocity"] == first["velocity"] and k["tangentLength"] == first["tangentLength"], \
    "velocity and tangent length were not copied from the current key"
print("person_test: ok")
CHECK
