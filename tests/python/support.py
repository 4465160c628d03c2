"""Shared pieces of the Python tests: documents built in Python and the CLI, when it is built."""

import math
import os
import subprocess

import campath


def orbit(keys=8, radius=10.0, height=2.0, speed=3.0):
    """A closed-looking orbit of `keys` keyframes around the origin, looking at it (radius and
    height in scene units, speed in units per second), with a tangent length that keeps it round."""
    doc = campath.Document()
    step = 2.0 * math.pi / (keys - 1)
    for i in range(keys):
        a = i * step
        doc.keyframes.append(campath.Keyframe(
            position=(radius * math.cos(a), height, radius * math.sin(a)),
            look_at=(0.0, 0.0, 0.0),
            velocity=speed,
            tangent_length=radius * step,
            fov=50.0 + i,
            roll=0.0,
        ))
    doc.settings.tangent_mode = "catmullRom"
    return doc


def cli():
    """The camera-editor executable ctest passes in CAMERA_EDITOR_CLI, or None when the app is not built."""
    return os.environ.get("CAMERA_EDITOR_CLI") or None


def run_cli(*args):
    """stdout of `camera-editor ARGS...`; fails the test on a non-zero exit."""
    done = subprocess.run([cli(), *args], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    return done.stdout
