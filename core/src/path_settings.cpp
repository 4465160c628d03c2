#include "campath/path_settings.h"

#include <array>
#include <utility>

namespace campath {
namespace {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

constexpr NameTable<TangentMode, 2> kTangentModes{{{TangentMode::View, "view"},
                                                   {TangentMode::CatmullRom, "catmullRom"}}};
constexpr NameTable<SpeedProfile, 2> kSpeedProfiles{{{SpeedProfile::Linear, "linear"},
                                                     {SpeedProfile::Sine, "sine"}}};
constexpr NameTable<ViewInterpolation, 3> kViewModes{{{ViewInterpolation::Slerp, "slerp"},
                                                      {ViewInterpolation::Smooth, "smooth"},
                                                      {ViewInterpolation::LookAt, "lookAt"}}};
constexpr NameTable<ArcLengthMethod, 5> kArcMethods{{{ArcLengthMethod::Accurate, "accurate"},
                                                     {ArcLengthMethod::Table, "table"},
                                                     {ArcLengthMethod::TableLerp, "tableLerp"},
                                                     {ArcLengthMethod::Midpoint, "midpoint"},
                                                     {ArcLengthMethod::Variance, "variance"}}};
constexpr NameTable<EndTangents, 2> kEndTangents{{{EndTangents::Chord, "chord"},
                                                 {EndTangents::Reflected, "reflected"}}};

template <class E, std::size_t N>
std::string_view nameOf(const NameTable<E, N>& table, E value) {
    for (const auto& [v, name] : table)
        if (v == value) return name;
    return "?";
}

template <class E, std::size_t N>
std::optional<E> valueOf(const NameTable<E, N>& table, std::string_view name) {
    for (const auto& [v, n] : table)
        if (n == name) return v;
    return std::nullopt;
}

template <class E, std::size_t N>
std::string namesOf(const NameTable<E, N>& table) {
    std::string out;
    for (const auto& entry : table) {
        if (!out.empty()) out += ", ";
        out += '"';
        out += entry.second;
        out += '"';
    }
    return out;
}

}  // namespace

std::string_view settingName(TangentMode mode) { return nameOf(kTangentModes, mode); }
std::string_view settingName(SpeedProfile profile) { return nameOf(kSpeedProfiles, profile); }
std::string_view settingName(ViewInterpolation mode) { return nameOf(kViewModes, mode); }
std::string_view settingName(ArcLengthMethod method) { return nameOf(kArcMethods, method); }
std::string_view settingName(EndTangents ends) { return nameOf(kEndTangents, ends); }

std::optional<TangentMode> parseTangentMode(std::string_view n) { return valueOf(kTangentModes, n); }
std::optional<SpeedProfile> parseSpeedProfile(std::string_view n) { return valueOf(kSpeedProfiles, n); }
std::optional<ViewInterpolation> parseViewInterpolation(std::string_view n) { return valueOf(kViewModes, n); }
std::optional<ArcLengthMethod> parseArcLengthMethod(std::string_view n) { return valueOf(kArcMethods, n); }
std::optional<EndTangents> parseEndTangents(std::string_view n) { return valueOf(kEndTangents, n); }

std::string tangentModeNames() { return namesOf(kTangentModes); }
std::string speedProfileNames() { return namesOf(kSpeedProfiles); }
std::string viewInterpolationNames() { return namesOf(kViewModes); }
std::string arcLengthMethodNames() { return namesOf(kArcMethods); }
std::string endTangentsNames() { return namesOf(kEndTangents); }

}  // namespace campath
