#!/usr/bin/env bash
# scene_view_test.sh EDITOR TOOL WORK: the user's scene as --screenshot and `render` draw it, under
# the display the caller set up (tests/support/with_xvfb.sh). Files from `TOOL write`; pixels
# checked with `TOOL dominant` (see scene_view_tool.cpp). Every failed check is printed; exit 1.
set -u
editor=$1 tool=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$tool" write "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# shot NAME DOC [ARGS...]: a look-through screenshot at t = 0; sets cx cy (viewport centre) and vh.
shot() {
  local name=$1 doc=$2; shift 2
  out=$("$editor" --screenshot "$work/$name.png" --look-through --time 0 "$@" "$doc" 2>"$work/$name.err")
  status=$?
  read -r _ vx vy vw vhh <<<"$(grep '^viewport' <<<"$out")"
  cx=$(printf '%.0f' "$(echo "$vx + $vw / 2" | bc -l)")
  cy=$(printf '%.0f' "$(echo "$vy + $vhh / 2" | bc -l)")
  vh=$(printf '%.0f' "$vhh")
}
expect() {  # expect yes|no FILE X Y CHANNEL FRACTION: the square around (X, Y) is (not) mostly CHANNEL
  local want=$1; shift
  if "$tool" dominant "$1" "$2" "$3" 8 "$4" "$5"; then [ "$want" = yes ] || fail "$1 ($2,$3) should not be $4"
  else [ "$want" = no ] || fail "$1 ($2,$3) should be $4"; fi
}

shot cube "$work/cube.json"
[ "$status" = 0 ] || fail "cube screenshot exit $status: $(cat "$work/cube.err")"
expect yes "$work/cube.png" "$cx" "$cy" r 0.9
expect no "$work/cube.png" "$cx" $((cy - vh * 3 / 8)) r 0.1   # above the cube: sky

shot plain "$work/plain.json"
expect no "$work/plain.png" "$cx" "$cy" r 0.5                 # the test scene has no red cube there

shot override "$work/plain.json" --scene "$work/cube.glb"
expect yes "$work/override.png" "$cx" "$cy" r 0.9

shot points "$work/points.json"
[ "$status" = 0 ] || fail "points screenshot exit $status"
expect yes "$work/points.png" "$cx" "$cy" g 0.6
expect no "$work/points.png" "$cx" "$cy" r 0.1

shot missing "$work/missing.json"
[ "$status" = 0 ] || fail "a missing scene must not refuse the document (exit $status)"
grep -q "warning: .*nothing.glb" "$work/missing.err" || fail "no warning naming nothing.glb: $(cat "$work/missing.err")"
expect no "$work/missing.png" "$cx" "$cy" r 0.5

shot zup "$work/zup.json"   # +Z up: the cube lies with its top at y = 1, the view's centre line
expect yes "$work/zup.png" "$cx" $((cy + vh / 9)) r 0.9
expect no "$work/zup.png" "$cx" $((cy - vh / 9)) r 0.1

# render: the same scene in the frames (320x180: the centre is 160,90).
"$editor" render "$work/cube.json" --fps 2 --size 320x180 -o "$work/cube-frames" 2>"$work/render-cube.err" ||
  fail "render cube: $(cat "$work/render-cube.err")"
n=$(ls "$work/cube-frames" 2>/dev/null | grep -c '^frame_.*\.png$')
[ "$n" -ge 2 ] || fail "render cube wrote $n frames"
for f in "$work"/cube-frames/frame_*.png; do expect yes "$f" 160 90 r 0.9; done
"$editor" render "$work/plain.json" --scene "$work/points.ply" --fps 2 --size 320x180 -o "$work/points-frames" \
  2>"$work/render-points.err" || fail "render --scene points: $(cat "$work/render-points.err")"
expect yes "$work/points-frames/frame_000000.png" 160 90 g 0.6
"$editor" render "$work/missing.json" --fps 2 --size 320x180 -o "$work/missing-frames" 2>"$work/render-missing.err" ||
  fail "render of a document with a missing scene must still render"
grep -q "warning: .*nothing.glb" "$work/render-missing.err" || fail "render: no warning naming nothing.glb"

[ $failures = 0 ] && echo "scene view: all checks passed" && exit 0
echo "scene view: $failures check(s) failed"
exit 1
