#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_model.h"

namespace app {

// The scalar types a PLY property can have (both the old and the sized names are read).
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

// One property of an element: a scalar, or a list (count of `countType`, then items of `type`).
struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool isList = false;
    PlyType countType = PlyType::UInt8;  // lists only
};

// One element ("vertex", "face", ...) and how many records the header says follow.
struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

// A parsed PLY header. headerBytes: where the body starts (just after "end_header" and its newline).
struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    std::size_t headerBytes = 0;

    // The element called `name`, or nullptr.
    const PlyElement* element(const std::string& name) const;
    // True when a "face" or "tristrips" element has records: a mesh for Assimp, not a point cloud.
    bool hasFaces() const;
    // True when the vertex element has f_dc_0..2: a 3D Gaussian Splatting file.
    bool isSplat() const;
};

// The largest header read: files whose "end_header" comes later are refused (64 KiB).
inline constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;
// The most properties one element may declare.
inline constexpr std::size_t kMaxPlyProperties = 1024;

// Parses the header at the start of `text` (the file's first bytes, at most kMaxPlyHeaderBytes are
// looked at). Returns nullopt and sets `error` (one phrase, no file name) when it is not a PLY
// header, is malformed, or ends beyond kMaxPlyHeaderBytes.
std::optional<PlyHeader> parsePlyHeader(const std::string& text, std::string* error);

// Reads the header of the file at `path`; nullopt and `error` when unreadable or malformed.
std::optional<PlyHeader> readPlyHeader(const std::string& path, std::string* error);

// True when a body of `bodyBytes` bytes can hold every record the header claims, counting the
// least each record can take (binary: its scalars and list counts; ASCII: two bytes a value).
// Checked before a PLY mesh goes to Assimp, which would allocate what the header says. Else
// false and `error` names the element.
bool plyBodyCanHold(const PlyHeader& header, std::uint64_t bodyBytes, std::string* error);

// How readPlyPoints reads the vertices.
struct PlyPointOptions {
    double splatMinOpacity = 0.05;      // splats with sigmoid(opacity) below are dropped; [0, 1]
    std::size_t maxPoints = 100'000'000;
    bool keepGaussians = true;          // splats: also keep scale, rotation, opacity and SH (SceneSplats)
};

// What readPlyPoints produced.
struct PlyPoints {
    ScenePoints points;           // colours: red/green/blue[/alpha] (uchar, ushort or float in [0, 1]);
                                  // splats: clamp(0.5 + 0.2820948 * f_dc), alpha sigmoid(opacity);
                                  // none: white
    bool splats = false;
    SceneSplats gaussians;        // splats with keepGaussians: the kept splats' Gaussians, parallel to
                                  // points (a file without scale_* / rot_* gets isotropic, unrotated
                                  // splats of exp(-4) units; without f_rest_* degree 0)
    std::size_t dropped = 0;      // splats under the opacity threshold
};

// Reads the vertex element of the PLY file at `path` (already parsed into `header`) as points,
// streaming it in blocks of a few MiB (memory: the points, never the file). The body size the
// header implies is checked against `fileBytes` before anything is allocated. Returns nullopt
// and sets `error` (one phrase) on a short or malformed body, non-finite positions, a list
// property in the vertex element or before it (binary), too many points; sets *cancelled and
// returns nullopt when *cancel becomes true. `progress` gets the fraction of the file read.
std::optional<PlyPoints> readPlyPoints(const std::string& path, const PlyHeader& header, std::uint64_t fileBytes,
                                       const PlyPointOptions& options, const std::function<void(double)>& progress,
                                       const std::atomic<bool>* cancel, bool* cancelled, std::string* error);

}  // namespace app
