#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace campath {

// How the tangent direction at a key is chosen.
enum class TangentMode { View, CatmullRom };
// The tangent direction at the first and last key of an open path in TangentMode::CatmullRom
// (file names "chord", "reflected"; closed paths have no end keys and View tangents ignore it):
//  Chord:     towards the one neighbour, normalize(P_1 - P_0) (Catmull-Rom's clamped end, what
//             Blender's "Vector" handle does): the end segment bulges off a circle through the keys;
//  Reflected: the neighbour's catmullRom direction mirrored about the end chord, so both ends of
//             the chord make the same angle with it (the end of a circular arc does): keys on a
//             circle at equal angles give the circle's own tangent at the ends too.
// Needs >= 3 keys (with 2 the neighbour's direction is the chord itself); where the neighbour's
// direction is undefined (P_0 == P_2) or the end chord has zero length it falls back to Chord.
enum class EndTangents { Chord, Reflected };
// Shape of the speed ramp between two keys: w(x) = x or (1 - cos(pi x)) / 2.
enum class SpeedProfile { Linear, Sine };
// How the view direction is interpolated along a segment (file names "slerp", "smooth", "lookAt"):
//  Slerp:  the key directions, slerped per segment;
//  Smooth: the key directions on a spherical cubic Bezier, C1 across keys;
//  LookAt: the look-at POINT follows a Catmull-Rom cubic L(u) through the keys' lookAt points,
//          parametrised by the segment's u like the position, and the view direction is
//          normalize(L(u) - C(u)): C1 across keys, and keys that share one look-at point keep
//          the camera looking exactly at it (orbits, turntables). Where L(u) == C(u) the
//          direction falls back to the path direction C'(u), as a key with lookAt == position does.
enum class ViewInterpolation { Slerp, Smooth, LookAt };
// How arc length is measured and inverted (see arc_length_table.h).
enum class ArcLengthMethod { Accurate, Table, TableLerp, Midpoint, Variance };

// Settings of a whole path (the "settings" object of a scene file).
struct PathSettings {
    // Fraction of a segment's duration spent at constant speed at each end, in [0, 0.5].
    double easeFraction = 0.25;
    SpeedProfile speedProfile = SpeedProfile::Linear;
    TangentMode tangentMode = TangentMode::View;
    ViewInterpolation viewInterpolation = ViewInterpolation::Slerp;
    ArcLengthMethod arcLength = ArcLengthMethod::Accurate;
    // Number of equal u-steps per segment for Table and TableLerp, in [1, kMaxArcLengthSamples].
    int arcLengthSamples = 10;
    // Midpoint: split a piece while its midpoint is farther than this from the chord (scene
    // units), in (0, 1e9].
    double midpointTolerance = 1e-4;
    // Variance: split a piece while integral |C(u) - chord(u)|^2 du over it exceeds this
    // (scene units squared), in (0, 1e18].
    double varianceTolerance = 1e-10;
    // Kochanek-Bartels tension for TangentMode::CatmullRom, in [-1, 1]: the tangent is scaled by
    // (1 - tension) (see tangents.h); 0 = plain Catmull-Rom, 1 = zero tangents, -1 = doubled.
    double tension = 0.0;
    // Total duration of the path (seconds), in (0, kMaxDuration]; std::nullopt: the sum of the
    // segments' durations and holds. When set, every free velocity (a key not in a run of
    // pinned segments, not a stop) is scaled by one factor so that the path lasts exactly this.
    std::optional<double> duration;
    // A closed loop: one more segment from the last key back to the first, continuous across
    // the seam (position, tangent, speed, view); needs >= 2 keys to have any effect.
    bool closed = false;
    // End tangents of an open catmullRom path (see EndTangents); Chord in files that do not say.
    EndTangents endTangents = EndTangents::Chord;

    friend bool operator==(const PathSettings&, const PathSettings&) = default;
};

// Largest accepted arcLengthSamples (keeps a table's memory bounded) and tolerances.
inline constexpr int kMaxArcLengthSamples = 100000;
inline constexpr double kMaxMidpointTolerance = 1e9;
inline constexpr double kMaxVarianceTolerance = 1e18;

// File names of the enum values ("view", "catmullRom", ...), as written in scene files.
std::string_view settingName(TangentMode mode);
std::string_view settingName(SpeedProfile profile);
std::string_view settingName(ViewInterpolation mode);
std::string_view settingName(ArcLengthMethod method);
std::string_view settingName(EndTangents ends);

// Parse a file name back; std::nullopt for an unknown name (names are case-sensitive).
std::optional<TangentMode> parseTangentMode(std::string_view name);
std::optional<SpeedProfile> parseSpeedProfile(std::string_view name);
std::optional<ViewInterpolation> parseViewInterpolation(std::string_view name);
std::optional<ArcLengthMethod> parseArcLengthMethod(std::string_view name);
std::optional<EndTangents> parseEndTangents(std::string_view name);

// The accepted names of each enum, joined as "\"a\", \"b\"" for error messages.
std::string tangentModeNames();
std::string speedProfileNames();
std::string viewInterpolationNames();
std::string arcLengthMethodNames();
std::string endTangentsNames();

}  // namespace campath
