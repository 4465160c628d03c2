#!/bin/bash
# A/B of the editor frame time: OLD and NEW camera-editor binaries run in alternation (old first)
# on make_scene paths of 1,000, 10,000 and 100,000 keys, idle and with --bench-edit velocity,
# each line with the load average at its start.
#   tests/bench/editor_frame_ab.sh OLD_BIN NEW_BIN MAKE_SCENE [FRAMES]
set -u
old=$1 new=$2 make_scene=$3 frames=${4:-120}
here=$(cd "$(dirname "$0")/.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for n in 1000 10000 100000; do
  "$make_scene" "$n" "$dir/k$n.json" || exit 1
  for mode in idle edit; do
    extra=()
    [ "$mode" = edit ] && extra=(--bench-edit velocity)
    for b in "$old" "$new"; do
      l=$(cut -d' ' -f1 /proc/loadavg)
      r=$(timeout 900 "$here/support/with_xvfb.sh" "$b" --bench-frames "$frames" "${extra[@]}" --overview "$dir/k$n.json" 2>&1 | tail -1)
      echo "$n $mode $b load=$l :: $r"
    done
  done
done
