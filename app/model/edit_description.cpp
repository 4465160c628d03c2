#include "model/edit_description.h"

#include <cstddef>
#include <vector>

#include "model/count_text.h"

namespace app {
namespace {

// Names of the fields in which a and b differ, in the sheet's order.
std::vector<const char*> changedFields(const campath::Keyframe& a, const campath::Keyframe& b) {
    std::vector<const char*> out;
    if (a.position != b.position) out.push_back("position");
    if (a.lookAt != b.lookAt) out.push_back("look-at");
    if (a.velocity != b.velocity) out.push_back("velocity");
    if (a.tangentLength != b.tangentLength) out.push_back("tangent length");
    if (a.fov != b.fov) out.push_back("fov");
    if (a.roll != b.roll) out.push_back("roll");
    if (a.duration != b.duration) out.push_back("pinned duration");
    if (a.hold != b.hold) out.push_back("hold");
    return out;
}

// "a", "a and b", "a, b and c".
std::string joinNames(const std::vector<const char*>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i)
        out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + std::string(names[i]);
    return out;
}

std::string settingsChange(const campath::PathSettings& a, const campath::PathSettings& b) {
    std::vector<const char*> names;
    if (a.easeFraction != b.easeFraction) names.push_back("ease fraction");
    if (a.speedProfile != b.speedProfile) names.push_back("speed profile");
    if (a.tangentMode != b.tangentMode) names.push_back("tangent mode");
    if (a.viewInterpolation != b.viewInterpolation) names.push_back("view interpolation");
    if (a.arcLength != b.arcLength) names.push_back("arc length method");
    if (a.arcLengthSamples != b.arcLengthSamples) names.push_back("table samples");
    if (a.tension != b.tension) names.push_back("tension");
    if (a.closed != b.closed) names.push_back("closed loop");
    if (a.endTangents != b.endTangents) names.push_back("end tangents");
    if (a.duration != b.duration) names.push_back("total duration");
    if (names.empty() || names.size() > 3) return "path settings";
    return joinNames(names);
}

}  // namespace

std::string describeChange(const campath::Document& before, const campath::Document& after) {
    const auto& a = before.keyframes.keys();
    const auto& b = after.keyframes.keys();
    // Edge cases first: a key more or less (one insert or delete moves no other key).
    if (a.size() != b.size()) {
        std::size_t i = 0;
        while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
        const std::size_t diff = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
        if (diff != 1) return a.size() < b.size() ? "insert " + countText(diff, "key") : "delete " + countText(diff, "key");
        return (a.size() < b.size() ? "insert key " : "delete key ") + std::to_string(i + 1);
    }
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i])) changed.push_back(i);
    const bool settings = !(before.settings == after.settings);
    if (changed.empty()) {
        if (settings) return settingsChange(before.settings, after.settings);
        return before.scene != after.scene ? "scene" : "no change";
    }
    std::string what = changed.size() == 1 ? joinNames(changedFields(a[changed[0]], b[changed[0]])) + " of key " +
                                                 std::to_string(changed[0] + 1)
                                           : countText(changed.size(), "key");
    if (settings) what += " and path settings";
    return what;
}

}  // namespace app
