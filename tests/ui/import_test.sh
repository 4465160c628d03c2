#!/usr/bin/env bash
# File > Import driven by the mouse and keys under Xvfb: a nerfstudio camera_path.json of the demo
# (written by `camera-editor export`) is imported through File > Import and the file browser into
# the untitled editor; Ctrl+S (Save As) writes it: the demo's 10 keys. Ctrl+Z undoes the import in
# one step: Ctrl+S then saves the empty document from before over that file.
#   import_test.sh EDITOR DEMO_SCENE
set -euo pipefail
editor=$1 demo=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CONFIG_HOME="$work/config" XDG_STATE_HOME="$work/state"
"$editor" export "$demo" --format nerfstudio --fps 10 -o "$work/camera_path.json" 2>/dev/null

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 here=$3
GUI_TEST_NAME=import_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
gui_start "$editor"
saveAs() { xdotool mousemove 640 400; sleep 0.3; xdotool key ctrl+s; sleep 1.5; gui_browse "$1"; gui_wait_file "$1" || true; }
xdotool mousemove 20 10 click 1     # File
sleep 1
xdotool mousemove 40 168 click 1    # Import... (under New, Open..., Open recent, Open scene..., Save, Save As...)
sleep 1.5
gui_browse "$work/camera_path.json"
saveAs "$work/imported.json"
[ -f "$work/imported.json" ] || { log "Save As after the import wrote nothing"; cat "$work/editor.log"; exit 1; }
cp "$work/imported.json" "$work/first.json"
xdotool key ctrl+z
sleep 1
gui_save "$work/imported.json"
gui_quit
DRIVE
chmod +x "$work/drive.sh"
here=$(cd "$(dirname "$0")" && pwd)
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$here"
keys() { python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["keyframes"]))' "$1"; }
n=$(keys "$work/first.json") u=$(keys "$work/imported.json")
[ "$n" = 10 ] || { echo "import_test: the import gave $n keys, not the demo's 10"; exit 1; }
[ "$u" = 0 ] || { echo "import_test: after Ctrl+Z the document has $u keys, not the empty one's 0"; exit 1; }
grep -q '"tangentMode": "catmullRom"' "$work/first.json" || { echo "import_test: not the imported settings"; exit 1; }
echo "import_test: ok (10 keys imported, Ctrl+Z back to the empty document)"
