#pragma once
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/keyframe.h"
#include "campath/path_settings.h"

namespace campath {

// In all functions below keys must be non-empty and i < keys.size(). Neighbour indices i - 1 and
// i + 1 are clamped to [0, n-1], or wrap around (mod n) when `closed` (a closed loop's list).

// Unit view direction D_i = normalize(lookAt - position) of key i. Where lookAt == position the
// direction is undefined; it then falls back to the path direction normalize(P_{i+1} - P_{i-1}),
// and to -Z when that is zero too.
glm::dvec3 viewDirection(const std::vector<Keyframe>& keys, std::size_t i, bool closed = false);

// Look distance d_i = |lookAt - position| of key i (scene units, >= 0).
double lookDistance(const Keyframe& key);

// Unit path direction normalize(P_{i+1} - P_{i-1}); the zero vector when those points coincide
// (or n == 1).
glm::dvec3 catmullRomDirection(const std::vector<Keyframe>& keys, std::size_t i, bool closed = false);

// Unit end direction of an open catmullRom path at end key i (0 or n - 1) under EndTangents::
// Reflected: the neighbour j's catmullRomDirection mirrored about the chord P_j - P_i; the chord
// direction (catmullRomDirection(keys, i)) when n < 3, the neighbour's direction is zero or the
// chord has zero length. Not for inner keys (asserted).
glm::dvec3 reflectedEndDirection(const std::vector<Keyframe>& keys, std::size_t i);

// Hermite tangent T_i (scene units per unit u):
//  TangentMode::View:       lambda_i * normalize(B_i - P_i);
//  TangentMode::CatmullRom: (1 - tension) * lambda_i * normalize(P_{i+1} - P_{i-1}); at the two
//                           ends of an open list with `ends` Reflected, reflectedEndDirection
//                           instead (`ends` changes nothing else: Chord is bit for bit as before).
// An undefined (zero) view direction falls back to the catmullRom direction (without tension),
// then to T_i = 0. tension in [-1, 1] (clamped; non-finite counts as 0). With tension 0 the
// tangent is bit for bit the plain lambda_i * direction. Kochanek-Bartels' tangent
// (1 - tension) / 2 * (P_{i+1} - P_{i-1}) is this one with lambda_i = |P_{i+1} - P_{i-1}| / 2
// (how an import of such a path sets tangentLength).
glm::dvec3 tangent(const std::vector<Keyframe>& keys, std::size_t i, TangentMode mode, double tension = 0.0,
                   bool closed = false, EndTangents ends = EndTangents::Chord);

}  // namespace campath
