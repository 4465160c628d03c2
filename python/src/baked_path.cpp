#include "baked_path.h"

#include <utility>

#include "campath/document_validation.h"
#include "diagnostic_error.h"

namespace campath_python {

BakedPath::BakedPath(campath::Document doc) : document(std::move(doc)) {
    raiseDiagnostics(campath::validateDocument(document));
    path.rebuild(document);
    raiseDiagnostics(path.diagnostics());
}

void BakedPath::updateKeyframe(std::size_t k, const campath::Keyframe& key) {
    campath::Document single;
    single.keyframes = campath::KeyframeList({key});
    campath::Diagnostics found = campath::validateDocument(single);
    for (campath::Diagnostic& d : found)
        if (d.keyframe) d.keyframe = k;
    raiseDiagnostics(found);

    const campath::Keyframe previous = document.keyframes[k];
    document.keyframes.set(k, key);
    path.updateKeyframe(document, k);
    // A segment next to key k may now never arrive: then the whole path's first error (its
    // message and place; O(n), on this error only) is raised with the path as it was.
    for (std::size_t s = k == 0 ? 0 : k - 1; s <= k && s < path.segmentCount(); ++s) {
        if (!path.segment(s).neverArrives) continue;
        const DiagnosticError error(*campath::firstError(path.diagnostics()));
        document.keyframes.set(k, previous);
        path.updateKeyframe(document, k);
        throw error;
    }
}

}  // namespace campath_python
