#!/usr/bin/env bash
# Frame-time benchmark: a 1,000-keyframe path at 1280x720 under Xvfb (Mesa llvmpipe).
# Prints the editor's figures; checks that --bench-frames ran and reported them. No timing
# assertion: speed targets are benchmarks (README), a loaded CI machine must not fail a test.
#   bench_test.sh EDITOR MAKE_SCENE OUT_FOLDER
set -euo pipefail
editor=$1 make_scene=$2 out=$3
"$make_scene" 1000 "$out/bench_1000.json"
export XDG_CONFIG_HOME=$(mktemp -d)
trap 'rm -rf "$XDG_CONFIG_HOME"' EXIT
result=$(timeout 240 "$(dirname "$0")/../support/with_xvfb.sh" "$editor" --bench-frames 300 --overview "$out/bench_1000.json")
echo "$result"
median=$(echo "$result" | sed -n 's/.*median \([0-9.]*\) ms.*/\1/p')
frames=$(echo "$result" | sed -n 's/^frames \([0-9]*\) .*/\1/p')
[ "$frames" = 300 ] && awk -v m="$median" 'BEGIN { exit !(m != "" && m > 0) }'
