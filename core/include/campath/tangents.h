#pragma once
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "campath/keyframe.h"
#include "campath/path_settings.h"

namespace campath {

// Unit view direction D_i = normalize(lookAt - position) of key i. Where lookAt == position the
// direction is undefined; it then falls back to the path direction normalize(P_{i+1} - P_{i-1})
// (indices clamped), and to -Z when that is zero too. keys must be non-empty, i < keys.size().
glm::dvec3 viewDirection(const std::vector<Keyframe>& keys, std::size_t i);

// Look distance d_i = |lookAt - position| of key i (scene units, >= 0).
double lookDistance(const Keyframe& key);

// Unit path direction normalize(P_{i+1} - P_{i-1}) with indices clamped to [0, n-1]; the zero
// vector when those points coincide (or n == 1).
glm::dvec3 catmullRomDirection(const std::vector<Keyframe>& keys, std::size_t i);

// Hermite tangent T_i (scene units per unit u):
//  TangentMode::View:       lambda_i * normalize(B_i - P_i);
//  TangentMode::CatmullRom: lambda_i * normalize(P_{i+1} - P_{i-1}).
// An undefined (zero) direction falls back to the catmullRom direction, then to T_i = 0.
glm::dvec3 tangent(const std::vector<Keyframe>& keys, std::size_t i, TangentMode mode);

}  // namespace campath
