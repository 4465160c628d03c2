#pragma once
// The parts of the campath module, one per concept; module.cpp calls them in this order (a later
// part may name the types of an earlier one in its signatures).
#include <pybind11/pybind11.h>

namespace campath_python {

void bindKeyframe(pybind11::module_& m);   // campath.Keyframe
void bindSettings(pybind11::module_& m);   // campath.Settings
void bindDocument(pybind11::module_& m);   // campath.Document, its Keyframes, load, parse
void bindPath(pybind11::module_& m);       // campath.Path, Pose, Segment
void bindExport(pybind11::module_& m);     // campath.export

}  // namespace campath_python
