#pragma once
// glm::dvec3 <-> Python: any sequence of 3 numbers (tuple, list, NumPy array) in, a tuple of 3
// floats out (x, y, z in scene units wherever campath uses a vector).
#include <glm/vec3.hpp>
#include <pybind11/pybind11.h>

namespace pybind11::detail {

template <>
struct type_caster<glm::dvec3> {
    PYBIND11_TYPE_CASTER(glm::dvec3, const_name("tuple[float, float, float]"));

    // Accepts a sequence (not a str) of exactly 3 numbers; anything else leaves the overload to
    // pybind11's TypeError.
    bool load(handle src, bool convert) {
        if (!src || isinstance<str>(src) || !PySequence_Check(src.ptr())) return false;
        const auto seq = reinterpret_borrow<sequence>(src);
        if (seq.size() != 3) return false;
        for (std::size_t i = 0; i < 3; ++i) {
            make_caster<double> component;
            if (!component.load(seq[i], convert)) return false;
            value[static_cast<glm::length_t>(i)] = cast_op<double>(component);
        }
        return true;
    }

    static handle cast(const glm::dvec3& v, return_value_policy, handle) {
        return make_tuple(v.x, v.y, v.z).release();
    }
};

}  // namespace pybind11::detail
