#!/usr/bin/env bash
# Multi-key selection and the timeline driven by real keys and mouse under Xvfb (xdotool). The
# markers and glyphs are found in screen captures by their colours (find_colour.py), never at
# fixed pixels. A path of 8 keys along x (key k at x = 10 (k - 1)) is opened; then, by MODE:
#   box-delete   F frames the path, Ctrl+A shows the glyphs in the selection colour; a left drag
#                on empty space of the viewport around three adjacent glyphs box-selects them,
#                Delete, Ctrl+S: the saved file has the 5 other keys (three adjacent ones gone).
#   copy-paste   keys 2 and 3 selected in the timeline (click, Shift+click on their markers),
#                Ctrl+C, Ctrl+V (pasted after key 3), Ctrl+S: the saved file has them twice.
#   timeline-drag  key 3's marker dragged 60 px later in the timeline, Ctrl+S: segments 2 and 3 of
#                the saved file are pinned, segment 2 longer than before, and `camera-editor info`
#                bakes exactly the pinned durations. Ctrl+Z, Ctrl+S: one undo step (the original).
#                A capture of the timeline with a selection is kept as OUT/timeline_selection.png.
#   selection_test.sh EDITOR MODE OUT_FOLDER
set -euo pipefail
editor=$1 mode=$2 out=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
here=$(cd "$(dirname "$0")" && pwd)
python3 - "$work/scene.json" <<'SCENE'
import json, sys
keys = [{"position": [10.0 * k, 2.0, 0.0], "lookAt": [10.0 * k, 2.0, -10.0], "velocity": 2.0, "tangentLength": 3.0}
        for k in range(8)]
json.dump({"version": 1, "keyframes": keys}, open(sys.argv[1], "w"), indent=1)
SCENE
cp "$work/scene.json" "$work/original.json"
export XDG_CONFIG_HOME="$work/config"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3 out=$4 mode=$5
GUI_TEST_NAME="selection_test $mode"
source "$here/../support/gui_driver.sh"
gui_start "$editor" "$work/scene.json"
marker() {  # the current key's timeline marker: "x y"
  gui_capture "$work/m.png"
  python3 "$here/find_colour.py" "$work/m.png" 255 150 20 0 0 1280 720 | head -1
}
case "$mode" in
  box-delete)
    xdotool mousemove --window "$wid" 400 200; sleep 0.3
    xdotool key f; sleep 0.5  # frame the whole path
    xdotool key ctrl+a; sleep 0.5
    xdotool mousemove --window "$wid" 1270 5; sleep 0.5
    gui_capture "$out/viewport_all_selected.png"
    cp "$out/viewport_all_selected.png" "$work/all.png"
    mapfile -t glyphs < <(python3 "$here/find_colour.py" "$work/all.png" 153 102 255 0 0 1280 720 4)
    gui_log "${#glyphs[@]} selected glyphs: ${glyphs[*]}"
    # (the current key is drawn in its own colour; a key may hide behind a building)
    [ "${#glyphs[@]}" -ge 5 ] || { gui_log "expected at least 5 glyphs in the selection colour"; exit 1; }
    xdotool key Escape; sleep 0.3
    read -r ax ay <<< "${glyphs[0]}"; read -r bx by <<< "${glyphs[1]}"
    read -r cx cy <<< "${glyphs[3]}"; read -r dx dy <<< "${glyphs[4]}"
    top=$(( (by < cy ? by : cy) - 25 )); bottom=$(( (by > cy ? by : cy) + 25 ))
    # around glyphs 2..4 of those seen, from empty space between glyphs
    gui_drag $(( (ax + bx) / 2 )) "$top" $(( (cx + dx) / 2 )) "$bottom"
    gui_capture "$out/viewport_box_select.png"
    xdotool key Delete; sleep 0.5
    ;;
  copy-paste)
    xdotool mousemove --window "$wid" 1270 5; sleep 0.3
    xdotool key Next; sleep 0.5
    read -r x2 y2 < <(marker)
    xdotool key Next; sleep 0.5
    read -r x3 y3 < <(marker)
    gui_log "markers of keys 2 and 3 at $x2,$y2 and $x3,$y3"
    xdotool mousemove --window "$wid" "$x2" "$y2" click 1; sleep 0.4
    xdotool mousemove --window "$wid" "$x3" "$y3"; sleep 0.2
    xdotool keydown shift click 1 keyup shift; sleep 0.4
    xdotool mousemove --window "$wid" 1270 5; sleep 0.3
    xdotool key ctrl+c; sleep 0.3
    xdotool key ctrl+v; sleep 0.5
    ;;
  timeline-drag)
    xdotool mousemove --window "$wid" 1270 5; sleep 0.3
    xdotool key Next Next; sleep 0.5
    read -r x y < <(marker)
    gui_log "key 3's marker at $x,$y"
    gui_drag "$x" "$y" $((x + 60)) "$y" 10
    xdotool mousemove --window "$wid" 1270 5; sleep 0.5
    read -r x2 y2 < <(marker)
    gui_log "after the drag at $x2,$y2"
    [ $((x2 - x)) -ge 40 ] || { gui_log "the marker did not move later"; exit 1; }
    # A selection of keys 3..6 (Shift+click), for the screenshot.
    read -r gx gy < <(python3 "$here/find_colour.py" "$work/m.png" 255 150 20 0 0 1280 720 | head -1)
    xdotool key Next Next Next; sleep 0.4
    read -r x6 y6 < <(marker)
    xdotool key Prior Prior Prior; sleep 0.4
    xdotool mousemove --window "$wid" "$x2" "$y2" click 1; sleep 0.3
    xdotool mousemove --window "$wid" "$x6" "$y6"; sleep 0.2
    xdotool keydown shift click 1 keyup shift; sleep 0.4
    xdotool mousemove --window "$wid" $(( (x2 + x6) / 2 )) $((y2 - 30)); sleep 0.6
    gui_capture "$out/timeline_selection.png"
    xdotool key Escape; sleep 0.3
    xdotool mousemove --window "$wid" 1270 5; sleep 0.3
    ;;
