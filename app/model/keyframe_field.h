#pragma once
#include <cstddef>
#include <string>

#include "campath/keyframe.h"
#include "model/editor_state.h"

namespace app {

// The editable columns of the keyframe list, in their order there.
enum class KeyField : int { Position, LookAt, Velocity, TangentLength, Fov, Roll };
inline constexpr int kKeyFieldCount = 6;

// How many numbers the field has (3 for Position and LookAt, else 1).
int keyFieldSize(KeyField field);
// The field's name as the list and the status bar write it ("velocity", "look at", ...).
const char* keyFieldName(KeyField field);
// Copy the field's values out of `key` into values[0 .. keyFieldSize).
void readKeyField(const campath::Keyframe& key, KeyField field, double* values);

// `value` clamped into the field's range (the ranges applyKeyField uses; see below).
double clampKeyFieldValue(KeyField field, double value);

// Set field `field` of key `key` to values[0 .. keyFieldSize), each clamped to the field's range
// (coordinates +-1e5, velocity and tangent length [0, 1e4], fov [1, 179] degrees, roll +-3600
// degrees, the keyframe sheet's ranges): one undo step through setKeyframe (none when nothing
// changes). A NaN or a key out of range changes nothing. Returns what happened for the status
// bar: "" when unchanged, else e.g. "velocity of key 3 set to 2.5" or "... (clamped to 179 deg)".
std::string applyKeyField(EditorState& state, std::size_t key, KeyField field, const double* values);

}  // namespace app
