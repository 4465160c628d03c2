#!/usr/bin/env bash
# Writes a real scanned model for trying the editor: the Stanford bunny (Stanford 3D Scanning
# Repository; the npm package `bunny` 1.0.1, marked public domain) as an ASCII PLY mesh.
# Nothing of it goes into this repository: the PLY is written outside it.
#   scripts/get-sample-model.sh OUT.ply        (needs npm and node)
set -euo pipefail
if [ $# -ne 1 ]; then
  echo "usage: $0 OUT.ply" >&2
  exit 2
fi
out=$1
command -v npm >/dev/null || { echo "$0: npm is needed (Debian: apt-get install npm)" >&2; exit 1; }
command -v node >/dev/null || { echo "$0: node is needed (Debian: apt-get install nodejs)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && npm pack --silent bunny@1.0.1 >/dev/null)
tar -xzf "$tmp"/bunny-1.0.1.tgz -C "$tmp"
# positions: [[x, y, z], ...] (y up), cells: [[a, b, c], ...] triangles.
node -e '
const fs = require("fs");
const b = require(process.argv[1]);
const lines = ["ply", "format ascii 1.0", "comment Stanford bunny (Stanford 3D Scanning Repository, npm bunny 1.0.1)",
  "element vertex " + b.positions.length, "property float x", "property float y", "property float z",
  "element face " + b.cells.length, "property list uchar int vertex_indices", "end_header"];
for (const p of b.positions) lines.push(p.join(" "));
for (const c of b.cells) lines.push(c.length + " " + c.join(" "));
fs.writeFileSync(process.argv[2], lines.join("\n") + "\n");
console.log(process.argv[2] + ": " + b.positions.length + " vertices, " + b.cells.length + " triangles");
' "$tmp/package/index.js" "$out"
