#!/usr/bin/env bash
# scene_open_test.sh EDITOR TOOL: the real editor under Xvfb, driven with xdotool as a person would:
# Scene > Open scene..., type the path of a generated cube.glb, Enter; Ctrl+S saves the document with
# "scene": {"file": "cube.glb"}; Ctrl+Z undoes it and Ctrl+S saves it without a scene; Ctrl+Q quits.
set -euo pipefail
editor=$1 tool=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$tool" write "$work" > /dev/null
export XDG_CONFIG_HOME="$work/config" XDG_STATE_HOME="$work/state"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2
log() { echo "scene_open_test: $*"; }
"$editor" "$work/plain.json" > "$work/editor.log" 2>&1 &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT
timeout 60 xdotool search --sync --name 'camera-editor' > /dev/null
sleep 2
# saved_scene: what the saved plain.json names as its scene ("none" without one).
saved_scene() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d.get("scene", {}).get("file", "none"))' "$work/plain.json"; }
save_and_wait() {  # Ctrl+S (again every 5 s: a loaded machine may still be loading), until the file names $1
  for _ in $(seq 1 8); do
    xdotool key ctrl+s
    for _ in $(seq 1 25); do [ "$(saved_scene)" = "$1" ] && return 0; sleep 0.2; done
  done
  log "after Ctrl+S the document names '$(saved_scene)', expected '$1'"; cat "$work/editor.log"; exit 1
}
xdotool mousemove 215 10 click 1      # the Scene menu
sleep 3
xdotool mousemove 240 33 click 1      # its first item, Open scene...
sleep 4
xdotool key ctrl+a
xdotool type --delay 20 "$work/cube.glb"
xdotool key Return
log "opened $work/cube.glb from the Scene menu"
sleep 2
save_and_wait cube.glb
log "saved with the scene"
xdotool key ctrl+z
sleep 2
save_and_wait none
log "undone and saved without it"
xdotool key ctrl+q
for _ in $(seq 1 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
if kill -0 "$pid" 2>/dev/null; then log "the editor did not quit"; exit 1; fi
trap - EXIT
wait "$pid" || { log "the editor exited with an error"; cat "$work/editor.log"; exit 1; }
log "passed"
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$(dirname "$0")/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor"
