#pragma once
#include <cstddef>
#include <optional>

#include "campath/camera_path.h"
#include "campath/document.h"
#include "campath/keyframe.h"

namespace app {

// A key that Insert puts on the path, and where it goes.
struct PathInsertion {
    std::size_t segment = 0;  // the segment it splits (from key `segment` to the next)
    std::size_t index = 0;    // its index once inserted (segment + 1)
    // Halfway in time along the segment: position and look-at of the path's pose there (so the
    // view direction is the path's), speed as velocity, fov and roll; tangent length half the
    // curve's parametric speed |C'(u)| there (de Casteljau's split of a cubic); hold 0. A pinned
    // duration of the split segment is shared: half stays on key `segment`, half on the new key.
    campath::Keyframe key;
    // Key `segment` with its pinned duration halved (equal to the document's key when not pinned).
    campath::Keyframe before;
};

// Insert on the path: split the segment after the current key (for the last key of an open path,
// the segment before it) halfway in time; a segment that takes no time (length 0, never arrives)
// is split at curve parameter 0.5 with the keys' values averaged. nullopt with fewer than 2 keys.
// `path` must be the bake of `document`.
std::optional<PathInsertion> keyframeOnPath(const campath::Document& document, const campath::CameraPath& path);

}  // namespace app
