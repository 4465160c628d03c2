"""Path.sample against `camera-editor sample`: the same frames bit for bit (the CLI prints each
number with %.17g, an exact round trip, so the text must be identical)."""

import pathlib

import pytest

import campath
import support

DEMO = pathlib.Path(__file__).resolve().parents[2] / "assets" / "demo.json"

pytestmark = pytest.mark.skipif(not support.cli(), reason="camera-editor not built (CAMERA_EDITOR_BUILD_APP=OFF)")


def sample_csv(path, fps):
    """Path.sample as the CLI's CSV: time,px,py,pz,lx,ly,lz with %.17g."""
    s = campath.Path(path).sample(fps) if isinstance(path, campath.Document) else path.sample(fps)
    rows = ["time,px,py,pz,lx,ly,lz"]
    for t, p, l in zip(s["time"], s["position"], s["look_at"]):
        rows.append(",".join("%.17g" % v for v in (t, *p, *l)))
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("fps", [30.0, 24.0, 7.3])
def test_sample_of_a_python_built_path_equals_the_cli(tmp_path, fps):
    doc = support.orbit(keys=10)
    doc.settings.view_interpolation = "smooth"
    doc.settings.speed_profile = "sine"
    file = tmp_path / "orbit.json"
    doc.save(file)
    assert sample_csv(doc, fps) == support.run_cli("sample", str(file), "--fps", repr(fps))


def test_sample_of_the_demo_equals_the_cli():
    assert sample_csv(campath.Path(campath.load(DEMO)), 60.0) == support.run_cli("sample", str(DEMO), "--fps", "60")
