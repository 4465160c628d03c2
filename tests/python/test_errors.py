"""Bad input raises campath.Error (a ValueError) with the diagnostic's text and fields, never a
crash: the bad-input scenes of tests/core/test_scene_file.cpp, bad values set from Python, bad
arguments."""

import math
import random
import warnings

import pytest

import campath
import support

K = '"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1'


def scene(keyframes):
    """A scene whose keyframe 0 is good and whose keyframe 1 is `keyframes`."""
    return '{"version": 1, "keyframes": [{' + K + '}, ' + keyframes + ']}'


# (scene text, the first error's text when parsed as "bad.json"), as in test_scene_file.cpp.
BAD_SCENES = [
    ('{"version": 1,\n  "keyframes": [}', "bad.json:2:17: malformed JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal"),
    ("", "bad.json:1:1: malformed JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"),
    ("[1, 2]", "the scene must be a JSON object, not an array"),
    ('{"version": 2, "keyframes": []}', "version: unsupported version 2 (this build reads version 1)"),
    ('{"version": 1}', "keyframes: missing (required; may be an empty array)"),
    ('{"version": 1, "keyframes": {}}', "keyframes: must be an array, not an object"),
    (scene("7"), "keyframes[1]: must be an object, not a number"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1], "tangentLength": 1}'), "keyframes[1].velocity: missing (required)"),
    (scene('{"position": [0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1}'), "keyframes[1].position: must have exactly 3 numbers, has 2"),
    (scene('{"position": [0,"a",0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1}'), "keyframes[1].position[1]: must be a number, not a string"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1], "velocity": -1, "tangentLength": 1}'), "keyframes[1].velocity: must be >= 0"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": -0.5}'), "keyframes[1].tangentLength: must be >= 0"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1], "velocity": "fast", "tangentLength": 1}'), "keyframes[1].velocity: must be a number, not a string"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1e999], "velocity": 1, "tangentLength": 1}'), "bad.json:1:144: number out of range: 1e999 (not a finite double)"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "fov": 180}'), "keyframes[1].fov: must be in (0, 180) degrees"),
    (scene('{"position": [0,0,0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1, "roll": null}'), "keyframes[1].roll: must be a number, not null"),
    ('{"version": 1, "settings": {"easeFraction": 0.7}, "keyframes": []}', "settings.easeFraction: must be in [0, 0.5]"),
    ('{"version": 1, "settings": {"speedProfile": "cubic"}, "keyframes": []}', 'settings.speedProfile: unknown value "cubic" (expected one of "linear", "sine")'),
    ('{"version": 1, "settings": {"tangentMode": 3}, "keyframes": []}', 'settings.tangentMode: must be a string (one of "view", "catmullRom"), not a number'),
    ('{"version": 1, "settings": {"arcLength": "exact"}, "keyframes": []}', 'settings.arcLength: unknown value "exact" (expected one of "accurate", "table", "tableLerp", "midpoint", "variance")'),
    ('{"version": 1, "settings": {"arcLengthSamples": 2.5}, "keyframes": []}', "settings.arcLengthSamples: must be an integer in [1, 100000]"),
    ('{"version": 1, "settings": [], "keyframes": []}', "settings: must be an object, not an array"),
    ('{"version": 1, "settings": {"midpointTolerance": 0}, "keyframes": []}', "settings.midpointTolerance: must be in (0, 1e9]"),
    ('{"version": 1, "settings": {"varianceTolerance": -1}, "keyframes": []}', "settings.varianceTolerance: must be in (0, 1e18]"),
    ("[" * 40 + "]" * 40, "bad.json: JSON is nested deeper than 32 levels; refused"),
]


@pytest.mark.parametrize("text,expected", BAD_SCENES)
def test_bad_scene_text_raises_error_with_the_cpp_message(text, expected):
    with pytest.raises(campath.Error) as raised:
        campath.parse(text, "bad.json")
    assert str(raised.value) == expected
    assert isinstance(raised.value, ValueError)


