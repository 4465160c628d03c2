"""`cmake --install` puts the module and its stubs into the site-packages layout under the prefix,
and the installed module imports (ctest passes the build folder and the layout)."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_install_into_a_fresh_prefix(tmp_path):
    build, site = os.environ.get("CAMPATH_BUILD_DIR"), os.environ.get("CAMPATH_SITE_DIR")
    if not build or not site:
        pytest.skip("run by ctest (needs CAMPATH_BUILD_DIR and CAMPATH_SITE_DIR)")
    subprocess.run([os.environ.get("CMAKE", "cmake"), "--install", build, "--prefix", str(tmp_path)],
                   check=True, capture_output=True)
    installed = tmp_path / site
    assert (installed / "campath.pyi").is_file()
    assert len(list(installed.glob("campath.*.so"))) == 1
    done = subprocess.run([sys.executable, "-c", "import campath; print(campath.__file__)"],
                          env={**os.environ, "PYTHONPATH": str(installed)}, capture_output=True, text=True, check=True)
    assert pathlib.Path(done.stdout.strip()).parent == installed
