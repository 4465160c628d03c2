#pragma once
#include "campath/keyframe_list.h"
#include "campath/path_settings.h"

namespace campath {

// What the user edits and a scene file stores: the keyframe list and the path settings.
struct Document {
    PathSettings settings;
    KeyframeList keyframes;

    friend bool operator==(const Document&, const Document&) = default;
};

}  // namespace campath