@pytest.mark.parametrize("text,expected", BAD_SCENES)
def test_bad_scene_file_raises_error_naming_the_file(tmp_path, text, expected):
    file = tmp_path / "bad.json"
    file.write_text(text)
    with pytest.raises(campath.Error) as raised:
        campath.load(file)
    named = str(file) + expected[len("bad.json"):] if expected.startswith("bad.json") else f"{file}: {expected}"
    assert str(raised.value) == named
    assert raised.value.file == str(file)


# (scene text, code, keyframe, field, line), as in test_scene_file.cpp's structured-fields table.
KEY = '{' + K + '}'
FIELD_CASES = [
    ("{\n  ]", "malformed_json", None, "", 2),
    ('{"version": 1, "keyframes": [' + KEY + ', {"position": [0,"a",0], "lookAt": [0,0,1], "velocity": 1, "tangentLength": 1}]}', "wrong_type", 1, "position[1]", None),
    ('{"version": 1, "keyframes": [' + KEY + ',' + KEY + ', {"position": [0,0,0], "lookAt": [0,0,1], "velocity": -2, "tangentLength": 1}]}', "out_of_range", 2, "velocity", None),
    ('{"version": 1, "keyframes": [{"lookAt": [0,0,1], "velocity": 1, "tangentLength": 1}]}', "missing", 0, "position", None),
    ('{"version": 1, "settings": {"easeFraction": 0.7}, "keyframes": []}', "out_of_range", None, "settings.easeFraction", None),
    ('{"version": 1, "settings": {"arcLength": "exact"}, "keyframes": []}', "unknown_value", None, "settings.arcLength", None),
    ('{"version": 3, "keyframes": []}', "unsupported_version", None, "version", None),
    ('{"version": 1, "keyframes": [{"position": [0,0,0], "lookAt": [0,0,1e999], "velocity": 1, "tangentLength": 1}]}', "malformed_json", None, "", 1),
]


@pytest.mark.parametrize("text,code,keyframe,field,line", FIELD_CASES)
def test_errors_carry_the_diagnostic_fields(text, code, keyframe, field, line):
    with pytest.raises(campath.Error) as raised:
        campath.parse(text, "in.json")
    e = raised.value
    assert (e.code, e.keyframe, e.field, e.line, e.segment) == (code, keyframe, field, line, None)
    assert e.message and str(e).endswith(e.message)


def test_missing_file_and_folder():
    with pytest.raises(campath.Error) as raised:
        campath.load("/nonexistent/nope.json")
    assert "nope.json: cannot open" in str(raised.value) and raised.value.code == "file_unreadable"
    with pytest.raises(campath.Error) as raised:
        campath.load("/")
    assert raised.value.code == "not_a_regular_file"


@pytest.mark.parametrize("field,value,file_field,message", [
    ("velocity", -1.0, "velocity", "must be >= 0"),
    ("velocity", math.nan, "velocity", "must be finite"),
    ("fov", 0.0, "fov", "must be in (0, 180) degrees"),
    ("tangent_length", math.inf, "tangentLength", "must be finite"),
    ("position", (0.0, 2e9, 0.0), "position", "coordinates must be within +-1e9"),
])
def test_bad_values_set_from_python_are_refused_where_they_are_used(tmp_path, field, value, file_field, message):
    doc = support.orbit()
    k = doc.keyframes[3]
    setattr(k, field, value)
    doc.keyframes[3] = k
    for use in (lambda: campath.Path(doc), lambda: doc.save(tmp_path / "x.json"),
                lambda: campath.export(doc, tmp_path / "x.gltf")):
        with pytest.raises(campath.Error) as raised:
            use()
        e = raised.value
        assert (e.keyframe, e.field, e.message) == (3, file_field, message)
        assert str(e) == f"keyframes[3].{file_field}: {message}"
    assert not (tmp_path / "x.json").exists() and not (tmp_path / "x.gltf").exists()


