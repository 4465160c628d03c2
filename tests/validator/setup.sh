#!/usr/bin/env bash
# Installs the Khronos glTF validator (npm package gltf-validator, the version pinned in
# package.json) into tests/validator/node_modules, which git ignores. Idempotent: does nothing
# when that version is already there. Needs node and npm (on every machine of this project).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
want="$(node -p "require('$here/package.json').dependencies['gltf-validator']")"
have="$(node -p "try { require('$here/node_modules/gltf-validator/package.json').version } catch (e) { '' }")"
if [ "$have" = "$want" ]; then
  echo "validator setup: gltf-validator $have present"
  exit 0
fi
# flock: parallel ctest runs of several build folders share this node_modules.
exec 9>"${TMPDIR:-/tmp}/camera-editor-gltf-validator.lock"
flock 9
have="$(node -p "try { require('$here/node_modules/gltf-validator/package.json').version } catch (e) { '' }")"
if [ "$have" != "$want" ]; then
  # npm ci: exactly the versions and integrity hashes of package-lock.json.
  npm ci --prefix "$here" --no-audit --no-fund --loglevel=error
fi
echo "validator setup: installed gltf-validator $want"
