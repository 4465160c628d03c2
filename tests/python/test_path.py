"""campath.Path from Python: durations after a save and a C++ load, evaluate, sample (NumPy, the
frames of the one sampler), update_keyframe against a full re-bake, export."""

import json
import math

import numpy as np
import pytest

import campath
import support


def test_saved_path_has_the_same_durations_when_loaded_again(tmp_path):
    doc = support.orbit(keys=12)
    file = tmp_path / "orbit.json"
    doc.save(file)
    ours, loaded = campath.Path(doc), campath.Path(campath.load(file))
    assert ours.duration == loaded.duration > 0.0
    assert [(s.length, s.duration, s.start_time) for s in ours.segments] == \
           [(s.length, s.duration, s.start_time) for s in loaded.segments]
    assert len(ours.segments) == 11
    assert ours.segments[0].start_time == 0.0
    assert ours.duration == pytest.approx(sum(s.duration for s in ours.segments), rel=1e-12)


def test_saved_path_has_the_durations_of_camera_editor_info(tmp_path):
    if not support.cli():
        pytest.skip("camera-editor not built (CAMERA_EDITOR_BUILD_APP=OFF): compared with campath.load above")
    doc = support.orbit(keys=12)
    file = tmp_path / "orbit.json"
    doc.save(file)
    info = json.loads(support.run_cli("info", str(file)))
    path = campath.Path(doc)
    assert info["duration"] == path.duration
    assert [(s["length"], s["duration"]) for s in info["segments"]] == [(s.length, s.duration) for s in path.segments]


def test_pinned_duration_set_in_python_round_trips_and_camera_editor_info_shows_it(tmp_path):
    doc = support.orbit(keys=6)
    assert (doc.keyframes[2].duration, doc.keyframes[2].hold) == (None, 0.0)
    assert (doc.settings.duration, doc.settings.closed, doc.settings.tension) == (None, False, 0.0)
    key = doc.keyframes[2]
    key.duration = 4.5
    doc.keyframes[2] = key
    key = doc.keyframes[4]
    key.hold = 0.75
    doc.keyframes[4] = key
    doc.settings.tension = 0.25
    file = tmp_path / "pinned.json"
    doc.save(file)
    assert '"duration": 4.5' in file.read_text() and '"hold": 0.75' in file.read_text()
    loaded = campath.load(file)
    assert loaded == doc and loaded.keyframes[2].duration == 4.5 and loaded.keyframes[1].duration is None
    assert loaded.keyframes[4].hold == 0.75 and loaded.settings.tension == 0.25
    path = campath.Path(loaded)
    assert path.segments[2].duration == pytest.approx(4.5, rel=1e-12)
    assert path.solved_velocity(2) != doc.keyframes[2].velocity  # solved for the pin
    assert path.solved_velocity(4) == 0.0 and path.solved_velocity(-1) == path.solved_velocity(5)
    with pytest.raises(IndexError):
        path.solved_velocity(6)
    if not support.cli():
        pytest.skip("camera-editor not built (CAMERA_EDITOR_BUILD_APP=OFF): the round trip is checked with campath.load")
    info = json.loads(support.run_cli("info", str(file)))
    assert info["segments"][2]["pinned"] is True and info["segments"][1]["pinned"] is False
    assert info["segments"][2]["duration"] == pytest.approx(4.5, rel=1e-12)
    assert info["segments"][2]["duration"] == path.segments[2].duration
    assert info["segments"][2]["v0"] == path.solved_velocity(2)
    assert [(h["keyframe"], h["duration"]) for h in info["holds"]] == [(4, 0.75)]


def test_total_duration_and_closed_loop_from_python():
    doc = support.orbit(keys=5)
    doc.settings.closed = True
    assert len(campath.Path(doc).segments) == 5
    doc.settings.duration = 30.0
    assert campath.Path(doc).duration == pytest.approx(30.0, rel=1e-12)
    doc.settings.duration = None
    assert campath.Settings(closed=True, duration=2.0, tension=-0.5) == \
        campath.Settings(tension=-0.5, duration=2.0, closed=True)


def test_end_tangents_reflected_keeps_an_open_arc_on_its_circle():
    doc = support.orbit(keys=8)  # an open arc of 8 keys, 360/7 degrees apart, on a circle of radius 10
    for i in range(len(doc.keyframes)):
        k = doc.keyframes[i]
        k.tangent_length = 4.0 * 10.0 * math.tan(2.0 * math.pi / 7 / 4)  # the circle's Hermite tangent
        doc.keyframes[i] = k
    assert doc.settings.end_tangents == "chord"
    def worst_radius_error(d):
        p = campath.Path(d).sample(30.0)["position"]
        return float(np.max(np.abs(np.hypot(p[:, 0], p[:, 2]) - 10.0)))
    chord = worst_radius_error(doc)
    doc.settings.end_tangents = "reflected"
    assert doc.settings.end_tangents == "reflected"
    reflected = worst_radius_error(doc)
    assert reflected < chord / 10
    with pytest.raises(campath.Error) as raised:
        doc.settings.end_tangents = "bessel"
    assert raised.value.field == "settings.endTangents" and raised.value.code == "unknown_value"
    assert campath.Settings(end_tangents="reflected") == campath.Settings(end_tangents="reflected")
    assert campath.Settings(end_tangents="reflected") != campath.Settings()


