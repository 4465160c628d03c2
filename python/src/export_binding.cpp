// campath.export: bake and write a path as glTF, nerfstudio, CSV or Nuke .chan (campath/export/export_path.h).
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "baked_path.h"
#include "bindings.h"
#include "diagnostic_error.h"

#include "campath/export/export_path.h"
#include "campath/frame_sampling.h"

namespace py = pybind11;

namespace campath_python {
namespace {

using campath::Diagnostic;

// campath.Error about the argument `field` of export.
DiagnosticError argumentError(Diagnostic::Code code, const char* field, std::string message) {
    return DiagnosticError(Diagnostic::atField(Diagnostic::Severity::Error, code, field, std::move(message)));
}

// Bakes `source` (a Document) or takes it (a Path), checks the options, and exports; returns the
// number of frames written.
std::size_t exportSource(const py::object& source, const std::filesystem::path& out, const std::string& format,
                         double fps, std::pair<int, int> size) {
    const std::optional<campath::ExportFormat> parsed = campath::parseExportFormat(format);
    if (!parsed)
        throw argumentError(Diagnostic::Code::UnknownValue, "format",
                            "unknown value \"" + format + "\" (expected one of \"gltf\", \"nerfstudio\", \"csv\", \"chan\")");
    const auto [width, height] = size;
    if (width < 1 || height < 1 || width > campath::kMaxExportImageSide || height > campath::kMaxExportImageSide)
        throw argumentError(Diagnostic::Code::OutOfRange, "size", "must be between (1, 1) and (65536, 65536) pixels");
    if (!(std::isfinite(fps) && fps > 0.0)) throw argumentError(Diagnostic::Code::OutOfRange, "fps", "must be a finite number > 0");

    const BakedPath* baked = nullptr;
    std::optional<BakedPath> fromDocument;
    if (py::isinstance<BakedPath>(source)) {
        baked = &source.cast<const BakedPath&>();
    } else if (py::isinstance<campath::Document>(source)) {
        fromDocument.emplace(source.cast<campath::Document>());
        baked = &*fromDocument;
    } else {
        throw py::type_error("export: document_or_path must be a campath.Document or campath.Path");
    }
    if (!campath::estimatedFrameCount(baked->path, fps))
        throw argumentError(Diagnostic::Code::TooMany, "fps",
                            "too many frames: " + std::to_string(baked->path.duration()) + " s at " + std::to_string(fps) +
                                " fps exceeds " + std::to_string(campath::kMaxExportFrames) + " frames");

    const campath::ExportOptions options{*parsed, fps, width, height};
    const campath::ExportResult result = campath::exportPath(baked->path, options, out.string());
    if (!result.ok) raiseOSError(result.message);
    return result.frames;
}

}  // namespace

void bindExport(py::module_& m) {
    m.def("export", &exportSource, py::arg("document_or_path"), py::arg("out"), py::arg("format") = "gltf", py::arg("fps") = 30.0,
          py::arg("size") = std::pair<int, int>{1920, 1080},
          "Bakes document_or_path (a Document, checked like Path(document), or a Path) at fps frames per second\n"
          "and writes out in format: \"gltf\" (.glb when out ends with .glb, else .gltf text with an\n"
          "embedded buffer) or \"csv\" at the frames of Path.sample, \"nerfstudio\" (camera_path.json,\n"
          "timed as nerfstudio's viewer writes it) or \"chan\" (Nuke .chan, whole frames).\n"
          "size (width, height) in pixels, each in [1, 65536], gives the camera's aspect ratio.\n"
          "Written atomically (no partial file). Returns the number of frames. Bad arguments raise\n"
          "campath.Error (field \"format\", \"size\" or \"fps\"); a failed write raises OSError.");
}

}  // namespace campath_python
