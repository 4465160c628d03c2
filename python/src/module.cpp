// The Python module campath: scene files, the baked camera path and its exports, over the C++
// libraries campath::campath and campath::export.
#include "bindings.h"
#include "diagnostic_error.h"

PYBIND11_MODULE(campath, m) {
    m.doc() =
        "Keyframed camera paths: read and write scene files (load, parse, Document.save), bake a\n"
        "path (Path) and evaluate, sample or export it. Bad input raises campath.Error.";
    m.attr("__version__") = CAMPATH_PYTHON_VERSION;
    campath_python::bindError(m);
    campath_python::bindKeyframe(m);
    campath_python::bindSettings(m);
    campath_python::bindDocument(m);
    campath_python::bindPath(m);
    campath_python::bindExport(m);
}