def test_evaluate_gives_a_pose():
    path = campath.Path(support.orbit())
    pose = path.evaluate(path.duration / 3)
    f, u, r = (np.array(v) for v in (pose.forward, pose.up, pose.right))
    assert np.linalg.norm(f) == pytest.approx(1.0) and np.dot(f, u) == pytest.approx(0.0, abs=1e-12)
    assert np.allclose(np.cross(f, u), r)
    assert np.linalg.norm(np.array(pose.position) - (0.0, 2.0, 0.0)) == pytest.approx(10.0, rel=0.05)
    assert pose.speed == pytest.approx(3.0)
    assert 50.0 < pose.fov < 57.0
    assert path.evaluate(-5.0).position == path.evaluate(0.0).position == path.document.keyframes[0].position
    assert "Pose(position=" in repr(pose) and "Path(keyframes=8" in repr(path)


def test_sample_is_evaluate_at_the_frame_times():
    path = campath.Path(support.orbit())
    s = path.sample(24)
    n = len(s["time"])
    assert n == int(path.duration * 24) + 2  # k / 24 up to the duration, then the duration
    assert s["time"][0] == 0.0 and s["time"][-1] == path.duration
    assert np.array_equal(s["time"][:-1], np.arange(n - 1) / 24.0)
    for name, shape in (("position", (n, 3)), ("look_at", (n, 3)), ("forward", (n, 3)), ("up", (n, 3)), ("fov", (n,))):
        assert s[name].shape == shape and s[name].dtype == np.float64 and s[name].flags.c_contiguous
    for i in (0, 7, n // 2, n - 1):
        pose = path.evaluate(s["time"][i])
        assert tuple(s["position"][i]) == pose.position and tuple(s["look_at"][i]) == pose.look_at
        assert tuple(s["forward"][i]) == pose.forward and tuple(s["up"][i]) == pose.up
        assert s["fov"][i] == pose.fov


def test_sample_of_an_empty_path_and_a_still_camera():
    empty = campath.Path(campath.Document()).sample(30)
    assert empty["time"].shape == (0,) and empty["position"].shape == (0, 3)
    still = campath.Path(campath.Document([campath.Keyframe(position=(1, 2, 3), look_at=(0, 0, 0))])).sample(30)
    assert list(still["time"]) == [0.0] and tuple(still["position"][0]) == (1.0, 2.0, 3.0)


def test_path_is_a_snapshot_of_the_document():
    doc = support.orbit()
    path = campath.Path(doc)
    duration = path.duration
    doc.keyframes.clear()
    assert path.duration == duration and len(path.document.keyframes) == 8


def test_update_keyframe_equals_a_full_bake():
    doc = support.orbit(keys=20)
    path = campath.Path(doc)
    k = doc.keyframes[9]
    k.position = (k.position[0], 5.0, k.position[2])
    k.velocity = 1.5
    path.update_keyframe(9, k)
    doc.keyframes[9] = k
    rebuilt = campath.Path(doc)
    assert path.document == doc
    assert path.duration == rebuilt.duration
    a, b = path.sample(30), rebuilt.sample(30)
    assert all(np.array_equal(a[name], b[name]) for name in a)


@pytest.mark.parametrize("format,name", [("gltf", "orbit.gltf"), ("gltf", "orbit.glb"), ("nerfstudio", "camera_path.json"), ("csv", "orbit.csv"), ("chan", "orbit.chan")])
def test_export_writes_the_frames_of_sample(tmp_path, format, name):
    doc = support.orbit()
    out = tmp_path / name
    frames = campath.export(doc, out, format=format, fps=24.0, size=(640, 480))
    duration = campath.Path(doc).duration
    if format == "nerfstudio":
        # The viewer's own writer: floor(duration x fps) frames at i x duration / frames.
        assert frames == int(duration * 24.0)
    elif format == "chan":
        assert frames == int(duration * 24.0) + 1  # whole frames k / fps up to the duration
    else:
        assert frames == len(campath.Path(doc).sample(24)["time"])
    data = out.read_bytes()
    if name.endswith(".glb"):
        assert data[:4] == b"glTF"
    elif format == "gltf":
        assert json.loads(data)["cameras"][0]["perspective"]["aspectRatio"] == pytest.approx(640 / 480)
    elif format == "nerfstudio":
        assert len(json.loads(data)["camera_path"]) == frames
        assert json.loads(data)["seconds"] == pytest.approx(duration, rel=1e-12)
    elif format == "chan":
        rows = data.decode().splitlines()
        assert len(rows) == frames and rows[0].split()[0] == "1" and len(rows[0].split()) == 8
    else:
        rows = data.decode().splitlines()
        assert rows[0] == "time,px,py,pz,lx,ly,lz,fx,fy,fz,ux,uy,uz,fov" and len(rows) == frames + 1
    assert campath.export(campath.Path(doc), out, format=format, fps=24.0, size=(640, 480)) == frames
