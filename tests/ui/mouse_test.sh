#!/usr/bin/env bash
# The editor driven by the mouse under Xvfb, as a person would (xdotool: real pointer events; no
# window manager, so GLFW's window has the focus without `windowactivate`). Each case ends with an
# observable result written by the editor itself:
#   look      hold the right button and move 100 px right over the 3D view, Ctrl+N, Ctrl+S: the new
#             key sits at key 1 and looks 15 degrees (0.15 deg/px) to the right, same elevation.
#   orbit     middle drag 80 px right from the view centre, Ctrl+N, Ctrl+S: the new key looks at a
#             point of key 1's view ray (the pivot), is as far from it as key 1, 12 degrees around.
#   orbit-alt the same with Alt + left drag.
#   tangent   opened with --overview (SCENE: tangent_scene.json, where key 1's handles are well
#             apart in that view); the handles found in a screen capture by their colour
#             (find_handles.py); drag one 40 px outward, Ctrl+S: only key 1's tangentLength
#             changed, and it grew.
#   dock      drag the Velocity panel's tab (bottom dock node) onto the keyframe sheet's node
#             (mousedown, mousemove in steps, mouseup), Ctrl+Q, start again: the panel is still
#             tabbed with the sheet, seen both in $XDG_CONFIG_HOME/camera-editor/layout.ini (the
#             two windows share a DockId after each run, not before) and in screen captures (the
#             bottom of the window shows the 3D view instead of the panel, and the restarted
#             editor looks as the first did after the drag).
#   window-menu  Window > Velocity hides the panel (the 3D view takes the bottom), Ctrl+Q, start
#             again: still hidden (editor.ini: panel.velocity=0); Window > Reset layout brings it
#             back at the bottom (panel.velocity=1 after quitting).
#   mouse_test.sh EDITOR SCENE CASE
set -euo pipefail
editor=$1 scene=$2 case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
cp "$scene" "$work/original.json"
export XDG_CONFIG_HOME="$work/config"
here=$(cd "$(dirname "$0")" && pwd)

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 case=$3 here=$4
log() { echo "mouse_test($case): $*"; }
# The default docked layout of the 1280x720 window (ui/dock_layout.cpp; the README's screenshot):
# menu bar, toolbar, then the Viewport window at x 0..938 (its tab bar y 52..73, the 3D image
# y 73..483: `--screenshot --look-through` prints it), the sheet column at its right (x 940..1280,
# the sheet's node y 52..300), the Velocity window across the bottom (its tab at x 22..100,
# y 486..506), the status bar at y 695..720.
cx=469 cy=230
capture() {  # the window as it is now, into $1 (PNG), no mouse cursor
  xdotool mousemove --window "$wid" 1270 712; sleep 1
  ffmpeg -loglevel error -y -f x11grab -draw_mouse 0 -video_size 1280x720 -i "$DISPLAY" -frames:v 1 "$1"
}
start() {
  "$editor" "$@" > "$work/editor.log" 2>&1 &
  pid=$!
  wid=$(timeout 60 xdotool search --sync --name 'camera-editor' | head -1)
  log "window is up"
  sleep 2
}
quit() {
  xdotool key ctrl+q
  for i in $(seq 1 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then log "the editor did not quit on Ctrl+Q"; cat "$work/editor.log"; exit 1; fi
  wait "$pid" || { log "the editor exited with an error"; cat "$work/editor.log"; exit 1; }
  log "the editor quit"
}
save() {
  local before
  before=$(stat -c %Y.%s "$work/scene.json")
  xdotool key ctrl+s
  for i in $(seq 1 100); do
    [ -e "$work/scene.json.bak" ] && [ "$(stat -c %Y.%s "$work/scene.json")" != "$before" ] && break
    sleep 0.2
  done
  sleep 0.5
  log "pressed Ctrl+S"
}
# Press `button` at (x, y) of the window, move by (dx, dy) in `steps` steps over several frames, release.
drag() {
  local button=$1 x=$2 y=$3 dx=$4 dy=$5 steps=$6 i
  xdotool mousemove --window "$wid" "$x" "$y"
  sleep 0.5
  xdotool mousedown "$button"
  sleep 0.5
  for i in $(seq 1 "$steps"); do
    xdotool mousemove --window "$wid" $((x + dx * i / steps)) $((y + dy * i / steps))
    sleep 0.15
  done
  sleep 0.5
  xdotool mouseup "$button"
  sleep 0.5
}
trap 'kill "$pid" 2>/dev/null || true' EXIT
case $case in
  look)
    start "$work/scene.json"
    drag 3 $cx $cy 100 0 5
    log "right-dragged 100 px"
    xdotool key ctrl+n; sleep 1
    save
    quit ;;
  orbit | orbit-alt)
    start "$work/scene.json"
    if [ "$case" = orbit ]; then
      drag 2 $cx $cy 80 0 4
    else
      xdotool mousemove --window "$wid" $cx $cy; sleep 0.3
      xdotool keydown alt; sleep 0.3
      drag 1 $cx $cy 80 0 4
      xdotool keyup alt; sleep 0.5
    fi
    log "orbited 80 px"
    xdotool key ctrl+n; sleep 1
    save
    quit ;;
  tangent)
    start --overview "$work/scene.json"
    xdotool mousemove --window "$wid" 1270 710; sleep 0.5  # no hover effects on the view
    ffmpeg -loglevel error -y -f x11grab -video_size 1280x720 -i "$DISPLAY" -frames:v 1 "$work/view.png"
    read -r hx hy ox oy < <(python3 "$here/find_handles.py" "$work/view.png")
    log "handle at $hx,$hy, the other at $ox,$oy"
    # 40 px further from the other handle, along the line between them.
    read -r tx ty < <(python3 -c "import math; hx,hy,ox,oy=$hx,$hy,$ox,$oy; d=math.hypot(hx-ox,hy-oy); print(round(hx+40*(hx-ox)/d), round(hy+40*(hy-oy)/d))")
    drag 1 "$hx" "$hy" $((tx - hx)) $((ty - hy)) 5
    log "dragged the handle to $tx,$ty"
    save
    quit ;;
  dock)
    start "$work/scene.json"
    capture "$work/before.png"
    # The Velocity tab onto the tab bar of the sheet's node (right of its tabs): docked there as a tab.
    drag 1 55 495 1165 -433 12
    log "dragged the Velocity tab onto the keyframe sheet's node"
    capture "$work/after_drag.png"
    quit
    cp "$work/config/camera-editor/layout.ini" "$work/after_drag.ini"
    start "$work/scene.json"
    capture "$work/restarted.png"
    quit ;;
  window-menu)
    # The Window menu's items (menu bar y 0..21): Viewport y 37, Keyframe sheet 57, Keyframes 77,
    # Velocity 97, Path settings 117, Timeline 137, Reset layout 162.
    menu() { xdotool mousemove --window "$wid" 273 10; sleep 0.5; xdotool click 1; sleep 0.8
             xdotool mousemove --window "$wid" 282 "$1"; sleep 0.5; xdotool click 1; sleep 1; }
    start "$work/scene.json"
    capture "$work/before.png"
    menu 97
    log "Window > Velocity"
    capture "$work/hidden.png"
    quit
    cp "$work/config/camera-editor/editor.ini" "$work/hidden.ini"
    start "$work/scene.json"
    capture "$work/restarted.png"
    menu 162
    log "Window > Reset layout"
    capture "$work/reset.png"
    quit ;;
