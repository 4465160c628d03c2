#pragma once
// Shared set-up of the editor model tests: a document from keys, an editor state holding it.
#include <utility>
#include <vector>

#include "campath/document.h"
#include "model/document_edits.h"
#include "model/editor_state.h"

namespace model_test {

// A document of `keys` (the first current) with default settings.
inline campath::Document documentOf(std::vector<campath::Keyframe> keys) {
    campath::Document d;
    d.keyframes = campath::KeyframeList(std::move(keys));
    return d;
}

// An automated editor state (no prompts, no config writes) with `document` opened untitled.
inline app::EditorState editorWith(campath::Document document) {
    app::EditorState s;
    s.automated = true;
    app::replaceDocument(s, std::move(document), "");
    return s;
}

}  // namespace model_test
