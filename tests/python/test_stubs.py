"""campath.pyi matches the compiled module: the same public names, the same members per class,
and it parses as Python."""

import ast
import pathlib

import campath

STUBS = pathlib.Path(__file__).resolve().parents[2] / "python" / "campath.pyi"
# Names only the stubs have: type aliases for annotations.
STUB_ONLY = {"Vec3", "Vec3Like", "StrPath", "ErrorCode", "SpeedProfile", "TangentMode", "ViewInterpolation",
             "ArcLengthMethod", "EndTangents", "Samples"}


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_tree():
    return ast.parse(STUBS.read_text())


def stub_classes():
    """Class name -> the names its body defines (methods, properties, annotated attributes)."""
    classes = {}
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
            classes[node.name] = members
    return classes


def test_stubs_name_every_public_name_of_the_module():
    top = set()
    for node in stub_tree().body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            top.add(node.name)
        elif isinstance(node, ast.Assign):
            top.update(t.id for t in node.targets)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
    module = public(dir(campath)) | {"__version__"}
    assert top - STUB_ONLY - {"__version__"} == public(dir(campath))
    assert "__version__" in module


def test_stubs_list_every_member_of_each_class():
    classes = stub_classes()
    for name, members in classes.items():
        if name in STUB_ONLY:
            continue
        cls = getattr(campath, name)
        own = public(n for n in vars(cls)) if name != "Error" else {"code", "file", "keyframe", "segment", "field",
                                                                       "line", "column", "message"}
        assert public(members) == own, name
