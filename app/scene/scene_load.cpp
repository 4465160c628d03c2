#include "scene/scene_load.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "scene/assimp_import.h"
#include "scene/gltf_reader.h"
#include "scene/ply_reader.h"
#include "scene/scene_placement.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using campath::Diagnostic;

SceneLoadResult failure(const std::string& path, Diagnostic::Code code, std::string message) {
    SceneLoadResult r;
    r.diagnostics.push_back(Diagnostic::atFile(code, path, std::move(message)));
    return r;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

std::string SceneLoadResult::errorText() const {
    const Diagnostic* e = campath::firstError(diagnostics);
    return e ? e->text() : std::string();
}

bool validSceneLoadOptions(const SceneLoadOptions& o, std::string* why) {
    const auto bad = [&](const char* message) {
        if (why) *why = message;
        return false;
    };
    if (!std::isfinite(o.scale) || !(o.scale > 0.0)) return bad("scale must be a finite number > 0");
    if (!std::isfinite(o.translate.x) || !std::isfinite(o.translate.y) || !std::isfinite(o.translate.z))
        return bad("translate must be finite");
    if (!(o.splatMinOpacity >= 0.0 && o.splatMinOpacity <= 1.0)) return bad("splatMinOpacity must be in [0, 1]");
    if (o.pointSize && !(std::isfinite(*o.pointSize) && *o.pointSize > 0.0f)) return bad("pointSize must be finite and > 0");
    return true;
}

SceneLoadResult loadScene(const std::string& path, const SceneLoadOptions& options, const SceneProgress& progress,
                          const std::atomic<bool>* cancel) {
    // Edge cases first: bad options, no path, nothing there, a directory or device, empty, too large.
    std::string why;
    if (!validSceneLoadOptions(options, &why)) return failure(path, Diagnostic::Code::Invalid, why);
    if (path.empty()) return failure(path, Diagnostic::Code::FileUnreadable, "no scene file given");
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) return failure(path, Diagnostic::Code::FileUnreadable, "no such file");
    if (fs::is_directory(status)) return failure(path, Diagnostic::Code::NotARegularFile, "is a directory, not a model file");
    if (!fs::is_regular_file(status)) return failure(path, Diagnostic::Code::NotARegularFile, "is not a regular file");
    const std::uintmax_t bytes = fs::file_size(path, ec);
    if (ec) return failure(path, Diagnostic::Code::FileUnreadable, "cannot read its size: " + ec.message());
    if (bytes == 0) return failure(path, Diagnostic::Code::Invalid, "is empty (0 bytes)");
    if (bytes > options.maxFileBytes)
        return failure(path, Diagnostic::Code::FileTooLarge,
                       "is " + std::to_string(bytes) + " bytes, over the limit of " + std::to_string(options.maxFileBytes));

    const glm::dmat4 placement = placementMatrix(options);
    SceneLoadResult result;
    bool cancelled = false;
    std::vector<std::string> warnings;
    std::optional<SceneModel> model;

    const std::string ext = lowerExtension(path);
    std::optional<PlyHeader> ply;
    if (ext == ".ply") {
        ply = readPlyHeader(path, &why);
        if (!ply) return failure(path, Diagnostic::Code::Invalid, why);
        if (!plyBodyCanHold(*ply, bytes - std::min<std::uintmax_t>(bytes, ply->headerBytes), &why))
            return failure(path, Diagnostic::Code::Invalid, why);
    }
    if (ply && !ply->hasFaces()) {
        // A point cloud or splats: our streaming reader (Assimp reads no splat fields).
        PlyPointOptions po;
        po.splatMinOpacity = options.splatMinOpacity;
        po.maxPoints = options.maxPoints;
        po.keepGaussians = options.keepSplatGaussians;
        auto points = readPlyPoints(path, *ply, bytes, po, progress, cancel, &cancelled, &why);
        if (points) {
            model.emplace();
            model->points = std::move(points->points);
            model->splats = points->splats;
            model->droppedSplats = points->dropped;
            model->gaussians = std::move(points->gaussians);
            model->bounds = placePoints(model->points, placement);
            placeSplats(model->gaussians, placement);
        }
    } else if (ext == ".gltf" || ext == ".glb") {
        // Our own glTF reader: Assimp 5.2 takes ~3 s for 1M triangles and drops out-of-range faces.
        model = readGltf(path, placement, options, progress, cancel, &cancelled, &why, &warnings);
    } else {
        if (!ply && !assimpReadsExtension(path))
            return failure(path, Diagnostic::Code::Invalid,
                           ext.empty() ? "has no extension: cannot tell its format" : "format '" + ext + "' is not supported");
        model = importWithAssimp(path, placement, options, progress, cancel, &cancelled, &why, &warnings);
    }
    if (cancelled) {
        result.cancelled = true;
        return result;
    }
    if (!model) return failure(path, Diagnostic::Code::Invalid, why);
    model->file = path;
    if (options.pointSize) model->points.pointSize = options.pointSize;
    for (std::string& w : warnings) {
        Diagnostic d = Diagnostic::atFile(Diagnostic::Code::Invalid, path, std::move(w));
        d.severity = Diagnostic::Severity::Warning;
        if (d.message.rfind("texture", 0) == 0) d.code = Diagnostic::Code::FileUnreadable;
        result.diagnostics.push_back(std::move(d));
    }
    result.model = std::move(model);
    return result;
}

}  // namespace app
