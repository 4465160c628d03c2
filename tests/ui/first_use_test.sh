#!/usr/bin/env bash
# What a first-time user tripped over (issue 14), with real keys and mouse under Xvfb: start the
# editor on a copy of SCENE, drive it with xdotool, save, quit, and check the saved file.
#   first_use_test.sh EDITOR SCENE CASE
# CASE:
#   menu    fly a little; open the File menu, press F (must not frame: the menu has the keyboard),
#           Esc (closes the menu), Ctrl+N (key A at the flown pose); F over the view (frames now
#           that the menu is closed), Ctrl+N (key B, far away); fly a little, open the menu again,
#           Ctrl+N with the menu open (key C next to B).
#   insert  Insert with key 1 current: the saved key 2 lies on the old path halfway (in time)
#           along segment 1, checked against `camera-editor sample` of the original file.
#   save-errors  type velocity 0 into keys 1 and 2 (the CLI refuses two adjacent zero velocities),
#           Ctrl+S: the "Save with errors?" prompt asks; Esc cancels (nothing written); Ctrl+S again and
#           "Save anyway" writes it, and `camera-editor info` refuses the saved file.
#   typing  fly a little; double-click key 1's velocity field, move the mouse over the view and
#           type "7f" Enter: the velocity becomes 7 and the F typed into the field does not frame
#           the view (Ctrl+N then inserts at the flown pose).
set -euo pipefail
editor=$1 scene=$2 case=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
cp "$scene" "$work/original.json"
export XDG_CONFIG_HOME="$work/config"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 case=$3 here=$4
GUI_TEST_NAME=first_use_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
gui_start "$editor" "$work/scene.json"
log "window is up"
view() { xdotool mousemove 300 250; sleep 0.4; }
fly() { view; xdotool keydown w; sleep "$1"; xdotool keyup w; sleep 0.6; }
openFileMenu() { xdotool mousemove 21 10 click 1; sleep 0.8; }
case "$case" in
  menu)
    fly 1.0
    openFileMenu
    xdotool mousemove 300 250; sleep 0.4   # over the view, the menu still open
    xdotool key f; sleep 0.5
    xdotool key Escape; sleep 0.6
    xdotool key ctrl+n; sleep 0.8
    log "menu open: F, Esc, Ctrl+N"
    xdotool key f; sleep 0.6
    xdotool key ctrl+n; sleep 0.8
    log "F over the view, Ctrl+N"
    fly 0.6
    openFileMenu
    xdotool key ctrl+n; sleep 0.8
    log "menu open: Ctrl+N"
    ;;
  insert)
    view
    xdotool key Insert; sleep 0.8
    log "Insert"
    ;;
  save-errors)
    zero() { xdotool mousemove 1048 198 click --repeat 2 --delay 80 1; sleep 0.6; xdotool type --delay 120 "0"; xdotool key Return; sleep 0.6; }
    zero
    xdotool mousemove 1012 114 click 1; sleep 0.6   # next keyframe (">")
    zero
    view
    xdotool key ctrl+s; sleep 1.2
    xdotool key Escape; sleep 0.8
    [ -e "$work/scene.json.bak" ] && { log "saved although the prompt was cancelled"; exit 1; }
    cmp -s "$work/scene.json" "$work/original.json" || { log "the file changed although the prompt was cancelled"; exit 1; }
    log "Ctrl+S asked, Esc cancelled: nothing written"
    xdotool key ctrl+s; sleep 1.2
    xdotool mousemove 409 400 click 1; sleep 1   # "Save anyway" (the prompt is centred in 1280x720)
    [ -e "$work/scene.json.bak" ] || { log "Save anyway did not save"; exit 1; }
    log "Save anyway saved"
    ;;
  typing)
    fly 1.0
    xdotool mousemove 1048 198 click --repeat 2 --delay 80 1; sleep 0.8   # key 1's velocity field
    xdotool mousemove 300 250; sleep 0.4   # over the view, the field keeps the keyboard
    xdotool type --delay 150 "7f"; sleep 0.3
    xdotool key Return; sleep 0.6
    view
    xdotool key ctrl+n; sleep 0.8
    log "typed 7f Enter in the velocity field, Ctrl+N"
    ;;
esac
[ "$case" = save-errors ] || xdotool key ctrl+s
for i in $(seq 1 100); do
  [ -e "$work/scene.json.bak" ] && break
  sleep 0.2
