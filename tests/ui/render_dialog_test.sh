#!/usr/bin/env bash
# File > Render driven by keys under Xvfb: Ctrl+R opens the dialog (output: SCENE's folder/scene_frames),
# Enter starts the render on the main thread, the editor keeps drawing its progress modal, Escape
# cancels it: the frames written so far stay, no more appear, the editor still runs; Escape closes the
# dialog and Ctrl+Q quits.
# With SHOT set, a screenshot of the progress modal is written there (ffmpeg x11grab).
#   render_dialog_test.sh EDITOR SCENE [SHOT]
set -euo pipefail
editor=$1 scene=$2 shot=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
export XDG_CONFIG_HOME="$work/config"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2 shot=$3 here=$4
GUI_TEST_NAME=render_dialog_test
source "$here/../support/gui_driver.sh"
log() { gui_log "$@"; }
count() { find "$work/scene_frames" -name 'frame_*.png' 2>/dev/null | wc -l; }
gui_start "$editor" "$work/scene.json"
log "window is up"
xdotool mousemove 640 360
sleep 0.5
xdotool key ctrl+r
sleep 1.5
xdotool key Return
for i in $(seq 1 300); do [ "$(count)" -ge 3 ] && break; sleep 0.2; done
[ "$(count)" -ge 3 ] || { log "no frames were rendered"; cat "$work/editor.log"; exit 1; }
log "rendering: $(count) frames so far"
if [ -n "$shot" ]; then
  gui_capture "$shot"
  log "screenshot $shot"
fi
xdotool key Escape
sleep 2
n1=$(count)
sleep 2
n2=$(count)
log "after Cancel: $n1 frames, 2 s later $n2"
[ "$n1" = "$n2" ] || { log "frames kept coming after Cancel"; exit 1; }
kill -0 "$pid" 2>/dev/null || { log "the editor died"; cat "$work/editor.log"; exit 1; }
xdotool key Escape  # close the dialog (shortcuts wait while a modal is open)
sleep 1
gui_quit
echo "$n2" > "$work/frames_written"
log "the editor quit"
DRIVE
chmod +x "$work/drive.sh"
here=$(cd "$(dirname "$0")" && pwd)
timeout 240 "$here/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor" "$shot" "$here"
total=$(ls "$work"/scene_frames/frame_*.png | wc -l)
[ "$total" -ge 3 ] || { echo "render_dialog_test: only $total frames"; exit 1; }
echo "render_dialog_test: ok ($total frames kept after Cancel)"
