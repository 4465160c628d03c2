#pragma once
// A pybind11 class for a plain value struct (Keyframe, PathSettings) declared as a list of named
// fields: each field(...) or property(...) call adds a Python property AND its keyword of the
// keyword-only constructor, its place in __repr__, in declaration order. A new struct member is
// one call here (plus its line in campath.pyi).
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/operators.h>
#include <pybind11/pybind11.h>

namespace campath_python {

template <class T>
class FieldClass {
public:
    FieldClass(pybind11::module_& m, const char* name, const char* doc)
        : cls_(m, name, doc), names_(std::make_shared<std::vector<std::string>>()) {}

    // A read-write property bound to `member` (converted like any pybind11 argument).
    template <class V>
    FieldClass& field(const char* name, V T::*member, const char* doc) {
        cls_.def_readwrite(name, member, doc);
        names_->push_back(name);
        return *this;
    }

    // A read-write property with its own getter (const T&) -> V and setter (T&, V).
    template <class Get, class Set>
    FieldClass& property(const char* name, Get get, Set set, const char* doc) {
        cls_.def_property(name, get, set, doc);
        names_->push_back(name);
        return *this;
    }

    // Adds __init__(**fields) (defaults of T for the fields not given; an unknown keyword is a
    // TypeError), __repr__ ("Name(field=value, ...)"), __eq__ and __copy__; returns the class.
    pybind11::class_<T>& finish() {
        namespace py = pybind11;
        const auto names = names_;
        const std::string typeName = py::str(cls_.attr("__name__"));
        cls_.def(py::init([names, typeName](const py::kwargs& fields) {
                     T value{};
                     py::object view = py::cast(&value, py::return_value_policy::reference);
                     for (const auto& [key, item] : fields) {
                         const std::string name = py::str(key);
                         if (std::find(names->begin(), names->end(), name) == names->end())
                             throw py::type_error(typeName + "() got an unexpected keyword argument '" + name + "'");
                         view.attr(key) = item;
                     }
                     return value;
                 }),
                 "Keyword-only: any of the properties by name; the others keep their defaults.");
        cls_.def("__repr__", [names, typeName](const py::object& self) {
            std::string out = typeName + "(";
            for (std::size_t i = 0; i < names->size(); ++i) {
                if (i) out += ", ";
                out += (*names)[i] + "=" + std::string(py::repr(self.attr((*names)[i].c_str())));
            }
            return out + ")";
        });
        cls_.def(py::self == py::self);
        cls_.def("__copy__", [](const T& value) { return value; });
        cls_.def("__deepcopy__", [](const T& value, const py::dict&) { return value; });
        return cls_;
    }

private:
    pybind11::class_<T> cls_;
    std::shared_ptr<std::vector<std::string>> names_;
};

}  // namespace campath_python
