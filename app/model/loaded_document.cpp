#include "model/loaded_document.h"

#include <utility>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace app {

LoadedDocument loadAndBake(const std::string& file) {
    LoadedDocument out;
    out.file = file;
    out.loaded = campath::loadSceneFile(file);
    // Refused (no document, or an error with one): nothing to bake; the caller reports it.
    if (!out.loaded.document || campath::hasErrors(out.loaded.diagnostics)) return out;
    out.path.rebuild(*out.loaded.document);
#if defined(__GLIBC__)
    // The parse's and the bake's freed scratch (the text, a sanitised copy of the keys: ~10 MB at
    // 100,000 keys) sits in this thread's malloc arena, which no other thread reuses: hand it back.
    malloc_trim(0);
#endif
    return out;
}

}  // namespace app
