#include "model/loaded_document.h"

#include <utility>

namespace app {

LoadedDocument loadAndBake(const std::string& file) {
    LoadedDocument out;
    out.file = file;
    out.loaded = campath::loadSceneFile(file);
    // Refused (no document, or an error with one): nothing to bake; the caller reports it.
    if (!out.loaded.document || campath::hasErrors(out.loaded.diagnostics)) return out;
    out.path.rebuild(*out.loaded.document);
    return out;
}

}  // namespace app
