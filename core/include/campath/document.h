#pragma once
#include "campath/keyframe_list.h"
#include <optional>

#include "campath/path_settings.h"
#include "campath/scene_reference.h"

namespace campath {

// What the user edits and a scene file stores: the keyframe list and the path settings, and the
// model the path is planned around (none: the built-in test scene).
struct Document {
    PathSettings settings;
    KeyframeList keyframes;
    std::optional<SceneReference> scene;

    friend bool operator==(const Document&, const Document&) = default;
};

}  // namespace campath
