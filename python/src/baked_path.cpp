#include "baked_path.h"

#include <utility>

#include "campath/document_validation.h"
#include "diagnostic_error.h"

namespace campath_python {
namespace {

// Raises the error of segment `index` from key `from` to key `to`, baked alone as a two-key path
// with `settings`, renumbered to `index` (called when that segment never arrives: the message is
// CameraPath's own).
void raiseSegment(const campath::PathSettings& settings, const campath::Keyframe& from, const campath::Keyframe& to,
                  std::size_t index) {
    campath::Document pair;
    pair.settings = settings;
    pair.keyframes = campath::KeyframeList({from, to});
    campath::Diagnostics found = campath::CameraPath(pair).diagnostics();
    for (campath::Diagnostic& d : found)
        if (d.segment) d.segment = index;
    raiseDiagnostics(found);
}

}  // namespace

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
    for (std::size_t s = k == 0 ? 0 : k - 1; s <= k && s < path.segmentCount(); ++s) {
        if (!path.segment(s).neverArrives) continue;
        const campath::Keyframe from = document.keyframes[s], to = document.keyframes[s + 1];
        document.keyframes.set(k, previous);
        path.updateKeyframe(document, k);
        raiseSegment(document.settings, from, to, s);
    }
}

}  // namespace campath_python
