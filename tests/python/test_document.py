"""Document, Keyframe and Settings from Python: construction, the list-like keyframes, the live
settings view, save / load / parse round trips."""

import copy
import gc

import pytest

import campath
import support


def test_keyframe_defaults_keywords_and_repr():
    k = campath.Keyframe()
    assert (k.position, k.look_at, k.velocity, k.tangent_length, k.fov, k.roll) == ((0.0,) * 3, (0.0,) * 3, 0.0, 0.0, 60.0, 0.0)
    k = campath.Keyframe(position=[1, 2, 3], velocity=2.5)
    assert k.position == (1.0, 2.0, 3.0) and k.velocity == 2.5
    assert repr(k).startswith("Keyframe(position=(1.0, 2.0, 3.0), look_at=(0.0, 0.0, 0.0), velocity=2.5,")
    with pytest.raises(TypeError):
        campath.Keyframe(speed=3)
    with pytest.raises(TypeError):
        k.position = (1, 2)
    assert copy.copy(k) == k and copy.copy(k) is not k


def test_keyframes_behave_like_a_list():
    doc = campath.Document()
    a, b, c = (campath.Keyframe(velocity=v) for v in (1.0, 2.0, 3.0))
    doc.keyframes.append(a)
    doc.keyframes.append(c)
    doc.keyframes.insert(1, b)
    assert [k.velocity for k in doc.keyframes] == [1.0, 2.0, 3.0]
    assert len(doc.keyframes) == 3 and doc.keyframes[-1] == c
    doc.keyframes[0] = campath.Keyframe(velocity=9.0)
    assert doc.keyframes[0].velocity == 9.0
    # Items are copies: changing one does not change the document until it is assigned back.
    k = doc.keyframes[1]
    k.velocity = 7.0
    assert doc.keyframes[1].velocity == 2.0
    doc.keyframes.remove(b)
    assert [k.velocity for k in doc.keyframes] == [9.0, 3.0]
    assert doc.keyframes.pop().velocity == 3.0
    del doc.keyframes[0]
    assert len(doc.keyframes) == 0
    with pytest.raises(IndexError):
        doc.keyframes[0]
    with pytest.raises(ValueError):
        doc.keyframes.remove(a)
    doc.keyframes = [a, b]
    doc.keyframes.insert(-100, c)
    assert [k.velocity for k in doc.keyframes] == [3.0, 1.0, 2.0]
    doc.keyframes.clear()
    assert len(doc.keyframes) == 0


def test_keyframes_and_settings_views_keep_the_document_alive():
    view = support.orbit().keyframes
    settings = support.orbit().settings
    copied = campath.Path(support.orbit()).document.keyframes
    gc.collect()
    churn = [support.orbit() for _ in range(50)]  # reuses freed memory if a view dangled
    assert len(view) == 8 and view[3].fov == 53.0 and view[0].position == (10.0, 2.0, 0.0)
    assert copied[0].position == (10.0, 2.0, 0.0) and settings.tangent_mode == "catmullRom"
    assert len(churn) == 50


def test_settings_are_a_live_view_with_file_names():
    doc = campath.Document()
    doc.settings.ease_fraction = 0.1
    doc.settings.speed_profile = "sine"
    doc.settings.arc_length = "tableLerp"
    assert doc.settings == campath.Settings(ease_fraction=0.1, speed_profile="sine", arc_length="tableLerp")
    text = doc.to_json()
    assert '"speedProfile": "sine"' in text and '"arcLength": "tableLerp"' in text
    doc.settings = campath.Settings()
    assert doc.settings.speed_profile == "linear"


def test_save_load_and_parse_round_trip(tmp_path):
    doc = support.orbit()
    doc.settings.view_interpolation = "smooth"
    file = tmp_path / "orbit.json"
    doc.save(file)
    assert campath.load(file) == doc
    assert campath.load(str(file)) == doc
    assert campath.parse(doc.to_json()) == doc
    assert doc != campath.Document() and doc != "a document" and campath.Keyframe() != 0
    doc.save(file)
    assert (tmp_path / "orbit.json.bak").exists()


def test_unknown_keys_warn_but_load():
    with pytest.warns(UserWarning, match="unknown key"):
        doc = campath.parse('{"version": 1, "colour": "red", "keyframes": []}')
    assert len(doc.keyframes) == 0