def test_bad_settings():
    doc = support.orbit()
    with pytest.raises(campath.Error) as raised:
        doc.settings.speed_profile = "cubic"
    assert raised.value.field == "settings.speedProfile" and raised.value.code == "unknown_value"
    assert doc.settings.speed_profile == "linear"
    doc.settings.ease_fraction = 0.7
    with pytest.raises(campath.Error) as raised:
        campath.Path(doc)
    assert str(raised.value) == "settings.easeFraction: must be in [0, 0.5]"


def test_a_segment_that_never_arrives_names_the_segment():
    doc = support.orbit()
    for i in (4, 5):
        k = doc.keyframes[i]
        k.velocity = 0.0
        doc.keyframes[i] = k
    with pytest.raises(campath.Error) as raised:
        campath.Path(doc)
    e = raised.value
    assert (e.segment, e.keyframe, e.code) == (4, None, "segment_never_arrives")
    assert str(e) == "segments[4]: keyframes 4 and 5 both have velocity 0: the camera would never arrive"


def test_update_keyframe_refuses_bad_keys_and_keeps_the_path():
    doc = support.orbit()
    k = doc.keyframes[4]
    k.velocity = 0.0
    doc.keyframes[4] = k
    path = campath.Path(doc)
    before = path.sample(10)
    bad = doc.keyframes[5]
    bad.velocity = 0.0
    with pytest.raises(campath.Error) as raised:
        path.update_keyframe(5, bad)
    assert (raised.value.segment, raised.value.code) == (4, "segment_never_arrives")
    assert str(raised.value) == "segments[4]: keyframes 4 and 5 both have velocity 0: the camera would never arrive"
    bad.velocity = -3.0
    with pytest.raises(campath.Error) as raised:
        path.update_keyframe(-3, bad)
    assert (raised.value.keyframe, raised.value.field) == (5, "velocity")
    assert path.document == doc
    after = path.sample(10)
    assert all((before[name] == after[name]).all() for name in before)
    with pytest.raises(IndexError):
        path.update_keyframe(8, bad)


@pytest.mark.parametrize("kwargs,field", [
    ({"fps": 0.0}, "fps"), ({"fps": math.nan}, "fps"), ({"fps": 1e12}, "fps"),
    ({"size": (0, 1080)}, "size"), ({"size": (1920, 70000)}, "size"), ({"format": "fbx"}, "format"),
])
def test_bad_export_and_sample_arguments(tmp_path, kwargs, field):
    path = campath.Path(support.orbit())
    with pytest.raises(campath.Error) as raised:
        campath.export(path, tmp_path / "x.gltf", **kwargs)
    assert raised.value.field == field
    if "fps" in kwargs:
        with pytest.raises(campath.Error) as raised:
            path.sample(kwargs["fps"])
        assert raised.value.field == "fps"
    assert list(tmp_path.iterdir()) == []


def test_failed_writes_raise_oserror(tmp_path):
    doc = support.orbit()
    with pytest.raises(OSError, match="x.json"):
        doc.save(tmp_path / "no-such-folder" / "x.json")
    with pytest.raises(OSError, match="x.gltf"):
        campath.export(doc, tmp_path / "no-such-folder" / "x.gltf")
    with pytest.raises(TypeError):
        campath.export("not a document", tmp_path / "x.gltf")


def test_mangled_scenes_load_or_raise_error_never_crash():
    good = support.orbit(keys=4).to_json()
    rng = random.Random(20)
    texts = [good[:n] for n in range(0, len(good), 7)]
    for _ in range(300):
        chars = list(good)
        for _ in range(rng.randint(1, 4)):
            chars[rng.randrange(len(chars))] = rng.choice('{}[]",:-0e9.ax \n')
        texts.append("".join(chars))
    loaded = 0
    warnings.simplefilter("ignore", UserWarning)  # mangled keys are unknown keys; pytest restores filters
    for text in texts:
        try:
            doc = campath.parse(text, "m.json")
        except campath.Error as e:
            assert str(e) and e.code
            continue
        loaded += 1
        try:
            campath.Path(doc).sample(5)
        except campath.Error as e:
            assert e.segment is not None or e.keyframe is not None or e.field
    assert 0 < loaded < len(texts)
