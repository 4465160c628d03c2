// campath.Document (campath/document.h), its list-like keyframes, and the scene file functions
// load and parse (campath/scene_file.h).
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "diagnostic_error.h"

#include "campath/document.h"
#include "campath/document_validation.h"
#include "campath/scene_file.h"

namespace py = pybind11;

namespace campath_python {
namespace {

using campath::Document;
using campath::Keyframe;

// Document.keyframes: a list-like view of a document's keyframes (the view keeps the document
// alive). Items are copies (Keyframe is a value type): `doc.keyframes[i] = k` changes the document.
struct Keyframes {
    Document* document;
    std::size_t size() const { return document->keyframes.size(); }
};

// A Python index (negative counts from the end) into `size` items; IndexError when out of range.
std::size_t itemIndex(py::ssize_t index, std::size_t size) {
    const auto n = static_cast<py::ssize_t>(size);
    if (index < 0) index += n;
    if (index < 0 || index >= n) throw py::index_error("keyframe index out of range");
    return static_cast<std::size_t>(index);
}

// Removes key `index` (< size) keeping the other keys' order.
void removeAt(Document& document, std::size_t index) {
    document.keyframes.setCurrent(index);
    document.keyframes.removeCurrent();
}

// The document of a LoadResult, or campath.Error for its first error; warnings as UserWarnings.
Document documentOf(const campath::LoadResult& loaded) {
    raiseDiagnostics(loaded.diagnostics);
    return *loaded.document;
}

void bindKeyframes(py::module_& m) {
    py::class_<Keyframes>(m, "Keyframes",
                          "The keyframes of a Document as a list-like view: len, indexing (negative from the\n"
                          "end), iteration, append, insert, pop, remove, clear. Items are copies of the keys.")
        .def("__len__", &Keyframes::size)
        .def("__getitem__", [](const Keyframes& k, py::ssize_t i) { return k.document->keyframes[itemIndex(i, k.size())]; },
             "A copy of keyframe i.")
        .def("__setitem__",
             [](Keyframes& k, py::ssize_t i, const Keyframe& key) { k.document->keyframes.set(itemIndex(i, k.size()), key); },
             "Replaces keyframe i.")
        .def("__delitem__", [](Keyframes& k, py::ssize_t i) { removeAt(*k.document, itemIndex(i, k.size())); },
             "Removes keyframe i.")
        .def("__iter__", [](const Keyframes& k) { return py::iter(py::cast(k.document->keyframes.keys())); },
             "Iterates over copies of the keys as they are now.")
        .def("append", [](Keyframes& k, const Keyframe& key) { k.document->keyframes.insertAt(k.size(), key); },
             py::arg("keyframe"), "Adds a key at the end.")
        .def("insert",
             [](Keyframes& k, py::ssize_t i, const Keyframe& key) {
                 const auto n = static_cast<py::ssize_t>(k.size());
                 if (i < 0) i = std::max<py::ssize_t>(i + n, 0);
                 k.document->keyframes.insertAt(static_cast<std::size_t>(std::min(i, n)), key);
             },
             py::arg("index"), py::arg("keyframe"), "Inserts a key before index (like list.insert).")
        .def("pop",
             [](Keyframes& k, py::ssize_t i) {
                 const std::size_t index = itemIndex(i, k.size());
                 const Keyframe key = k.document->keyframes[index];
                 removeAt(*k.document, index);
                 return key;
             },
             py::arg("index") = -1, "Removes and returns keyframe index (the last by default).")
        .def("remove",
             [](Keyframes& k, const Keyframe& key) {
                 const auto& keys = k.document->keyframes.keys();
                 const auto found = std::find(keys.begin(), keys.end(), key);
                 if (found == keys.end()) throw py::value_error("Keyframes.remove(x): x not in keyframes");
                 removeAt(*k.document, static_cast<std::size_t>(found - keys.begin()));
             },
             py::arg("keyframe"), "Removes the first key equal to keyframe (ValueError if there is none).")
        .def("clear", [](Keyframes& k) { k.document->keyframes = campath::KeyframeList(); }, "Removes every key.")
        .def("__repr__", [](const Keyframes& k) {
            return "Keyframes(" + std::string(py::repr(py::cast(k.document->keyframes.keys()))) + ")";
        });
}

}  // namespace

void bindDocument(py::module_& m) {
    bindKeyframes(m);
    py::class_<Document>(m, "Document",
                         "What the user edits and a scene file stores: the keyframe list and the path settings.")
        .def(py::init([](const std::vector<Keyframe>& keyframes, const campath::PathSettings& settings) {
                 Document document;
                 document.settings = settings;
                 document.keyframes = campath::KeyframeList(keyframes);
                 return document;
             }),
             py::arg("keyframes") = std::vector<Keyframe>{}, py::arg("settings") = campath::PathSettings{},
             "A document of the given keys (copied) and settings.")
        // keep_alive on the getter's own cpp_function: def_property would drop it silently.
        .def_property(
            "keyframes", py::cpp_function([](Document& d) { return Keyframes{&d}; }, py::keep_alive<0, 1>()),
            py::cpp_function([](Document& d, const std::vector<Keyframe>& keys) { d.keyframes = campath::KeyframeList(keys); }),
            "The keyframes (a list-like view); assign a list of Keyframe to replace them.")
        .def_property(
            "settings", [](Document& d) -> campath::PathSettings& { return d.settings; },
            [](Document& d, const campath::PathSettings& s) { d.settings = s; }, py::return_value_policy::reference_internal,
            "The path settings (a live view: its attributes change this document).")
        .def("save",
             [](const Document& d, const std::filesystem::path& path) {
                 raiseDiagnostics(campath::validateDocument(d));
                 const campath::SaveResult saved = campath::saveSceneFile(path.string(), d);
                 if (!saved.ok) raiseOSError(saved.message);
             },
             py::arg("path"),
             "Checks every value (campath.Error for the first bad one), then writes the scene file\n"
             "atomically: through a symlink to its target, the file's mode kept, the previous version\n"
             "kept as PATH.bak; never a half-written file. A failed write raises OSError.")
        .def("to_json", [](const Document& d) { return campath::serializeScene(d); },
             "The scene file text: JSON with \"version\" and every setting, 2-space indented, final newline.")
        .def(
            "__eq__",
            [](const Document& a, const Document& b) {
                return a.settings == b.settings && a.keyframes.keys() == b.keyframes.keys();
            },
            py::is_operator(), "Same settings and keys (the editor's current key is not compared).")
        .def("__copy__", [](const Document& d) { return d; })
        .def("__deepcopy__", [](const Document& d, const py::dict&) { return d; })
        .def("__repr__", [](const py::object& self) {
            return "Document(keyframes=" + std::to_string(py::len(self.attr("keyframes"))) +
                   " keys, settings=" + std::string(py::repr(self.attr("settings"))) + ")";
        });

    m.def("load", [](const std::filesystem::path& path) { return documentOf(campath::loadSceneFile(path.string())); },
          py::arg("path"),
          "Reads and parses a scene file. Errors (unreadable, over 512 MiB, malformed JSON, wrong types,\n"
          "missing fields, out-of-range numbers, unknown enum values) raise campath.Error naming the\n"
          "file and the place; warnings (unknown keys, no \"version\") are UserWarnings.");
    m.def("parse",
          [](const std::string& text, const std::string& source_name) {
              return documentOf(campath::parseScene(text, source_name));
          },
          py::arg("text"), py::arg("source_name") = "",
          "Parses scene JSON text like load. source_name (a file name) prefixes the place of malformed-JSON\n"
          "errors as \"NAME:LINE:COLUMN\"; every other error is placed by its JSON path (\"keyframes[3].velocity\").");
}

}  // namespace campath_python