esac
gui_save "$work/scene.json"
cp "$work/scene.json" "$work/edited.json"
if [ "$mode" = timeline-drag ]; then
  xdotool key ctrl+z; sleep 0.5
  gui_save "$work/scene.json"
fi
gui_quit
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here" "$out" "$mode"

"$editor" info "$work/original.json" > "$work/original_info.json"
"$editor" info "$work/edited.json" > "$work/edited_info.json"
python3 - "$work" "$mode" <<'CHECK'
import json, sys
work, mode = sys.argv[1], sys.argv[2]
old = json.load(open(f"{work}/original.json"))["keyframes"]
new = json.load(open(f"{work}/edited.json"))["keyframes"]
xs = [k["position"][0] for k in new]
print(f"selection_test {mode}: saved keys at x = {xs}")
if mode == "box-delete":
    assert len(new) == len(old) - 3, f"expected {len(old) - 3} keys, found {len(new)}"
    gone = [x for x in [k["position"][0] for k in old] if x not in xs]
    assert len(gone) == 3 and gone[2] - gone[0] == 20.0, f"three adjacent keys should be gone: {gone}"
elif mode == "copy-paste":
    assert len(new) == len(old) + 2, f"expected {len(old) + 2} keys, found {len(new)}"
    assert new[3] == new[1] and new[4] == new[2], "keys 2 and 3 pasted after key 3"
    assert xs == [0.0, 10.0, 20.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0], xs
else:
    before = json.load(open(f"{work}/original_info.json"))["segments"]
    after = json.load(open(f"{work}/edited_info.json"))["segments"]
    undone = json.load(open(f"{work}/scene.json"))
    assert len(new) == len(old)
    for j in (1, 2):
        assert "duration" in new[j], f"key {j + 1}: segment {j + 1} not pinned"
        assert after[j]["pinned"], f"segment {j + 1} pinned but not held"
        assert abs(after[j]["duration"] - new[j]["duration"]) < 1e-6, (j, after[j], new[j]["duration"])
    assert new[1]["duration"] > before[1]["duration"] + 0.05, "segment 2 should be longer (key 3 later)"
    # A plain drag: the segment after key 3 keeps its length (the later keys move with it).
    assert abs(new[2]["duration"] - before[2]["duration"]) < 1e-6, (new[2]["duration"], before[2]["duration"])
    full = [{"fov": 60.0, "roll": 0.0, **k} for k in old]  # the editor writes the defaults out
    assert undone["keyframes"] == full, f"Ctrl+Z should undo the whole drag in one step: {[(i, k) for i, k in enumerate(undone['keyframes']) if k != old[i]]}"
    print(f"selection_test: segment 2 {before[1]['duration']:.3f} s -> pinned {new[1]['duration']:.3f} s")
print(f"selection_test {mode}: ok")
CHECK
