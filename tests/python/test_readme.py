"""The README's Python example runs as written and makes what it says."""

import pathlib
import re

import campath

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_readme_example_exports_an_orbit(tmp_path, monkeypatch):
    section = README.read_text().split("## Python\n", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})
    assert (tmp_path / "orbit.glb").read_bytes()[:4] == b"glTF"
    path = campath.Path(campath.load(tmp_path / "orbit.json"))
    assert len(path.segments) == 8 and path.duration > 0
