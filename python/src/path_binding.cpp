// campath.Path: a baked camera path (campath/camera_path.h), its poses and segments, and sample,
// the frames of `camera-editor sample` as NumPy arrays (campath/frame_sampling.h).
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "baked_path.h"
#include "bindings.h"
#include "diagnostic_error.h"
#include "vec3_caster.h"

#include "campath/camera_path.h"
#include "campath/frame_sampling.h"

namespace py = pybind11;

namespace campath_python {
namespace {

using campath::CameraPose;
using campath::SegmentInfo;

// `fps` checked for sampling `path`: finite, > 0, and at most kMaxExportFrames frames; else
// campath.Error with field "fps".
void checkFps(const campath::CameraPath& path, double fps) {
    using campath::Diagnostic;
    if (!(std::isfinite(fps) && fps > 0.0))
        throw DiagnosticError(Diagnostic::atField(Diagnostic::Severity::Error, Diagnostic::Code::OutOfRange, "fps",
                                                  "must be a finite number > 0"));
    if (!campath::estimatedFrameCount(path, fps))
        throw DiagnosticError(Diagnostic::atField(Diagnostic::Severity::Error, Diagnostic::Code::TooMany, "fps",
                                                  "too many frames: " + std::to_string(path.duration()) + " s at " +
                                                      std::to_string(fps) + " fps exceeds " +
                                                      std::to_string(campath::kMaxExportFrames) + " frames"));
}

// Writes v to row i of an (n, 3) C-contiguous array.
void putRow(double* rows, std::size_t i, const glm::dvec3& v) {
    rows[3 * i] = v.x;
    rows[3 * i + 1] = v.y;
    rows[3 * i + 2] = v.z;
}

// The poses at the frame times of `camera-editor sample` (campath::frameTimes) as a dict of
// arrays, filled in C++. All six are C-contiguous views into one block of 14 n doubles: one
// allocation, which the C allocator reuses from call to call (six separate ones are returned to
// the system and page-faulted in again each time, which made sampling 4x slower than in C++).
py::dict sample(const BakedPath& baked, double fps) {
    checkFps(baked.path, fps);
    const std::vector<double> times = campath::frameTimes(baked.path, fps);
    const auto n = static_cast<py::ssize_t>(times.size());
    py::array_t<double> block(14 * n);
    double* const timeOut = block.mutable_data();
    double* const positionOut = timeOut + n;
    double* const lookAtOut = positionOut + 3 * n;
    double* const forwardOut = lookAtOut + 3 * n;
    double* const upOut = forwardOut + 3 * n;
    double* const fovOut = upOut + 3 * n;
    // The GIL stays held: another thread's update_keyframe cannot change the path meanwhile.
    for (std::size_t i = 0; i < times.size(); ++i) {
        const CameraPose pose = baked.path.evaluate(times[i]);
        timeOut[i] = times[i];
        putRow(positionOut, i, pose.position);
        putRow(lookAtOut, i, pose.lookAt);
        putRow(forwardOut, i, pose.frame.forward);
        putRow(upOut, i, pose.frame.up);
        fovOut[i] = pose.fov;
    }
    const auto column = [&](double* data) { return py::array_t<double>({n}, data, block); };
    const auto rows = [&](double* data) { return py::array_t<double>({n, py::ssize_t{3}}, data, block); };
    py::dict out;
    out["time"] = column(timeOut);
    out["position"] = rows(positionOut);
    out["look_at"] = rows(lookAtOut);
    out["forward"] = rows(forwardOut);
    out["up"] = rows(upOut);
    out["fov"] = column(fovOut);
    return out;
}

void bindPose(py::module_& m) {
    py::class_<CameraPose>(m, "Pose", "The camera at one moment of the animation (Path.evaluate).")
        .def_readonly("position", &CameraPose::position, "Camera position (scene units).")
        .def_readonly("look_at", &CameraPose::lookAt,
                      "position + look distance * forward: the interpolated center of interest (scene units).")
        .def_property_readonly("forward", [](const CameraPose& p) { return p.frame.forward; },
                               "Unit view direction.")
        .def_property_readonly("up", [](const CameraPose& p) { return p.frame.up; }, "Unit up: the top of the image.")
        .def_property_readonly("right", [](const CameraPose& p) { return p.frame.right; },
                               "Unit right = cross(forward, up).")
        .def_readonly("fov", &CameraPose::fov, "Vertical field of view (degrees), interpolated linearly in u.")
        .def_readonly("roll", &CameraPose::roll, "Roll (degrees), interpolated linearly in u.")
        .def_readonly("speed", &CameraPose::speed,
                      "Speed of the camera along the path (scene units per second) from the speed profile.")
        .def_readonly("segment", &CameraPose::segment, "Segment index (0 for paths of < 2 keys).")
        .def_readonly("u", &CameraPose::u, "Curve parameter in [0, 1] within the segment.")
        .def("__repr__", [](const py::object& self) {
            std::string out = "Pose(";
            const char* names[] = {"position", "look_at", "forward", "up", "fov", "roll", "speed"};
            for (const char* name : names)
                out += std::string(name) + "=" + std::string(py::repr(self.attr(name))) + (name == names[6] ? ")" : ", ");
            return out;
        });
}

void bindSegment(py::module_& m) {
    py::class_<SegmentInfo>(m, "Segment", "Baked facts about one segment (from key i to key i + 1).")
        .def_readonly("length", &SegmentInfo::length, "Arc length L_i (scene units).")
        .def_readonly("duration", &SegmentInfo::duration,
                      "T_i = L_i / mean speed (seconds); 0 when L_i == 0 or both speeds are 0.")
        .def_readonly("start_time", &SegmentInfo::startTime, "Time the camera passes key i (seconds).")
        .def_readonly("view_turn_degrees", &SegmentInfo::viewTurnDegrees, "Angle between the view directions at both keys.")
        .def("__repr__", [](const SegmentInfo& s) {
            return "Segment(length=" + std::string(py::repr(py::float_(s.length))) +
                   ", duration=" + std::string(py::repr(py::float_(s.duration))) +
                   ", start_time=" + std::string(py::repr(py::float_(s.startTime))) + ")";
        });
}

}  // namespace

void bindPath(py::module_& m) {
    bindPose(m);
    bindSegment(m);
    py::class_<BakedPath>(m, "Path",
                          "A baked camera path: made from a copy of a Document (later changes to the document do\n"
                          "not reach it), evaluated in O(log n). n keyframes give n - 1 segments; 0 keys is an\n"
                          "empty path, 1 key a still camera of duration 0. Time t is clamped to [0, duration].")
        .def(py::init<campath::Document>(), py::arg("document"),
             "Checks and bakes the document: a bad value or a segment whose camera never arrives (both\n"
             "keys' velocity 0) raises campath.Error; an ambiguous view turn is a UserWarning.")
        .def_property_readonly("duration", [](const BakedPath& p) { return p.path.duration(); },
                               "Total duration in seconds (0 for fewer than 2 keys).")
        .def_property_readonly(
            "segments",
            [](const BakedPath& p) {
                std::vector<SegmentInfo> out;
                out.reserve(p.path.segmentCount());
                for (std::size_t i = 0; i < p.path.segmentCount(); ++i) out.push_back(p.path.segment(i));
                return out;
            },
            "The segments' facts, a list of Segment (n - 1 for n keys).")
        .def_property_readonly("document", [](const BakedPath& p) { return p.document; },
                               "A copy of the document the path is baked from (with update_keyframe's changes).")
        .def("evaluate", [](const BakedPath& p, double t) { return p.path.evaluate(t); }, py::arg("t"),
             "The pose at time t (seconds, clamped to [0, duration]).")
        .def(
            "solved_velocity",
            [](const BakedPath& p, py::ssize_t i) {
                const auto n = static_cast<py::ssize_t>(p.path.keyframeCount());
                if (i < 0) i += n;
                if (i < 0 || i >= n) throw py::index_error("keyframe index out of range");
                return p.path.solvedVelocity(static_cast<std::size_t>(i));
            },
            py::arg("index"),
            "The velocity the path uses at keyframe index (units/s, >= 0): the keyframe's, or the one\n"
            "solved for pinned durations, the total duration or a hold (0 at a hold).")
        .def("sample", &sample, py::arg("fps"),
             "The poses at t = k / fps for every t <= duration, then t = duration (the frames of\n"
             "`camera-editor sample` and export), as a dict of NumPy float64 arrays: \"time\" (n,),\n"
             "\"position\", \"look_at\", \"forward\", \"up\" (n, 3) and \"fov\" (n,). Empty for a path\n"
             "without keys. fps must be finite and > 0, and give at most 10,000,000 frames (campath.Error).")
        .def(
            "update_keyframe",
            [](BakedPath& p, py::ssize_t i, const campath::Keyframe& key) {
                const auto n = static_cast<py::ssize_t>(p.document.keyframes.size());
                if (i < 0) i += n;
                if (i < 0 || i >= n) throw py::index_error("keyframe index out of range");
                p.updateKeyframe(static_cast<std::size_t>(i), key);
            },
            py::arg("index"), py::arg("keyframe"),
            "Replaces keyframe index and re-bakes only the segments that read it (O(log n) for the\n"
            "times). A bad value or a segment that would never arrive raises campath.Error and leaves\n"
            "the path unchanged.")
        .def("__repr__", [](const BakedPath& p) {
            return "Path(keyframes=" + std::to_string(p.path.keyframeCount()) +
                   ", duration=" + std::string(py::repr(py::float_(p.path.duration()))) + ")";
        });
}

}  // namespace campath_python