done
sleep 0.5
gui_quit
[ -e "$work/scene.json.bak" ] || { log "Ctrl+S did not save"; cat "$work/editor.log"; exit 1; }
DRIVE
chmod +x "$work/drive.sh"
here=$(cd "$(dirname "$0")" && pwd)
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$case" "$here"

if [ "$case" = save-errors ]; then
  if "$editor" info "$work/scene.json" > /dev/null 2> "$work/info.err"; then
    echo "first_use_test: the CLI accepted the file saved with errors"; exit 1
  fi
  echo "first_use_test: the CLI refuses it: $(cat "$work/info.err")"
fi
if [ "$case" = insert ]; then
  "$editor" info "$work/original.json" > "$work/info.json"
  "$editor" sample "$work/original.json" --fps 20000 > "$work/samples.csv"
fi

python3 - "$work" "$case" <<'CHECK'
import csv, json, math, sys
work, case = sys.argv[1], sys.argv[2]
old = json.load(open(f"{work}/original.json"))["keyframes"]
new = json.load(open(f"{work}/scene.json"))["keyframes"]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def dist(a, b): return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
first = old[0]
if case == "menu":
    assert len(new) == len(old) + 3, f"expected {len(old) + 3} keyframes, found {len(new)}"
    assert new[0] == old[0] and new[4:] == old[1:], "the old keys changed"
    a, b, c = new[1], new[2], new[3]
    da, db, dc = dist(a["position"], first["position"]), dist(b["position"], first["position"]), dist(c["position"], b["position"])
    print(f"first_use_test: key A {da:.2f} from key 1, key B {db:.2f} from key 1, key C {dc:.2f} from B")
    assert 1.0 < da < 10.0, f"key A is {da:.2f} from key 1: F acted while the menu was open (or Ctrl+N flew nowhere)"
    assert db > da + 10.0, f"key B is {db:.2f} from key 1: F over the view did not frame after Esc closed the menu"
    assert 0.5 < dc < 8.0, f"key C is {dc:.2f} from key B: Ctrl+N with the menu open did not insert at the view"
elif case == "insert":
    info = json.load(open(f"{work}/info.json"))
    hold0 = sum(h["duration"] for h in info["holds"] if h["keyframe"] == 0)
    t = hold0 + 0.5 * info["segments"][0]["duration"]
    rows = [[float(x) for x in r] for r in list(csv.reader(open(f"{work}/samples.csv")))[1:]]
    j = max(i for i, r in enumerate(rows) if r[0] <= t)
    r0, r1 = rows[j], rows[j + 1]
    w = (t - r0[0]) / (r1[0] - r0[0])
    at = [r0[c] + w * (r1[c] - r0[c]) for c in range(7)]
    assert len(new) == len(old) + 1, f"expected {len(old) + 1} keyframes, found {len(new)}"
    assert new[0] == old[0] and new[2:] == old[1:], "the old keys changed"
    k = new[1]
    dp, dl = dist(k["position"], at[1:4]), dist(k["lookAt"], at[4:7])
    print(f"first_use_test: new key 2 at {k['position']}, {dp:.2e} from the old path at t = {t:.4f} s "
          f"(look-at {dl:.2e} off); velocity {k['velocity']:.4f}")
    assert dp < 1e-6, f"the inserted key is {dp} from the old path"
    assert dl < 1e-6, f"the inserted key's look-at is {dl} from the old path's"
    assert min(old[0]["velocity"], old[1]["velocity"]) - 1e-9 <= k["velocity"] <= max(old[0]["velocity"], old[1]["velocity"]) + 1e-9
    assert k["position"] != [0, 0, 0], "an all-zero key was inserted"
elif case == "save-errors":
    assert len(new) == len(old), f"expected {len(old)} keyframes, found {len(new)}"
    assert new[0]["velocity"] == 0.0 and new[1]["velocity"] == 0.0, "the zero velocities were not saved"
    assert new[2:] == old[2:], "other keys changed"
elif case == "typing":
    assert len(new) == len(old) + 1, f"expected {len(old) + 1} keyframes, found {len(new)}"
    assert new[0]["velocity"] == 7.0, f"key 1's velocity is {new[0]['velocity']}, not the typed 7"
    d = dist(new[1]["position"], first["position"])
    print(f"first_use_test: typed velocity 7; the new key is {d:.2f} from key 1")
    assert 1.0 < d < 10.0, f"the new key is {d:.2f} from key 1: the F typed into the field framed the view"
print(f"first_use_test: {case}: ok")
CHECK
