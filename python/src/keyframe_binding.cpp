// campath.Keyframe: one key of a camera path (campath/keyframe.h).
#include <pybind11/stl.h>

#include "bindings.h"
#include "field_class.h"
#include "vec3_caster.h"

#include "campath/keyframe.h"

namespace campath_python {

void bindKeyframe(pybind11::module_& m) {
    using campath::Keyframe;
    FieldClass<Keyframe>(m, "Keyframe",
                         "One key of a camera path, as the user enters it. Units are scene units and seconds.\n"
                         "A value type: Document.keyframes[i] is a copy; assign it back to change the document.\n"
                         "Values are checked (campath.Error) when a Path is baked, a document saved or exported.")
        .field("position", &Keyframe::position, "Camera position P (scene units), |x|, |y|, |z| <= 1e9.")
        .field("look_at", &Keyframe::lookAt,
               "Point the camera looks at, B (scene units). B == P is allowed: the view direction then\n"
               "falls back to the path direction.")
        .field("velocity", &Keyframe::velocity,
               "Speed with which the camera passes this key, in scene units per second; in [0, 1e9].")
        .field("tangent_length", &Keyframe::tangentLength,
               "Length lambda of the Hermite tangent at this key (scene units); in [0, 1e9]. Larger bulges the path.")
        .field("fov", &Keyframe::fov, "Vertical field of view in degrees, in (0, 180); default 60.")
        .field("roll", &Keyframe::roll,
               "Roll in degrees about the view direction by the right-hand rule (|roll| <= 1e6): positive\n"
               "turns the camera's up towards its right, clockwise as seen from behind the camera.")
        .field("duration", &Keyframe::duration,
               "Pinned duration of the segment from this key to the next (seconds), in (0, 1e12], or None:\n"
               "the duration follows from the velocities. The bake solves the velocities so that it holds;\n"
               "ignored on the last key of an open path.")
        .field("hold", &Keyframe::hold,
               "Rest at this key (seconds), in [0, 1e12]: the camera arrives at speed 0, stays, and leaves\n"
               "from speed 0.")
        .finish();
}

}  // namespace campath_python
