#!/usr/bin/env bash
# Autosave and recovery as a person would meet them: start the real editor on a copy of SCENE under
# Xvfb with a 1 s autosave interval, insert a keyframe (Ctrl+N), wait for the recovery copy, kill
# the editor with SIGKILL (a crash), start it again, accept the recovery prompt with Enter, check
# the title shows the original name with the unsaved mark, save (Ctrl+S), quit (Ctrl+Q), and check:
# the saved file has one keyframe more, and no recovery file is left.
#   recovery_test.sh EDITOR SCENE
set -euo pipefail
editor=$1 scene=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$scene" "$work/scene.json"
cp "$scene" "$work/original.json"
export XDG_CONFIG_HOME="$work/config" XDG_STATE_HOME="$work/state"

cat > "$work/drive.sh" <<'DRIVE'
#!/usr/bin/env bash
set -euo pipefail
work=$1 editor=$2
state="$XDG_STATE_HOME/camera-editor"
log() { echo "recovery_test: $*"; }
fail() { log "FAIL: $*"; for f in "$work"/editor*.log; do echo "--- $f"; cat "$f"; done; exit 1; }
pid=
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null || true; }
trap cleanup EXIT

# --- first run: an edit, the recovery copy, a crash
"$editor" --autosave-seconds 1 "$work/scene.json" > "$work/editor1.log" 2>&1 &
pid=$!
timeout 60 xdotool search --sync --name 'camera-editor' > /dev/null
log "first editor is up (pid $pid)"
sleep 2
xdotool mousemove 300 250
sleep 0.4
# Fly a little first: Ctrl+N at key 1's own pose (where the editor opens) is refused.
xdotool keydown w; sleep 0.6; xdotool keyup w; sleep 0.5
xdotool key ctrl+n
log "pressed Ctrl+N"
copy=
for i in $(seq 1 150); do
  copy=$(ls "$state"/recovery-*.json 2>/dev/null | grep -v '\.info\.json$' | head -1 || true)
  [ -n "$copy" ] && [ -e "${copy%.json}.info.json" ] && break
  copy=
  sleep 0.2
done
[ -n "$copy" ] || fail "no recovery copy in $state after Ctrl+N"
log "recovery copy $(basename "$copy"): $(cat "${copy%.json}.info.json" | tr -d '\n ')"
grep -q "\"original\": \"$work/scene.json\"" "${copy%.json}.info.json" || fail "the sidecar does not name scene.json"
kill -KILL "$pid"
wait "$pid" 2>/dev/null || true
pid=
log "killed the editor with SIGKILL"
cmp -s "$work/scene.json" "$work/original.json" || fail "scene.json changed before any save"

# --- second run: the prompt, Restore with Enter, save, quit
"$editor" --autosave-seconds 1 "$work/scene.json" > "$work/editor2.log" 2>&1 &
pid=$!
timeout 60 xdotool search --sync --name 'camera-editor' > /dev/null
log "second editor is up (pid $pid)"
sleep 2
xdotool key Return
log "pressed Enter (Restore)"
timeout 20 xdotool search --sync --name '^scene\.json \* - camera-editor$' > /dev/null ||
  fail "the title does not show scene.json with the unsaved mark after Restore"
log "title: $(xdotool search --name 'camera-editor' getwindowname | head -1)"
[ ! -e "$copy" ] || fail "the crashed editor's copy was not taken over"
xdotool key ctrl+s
for i in $(seq 1 100); do
  cmp -s "$work/scene.json" "$work/original.json" || break
  sleep 0.2
done
sleep 0.5
log "pressed Ctrl+S"
xdotool key ctrl+q
for i in $(seq 1 150); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.2
done
kill -0 "$pid" 2>/dev/null && fail "the editor did not quit on Ctrl+Q"
wait "$pid" || fail "the editor exited with an error"
pid=
log "the editor quit"
left=$(ls -A "$state" 2>/dev/null || true)
[ -z "$left" ] || fail "recovery files left after a clean exit: $left"
DRIVE
chmod +x "$work/drive.sh"
timeout 240 "$(dirname "$0")/../support/with_xvfb.sh" "$work/drive.sh" "$work" "$editor"

python3 - "$work/original.json" "$work/scene.json" <<'CHECK'
import json, sys
old = json.load(open(sys.argv[1]))["keyframes"]
new = json.load(open(sys.argv[2]))["keyframes"]
assert len(new) == len(old) + 1, f"expected {len(old) + 1} keyframes after restore and save, found {len(new)}"
assert new[0] == old[0] and new[2:] == old[1:], "the restored document is not the old one plus the new key 2"
print(f"recovery_test: ok ({len(old)} -> {len(new)} keyframes; new key 2 at {new[1]['position']})")
CHECK