esac
trap - EXIT
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$(dirname "$0")/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$case" "$here"

# MOUSE_TEST_KEEP=DIR keeps the screen captures and layout files there to look at.
if [ -n "${MOUSE_TEST_KEEP:-}" ]; then
  mkdir -p "$MOUSE_TEST_KEEP"
  cp "$work"/*.png "$work"/*.ini "$work"/config/camera-editor/* "$MOUSE_TEST_KEEP"/ 2>/dev/null || true
fi
python3 - "$work" "$case" "$here" <<'CHECK'
import json, math, sys
work, case = sys.argv[1], sys.argv[2]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def add(a, b): return [x + y for x, y in zip(a, b)]
def mul(a, s): return [x * s for x in a]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return mul(a, 1.0 / norm(a))
def cross(a, b): return [a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2], a[0]*b[1] - a[1]*b[0]]
def say(text): print(f"mouse_test({case}): {text}")

sys.path.insert(0, sys.argv[3])
from find_handles import load
def pixels(name):
    # rows[y][x] -> (r, g, b) of a capture.
    width, height, bpp, raw = load(f"{work}/{name}.png")
    assert (width, height) == (1280, 720), f"{name}.png is {width}x{height}"
    return [[tuple(row[x * bpp:x * bpp + 3]) for x in range(width)] for row in raw]
def share_background(rows):
    # Of the band where the Velocity panel is by default (y 520..680, x 20..900): pixels of the
    # docked panels' background (kPanelBackground) or of the velocity plot's (ImPlot's dark
    # style), not of the 3D view.
    backgrounds = ((19, 20, 22), (31, 49, 76))
    band = [rows[y][x] for y in range(520, 680, 2) for x in range(20, 900, 2)]
    def panel(p): return any(all(abs(a - b) <= 3 for a, b in zip(p, bg)) for bg in backgrounds)
    return sum(1 for p in band if panel(p)) / len(band)

if case == "window-menu":
    def panels(path):
        return {l.split("=")[0]: l.strip().split("=")[1] for l in open(path) if l.startswith("panel.")}
    hidden, final = panels(f"{work}/hidden.ini"), panels(f"{work}/config/camera-editor/editor.ini")
    say(f"editor.ini after hiding {hidden}, after the reset {final}")
    assert hidden.get("panel.velocity") == "0", "hiding Velocity was not kept in editor.ini"
    assert all(v == "1" for k, v in hidden.items() if k != "panel.velocity"), "another panel was hidden"
    assert final.get("panel.velocity") == "1", "Reset layout did not show Velocity again"
    shares = {n: share_background(pixels(n)) for n in ("before", "hidden", "restarted", "reset")}
    say("background share of the bottom band: " + ", ".join(f"{n} {v:.2f}" for n, v in shares.items()))
    assert shares["before"] > 0.3 and shares["reset"] > 0.3, "the Velocity panel is not at the bottom by default"
    # (< 0.1: the Timeline under the view reaches into the band; its padding is panel background)
    assert shares["hidden"] < 0.1, "the bottom does not show the 3D view with Velocity hidden"
    assert shares["restarted"] < 0.1, "Velocity is back after a restart"
    say("ok")
    sys.exit(0)

if case == "dock":
    def dock_ids(path):
        # layout.ini: "[Window][NAME]" sections with a "DockId=0x...,ORDER" line when docked.
        ids, window = {}, None
        for line in open(path):
            line = line.strip()
            if line.startswith("["):
                window = line[len("[Window]["):-1] if line.startswith("[Window][") else None
            elif window and line.startswith("DockId="):
                ids[window] = line.split("=", 1)[1].split(",")[0]
        return ids
    first, second = dock_ids(f"{work}/after_drag.ini"), dock_ids(f"{work}/config/camera-editor/layout.ini")
    say(f"DockIds after the drag {first}, after the restart {second}")
    for ids, when in ((first, "after the drag"), (second, "after the restart")):
        assert "Velocity" in ids and "Keyframe sheet" in ids, f"Velocity or the sheet not docked {when}"
        assert ids["Velocity"] == ids["Keyframe sheet"], f"Velocity is not tabbed with the sheet {when}"
        assert ids["Viewport"] != ids["Velocity"], f"Velocity is tabbed with the viewport {when}"
    before, after, restarted = (pixels(n) for n in ("before", "after_drag", "restarted"))
    def mean_difference(a, b):
        # Over the window without the status bar (its fps changes), per channel.
        total = count = 0
        for y in range(0, 690, 2):
            for x in range(0, 1280, 2):
                total += sum(abs(p - q) for p, q in zip(a[y][x], b[y][x]))
                count += 3
        return total / count
    shares = [share_background(r) for r in (before, after, restarted)]
    say(f"background share of the bottom band: before {shares[0]:.2f}, after the drag {shares[1]:.2f}, "
        f"restarted {shares[2]:.2f}")
    assert shares[0] > 0.3, "the Velocity panel was not at the bottom before the drag"
    # (< 0.1: the Timeline under the view reaches into the band; its padding is panel background)
    assert shares[1] < 0.1 and shares[2] < 0.1, "the bottom does not show the 3D view after the drag / restart"
    same, changed = mean_difference(after, restarted), mean_difference(before, restarted)
    say(f"mean difference restarted vs after the drag {same:.2f}, vs before the drag {changed:.2f}")
    assert same < 1.0, "the restarted editor does not look as the first did after the drag"
    assert changed > 5.0 * max(same, 0.2), "the restarted editor looks as before the drag"
    say("ok")
    sys.exit(0)

old = json.load(open(f"{work}/original.json"))["keyframes"]
new = json.load(open(f"{work}/scene.json"))["keyframes"]
if case == "tangent":
    assert len(new) == len(old), f"expected {len(old)} keyframes, found {len(new)}"
    assert new[1:] == old[1:], "keys other than key 1 changed"
    a, b = dict(old[0]), dict(new[0])
    say(f"key 1 tangentLength {a['tangentLength']} -> {b['tangentLength']}")
    assert b["tangentLength"] > a["tangentLength"] + 0.2, "the tangent did not get longer"
    a.pop("tangentLength"); b.pop("tangentLength")
    assert a == b, "more than key 1's tangentLength changed"
    say("ok")
    sys.exit(0)

assert len(new) == len(old) + 1, f"expected {len(old) + 1} keyframes, found {len(new)}"
assert new[0] == old[0] and new[2:] == old[1:], "the old keys changed"
k1, k = old[0], new[1]
v1 = unit(sub(k1["lookAt"], k1["position"]))
v = unit(sub(k["lookAt"], k["position"]))
if case == "look":
    moved = norm(sub(k["position"], k1["position"]))
    up = [0.0, 1.0, 0.0]
    right = unit(cross(v1, up))
    flat1, flat = unit([v1[0], 0.0, v1[2]]), unit([v[0], 0.0, v[2]])
    yaw = math.degrees(math.acos(max(-1.0, min(1.0, dot(flat1, flat)))))
    elevation1, elevation = math.degrees(math.asin(v1[1])), math.degrees(math.asin(v[1]))
    say(f"moved {moved:.4f}, turned {yaw:.2f} deg, {'right' if dot(v, right) > 0 else 'left'}; "
        f"elevation {elevation1:.2f} -> {elevation:.2f} deg")
    assert moved < 1e-3, "the camera moved while looking around"
    assert abs(yaw - 15.0) < 1.5, f"expected a 15 deg turn, got {yaw:.2f}"
    assert dot(v, right) > 0, "turned left for a mouse move to the right"
    assert abs(elevation - elevation1) < 0.5, "the elevation changed for a horizontal mouse move"
else:
    # The pivot is on key 1's view ray (pressed at the view centre) and, after the orbit, on the new
    # view ray (the camera faces it): where the two rays meet. (The new key's lookAt is the first
    # surface on its ray, which may be in front of the pivot.)
    p1, p2 = k1["position"], k["position"]
    w = sub(p1, p2)
    b, d, e = dot(v1, v), dot(v1, w), dot(v, w)
    t1, t2 = (b * e - d) / (1 - b * b), (e - b * d) / (1 - b * b)  # closest points p1 + t1 v1, p2 + t2 v
    q1, q2 = add(p1, mul(v1, t1)), add(p2, mul(v, t2))
    pivot, gap = mul(add(q1, q2), 0.5), norm(sub(q1, q2))
    r1, r = norm(sub(p1, pivot)), norm(sub(p2, pivot))
    moved = norm(sub(p2, p1))
    say(f"pivot {[round(x, 3) for x in pivot]} ({t1:.2f} ahead of key 1), rays {gap:.4f} apart there; "
        f"distance {r1:.3f} -> {r:.3f}, moved {moved:.3f}")
    assert t1 > 0 and t2 > 0, "the pivot is not in front of both views"
    assert gap < 0.005 * r1 + 1e-3, "the new view does not face a point of key 1's view ray"
    assert abs(r - r1) < 0.01 * r1, "the orbit changed the distance to the pivot"
    assert moved > 0.05 * r1, "the camera did not orbit"
    assert abs(p2[1] - p1[1]) < 0.01 * r1, "a horizontal drag changed the height"
    # 80 px at 0.15 deg/px: 12 degrees around the pivot.
    turned = math.degrees(math.acos(max(-1.0, min(1.0, dot(unit(sub(p1, pivot)), unit(sub(p2, pivot)))))))
    say(f"orbited {turned:.2f} deg")
    assert abs(turned - 12.0) < 1.5, f"expected a 12 deg orbit, got {turned:.2f}"
say("ok")
CHECK
