#!/usr/bin/env bash
# Helpers for xdotool tests of the editor under tests/support/with_xvfb.sh (source it in the
# script that runs inside the X server). Expects $work (a scratch folder) and sets $pid, $wid.
#   gui_start EDITOR [ARGS...]  start the editor (on ARGS, e.g. a file), wait for its window
#   gui_capture OUT.png [CURSOR]  the whole 1280x720 screen as PNG (ffmpeg x11grab); CURSOR 0
#                               leaves the mouse cursor out
#   gui_browse PATH             type PATH into the file browser's focused path field, Enter
#   gui_save FILE               Ctrl+S and wait until FILE was rewritten
#   gui_wait_file FILE [S]      wait up to S seconds (default 30) until FILE exists; fails if not
#   gui_quit                    Ctrl+Q and wait for a clean exit (fails on a non-zero status)
#   gui_drag X0 Y0 X1 Y1 [STEPS] [MODS]  left drag in STEPS moves, with MODS (e.g. shift) held
gui_log() { echo "${GUI_TEST_NAME:-gui}: $*"; }
gui_start() {
  local editor=$1
  shift
  "$editor" "$@" > "$work/editor.log" 2>&1 &
  pid=$!
  trap 'kill "$pid" 2>/dev/null || true' EXIT
  wid=$(timeout 60 xdotool search --sync --name 'camera-editor' | head -1)
  sleep 2
}
gui_capture() {
  ffmpeg -loglevel error -y -f x11grab -draw_mouse "${2:-1}" -video_size 1280x720 -i "$DISPLAY" -frames:v 1 "$1"
}
gui_browse() { xdotool key ctrl+a; sleep 0.3; xdotool type --delay 20 "$1"; sleep 0.3; xdotool key Return; sleep 1.5; }
gui_save() {
  local before
  before=$(stat -c %Y.%s.%i "$1")
  xdotool key ctrl+s
  for _ in $(seq 1 100); do
    [ "$(stat -c %Y.%s.%i "$1")" != "$before" ] && break
    sleep 0.2
  done
  sleep 0.5
}
gui_wait_file() {
  local tries=$(( ${2:-30} * 5 ))
  for _ in $(seq 1 "$tries"); do [ -e "$1" ] && { sleep 0.3; return 0; }; sleep 0.2; done
  return 1
}
gui_quit() {
  xdotool key ctrl+q
  for _ in $(seq 1 150); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then gui_log "the editor did not quit on Ctrl+Q"; cat "$work/editor.log"; return 1; fi
  wait "$pid" || { gui_log "the editor exited with an error"; cat "$work/editor.log"; return 1; }
  trap - EXIT
}
gui_drag() {
  local x0=$1 y0=$2 x1=$3 y1=$4 steps=${5:-8} mods=${6:-}
  xdotool mousemove --window "$wid" "$x0" "$y0"; sleep 0.3
  [ -n "$mods" ] && xdotool keydown "$mods"
  xdotool mousedown 1; sleep 0.3
  for i in $(seq 1 "$steps"); do
    xdotool mousemove --window "$wid" $((x0 + (x1 - x0) * i / steps)) $((y0 + (y1 - y0) * i / steps)); sleep 0.15
  done
  sleep 0.3
  xdotool mouseup 1; sleep 0.3
  [ -n "$mods" ] && xdotool keyup "$mods"
  sleep 0.3
}
