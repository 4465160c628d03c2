"""Speed of the Python module (issue 20): Path.sample(fps=60) of a 1,000-key path against the C++
campath::sampleFrames of the same frames (sample_timing), and one Path.evaluate call from a
Python loop. Run from the repository root after building both:
  PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_sample_bench.py build/tests/bench/sample_timing
Prints the figures and the ratio; best of REPEATS runs each (no assertion: a benchmark, not a test)."""

import json
import math
import random
import subprocess
import sys
import tempfile
import time

import campath

KEYS = 1000
FPS = 60.0
REPEATS = 20


def wandering_path(keys, seed=1):
    """A seeded flight of `keys` keys: steps of 3..20 units, velocities 0.5..12, tangent lengths
    0.3..1.5 times the step, looking ahead with noise 2..40 units away, fov 30..90, roll -20..20."""
    rng = random.Random(seed)
    doc = campath.Document()
    x = y = z = 0.0
    heading = 0.0
    for _ in range(keys):
        step = rng.uniform(3.0, 20.0)
        heading += rng.uniform(-0.8, 0.8)
        x, y, z = x + step * math.cos(heading), y + rng.uniform(-1.0, 1.0), z + step * math.sin(heading)
        look = rng.uniform(2.0, 40.0)
        aim = heading + rng.uniform(-0.5, 0.5)
        doc.keyframes.append(campath.Keyframe(
            position=(x, y, z), look_at=(x + look * math.cos(aim), y + rng.uniform(-3, 3), z + look * math.sin(aim)),
            velocity=rng.uniform(0.5, 12.0), tangent_length=step * rng.uniform(0.3, 1.5),
            fov=rng.uniform(30.0, 90.0), roll=rng.uniform(-20.0, 20.0)))
    return doc


def best_of(repeats, run):
    """The smallest wall time of `repeats` calls of run() (seconds)."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    doc = wandering_path(KEYS)
    path = campath.Path(doc)
    frames = len(path.sample(FPS)["time"])
    python_sample = best_of(REPEATS, lambda: path.sample(FPS))
    print(f"path: {KEYS} keys, {path.duration:.1f} s, {frames} frames at {FPS:g} fps")
    print(f"Path.sample({FPS:g}):          {python_sample * 1e3:8.2f} ms  ({python_sample / frames * 1e9:6.1f} ns/frame)")

    times = path.sample(FPS)["time"].tolist()
    evaluate = path.evaluate

    def loop():
        for t in times:
            evaluate(t)

    python_loop = best_of(3, loop)
    print(f"evaluate from a Python loop: {python_loop / frames * 1e9:8.1f} ns/call ({python_loop * 1e3:.1f} ms for all frames)")

    if len(sys.argv) > 1:
        with tempfile.NamedTemporaryFile(suffix=".json") as file:
            doc.save(file.name)
            done = subprocess.run([sys.argv[1], file.name, str(FPS), str(REPEATS)], capture_output=True, text=True, check=True)
        cpp = json.loads(done.stdout)
        assert cpp["frames"] == frames, (cpp, frames)
        print(f"C++ sampleFrames({FPS:g}):     {cpp['best_seconds'] * 1e3:8.2f} ms  ({cpp['best_seconds'] / frames * 1e9:6.1f} ns/frame)")
        print(f"ratio Python / C++:          {python_sample / cpp['best_seconds']:8.2f}")


if __name__ == "__main__":
    main()
