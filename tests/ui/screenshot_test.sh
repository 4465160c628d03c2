#!/usr/bin/env bash
# Screenshot test: render SCENE under Xvfb with --screenshot and check the picture is not blank and
# shows the path colour (255,140,0) inside the viewport (the upper left of the default layout).
#   screenshot_test.sh EDITOR PNG_CHECK SCENE OUT.png
set -euo pipefail
editor=$1 checker=$2 scene=$3 out=$4
rm -f "$out"
export XDG_CONFIG_HOME=$(mktemp -d)
trap 'rm -rf "$XDG_CONFIG_HOME"' EXIT
timeout 120 "$(dirname "$0")/../support/with_xvfb.sh" "$editor" --screenshot "$out" --frames 3 --overview "$scene"
test -s "$out"
"$checker" "$out" --colour 255,140,0 --tolerance 14 --min-pixels 300 --min-colours 200 --region 0,0.08,0.72,0.66
