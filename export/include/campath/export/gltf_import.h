#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "campath/diagnostic.h"
#include "campath/export/keyframe_fit.h"

namespace campath {

// The poses of a glTF 2.0 camera animation (.gltf JSON or .glb) sampled densely, for the fit:
// - the camera: the node named `camera` (or whose camera is named so); "" the first node with a
//   perspective camera that the animation moves (itself or a parent);
// - the animation: the first one with a channel on that node, a parent of it, or its yfov;
// - translation/rotation/scale channels (STEP, LINEAR, CUBICSPLINE; float accessors), composed
//   with every parent's transform (static TRS or matrix, or animated); the camera's yfov through
//   KHR_animation_pointer "/cameras/C/perspective/yfov" when present, else its static yfov;
// - sampled at every key time of those channels and between them at least every 1/60 s (in all
//   at most kMaxImportSamples); the camera looks down its local -Z with +Y up.
// Buffers: the GLB BIN chunk, base64 data: URIs, or files relative to `baseDir` (regular files
// within kMaxImportFileBytes). Every index, count, offset and length is checked against what it
// points into before anything is read or allocated; errors placed as "nodes[2].rotation",
// "accessors[5].count", "animations[0].channels[1].sampler".
Diagnostics readGltfCameraAnimation(std::string_view bytes, const std::string& baseDir, const std::string& camera,
                                    std::vector<PoseSample>& out);

}  // namespace campath
