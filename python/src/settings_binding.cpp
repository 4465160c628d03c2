// campath.Settings: the settings of a whole path (campath/path_settings.h), enumerations as the
// scene file's names ("linear", "catmullRom", ...).
#include <optional>
#include <string>
#include <string_view>

#include <pybind11/stl.h>

#include "bindings.h"
#include "diagnostic_error.h"
#include "field_class.h"

#include "campath/path_settings.h"

namespace campath_python {
namespace {

using campath::PathSettings;

// Getter and setter of the enumeration member `member` as its scene-file name; an unknown name
// raises campath.Error (code unknown_value, field "settings.FILEKEY") with the accepted names.
template <class E>
void enumProperty(FieldClass<PathSettings>& cls, const char* name, const char* fileKey, E PathSettings::*member,
                  std::optional<E> (*parse)(std::string_view), std::string (*names)(), const char* doc) {
    cls.property(
        name, [member](const PathSettings& s) { return std::string(campath::settingName(s.*member)); },
        [member, parse, names, fileKey](PathSettings& s, const std::string& value) {
            const std::optional<E> parsed = parse(value);
            if (!parsed)
                throw DiagnosticError(campath::Diagnostic::atField(
                    campath::Diagnostic::Severity::Error, campath::Diagnostic::Code::UnknownValue,
                    std::string("settings.") + fileKey,
                    "unknown value \"" + value + "\" (expected one of " + names() + ")"));
            s.*member = *parsed;
        },
        doc);
}

}  // namespace

void bindSettings(pybind11::module_& m) {
    FieldClass<PathSettings> cls(m, "Settings",
                                 "Settings of a whole path (the \"settings\" object of a scene file). Document.settings\n"
                                 "is a live view: setting its attributes changes the document.");
    cls.field("ease_fraction", &PathSettings::easeFraction,
              "Fraction of a segment's duration spent at constant speed at each end, in [0, 0.5].");
    enumProperty(cls, "speed_profile", "speedProfile", &PathSettings::speedProfile, &campath::parseSpeedProfile,
                 &campath::speedProfileNames,
                 "Ramp between the keys' speeds: \"linear\" or \"sine\" (zero acceleration at both ends).");
    enumProperty(cls, "tangent_mode", "tangentMode", &PathSettings::tangentMode, &campath::parseTangentMode,
                 &campath::tangentModeNames,
                 "Tangent direction: \"view\" (the view direction) or \"catmullRom\" (towards the next key).");
    enumProperty(cls, "view_interpolation", "viewInterpolation", &PathSettings::viewInterpolation,
                 &campath::parseViewInterpolation, &campath::viewInterpolationNames,
                 "\"slerp\" (per segment), \"smooth\" (spherical cubic Bezier, no jump in turn rate at keys) or\n"
                 "\"lookAt\" (the look-at point follows a curve through the keys' lookAt points).");
    enumProperty(cls, "arc_length", "arcLength", &PathSettings::arcLength, &campath::parseArcLengthMethod,
                 &campath::arcLengthMethodNames,
                 "How arc length is measured and inverted: \"accurate\" (the default), \"table\", \"tableLerp\",\n"
                 "\"midpoint\" or \"variance\".");
    cls.field("arc_length_samples", &PathSettings::arcLengthSamples,
              "Number of equal u-steps per segment for \"table\" and \"tableLerp\", in [1, 100000].");
    cls.field("midpoint_tolerance", &PathSettings::midpointTolerance,
              "\"midpoint\": split a piece while its midpoint is farther than this from the chord (scene\n"
              "units), in (0, 1e9].");
    cls.field("variance_tolerance", &PathSettings::varianceTolerance,
              "\"variance\": split a piece while the integral of |C(u) - chord(u)|^2 du over it exceeds this\n"
              "(scene units squared), in (0, 1e18].");
    cls.field("tension", &PathSettings::tension,
              "Kochanek-Bartels tension of \"catmullRom\" tangents, in [-1, 1]: the tangent is scaled by\n"
              "(1 - tension); 0 = plain Catmull-Rom, 1 = zero tangents, -1 = doubled.");
    cls.field("duration", &PathSettings::duration,
              "Total duration of the path (seconds, holds included), in (0, 1e12], or None: the sum of the\n"
              "segments' durations and holds. When set, the free velocities are scaled by one factor.");
    cls.field("closed", &PathSettings::closed,
              "A closed loop: one more segment from the last key back to the first (needs >= 2 keys).");
    enumProperty(cls, "end_tangents", "endTangents", &PathSettings::endTangents, &campath::parseEndTangents,
                 &campath::endTangentsNames,
                 "Tangents at the first and last key of an open \"catmullRom\" path: \"chord\" (towards the\n"
                 "neighbour, the default) or \"reflected\" (the neighbour's tangent mirrored about the end chord:\n"
                 "keys on a circle stay on it).");
    cls.finish();
}

}  // namespace campath_python
