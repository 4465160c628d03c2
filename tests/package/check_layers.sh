#!/usr/bin/env bash
# Fails when a file of a lower layer includes a header it must not: app/model and export/ are
# GUI-free and GL-free (no GL loader, GLFW or Dear ImGui), and app/model includes nothing from
# app/gfx, app/render, app/ui or app/cli. Prints every offending line.
set -uo pipefail
root=$1
status=0
check() {
  local what=$1 pattern=$2; shift 2
  local hits
  hits=$(grep -nE "^\s*#\s*include\s*[<\"]($pattern)" "$@" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "layer violation ($what):"
    echo "$hits"
    status=1
  fi
}
gui='epoxy/|glad/|GL/|GLFW/|imgui|implot|ImGuizmo|backends/'
check "GL/GLFW/ImGui in app/model" "$gui" -r "$root/app/model"
check "GL/GLFW/ImGui in export/" "$gui" -r "$root/export"
check "GL/GLFW/ImGui in core/" "$gui" -r "$root/core"
check "app/model reaches up a layer" 'ui/|gfx/|render/|cli/' -r "$root/app/model"
[ $status -eq 0 ] && echo "layers: app/model, export/ and core/ include no GL, GLFW, ImGui or higher-layer header"
exit $status
