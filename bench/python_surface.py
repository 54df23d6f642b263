#!/usr/bin/python3
"""bench/python_surface.py [BUILD_PYTHON_DIR]: the cost of a given surface as a
Python projector beside the same surface built in (sphere:0,0,0,1), on the
unit hemisphere of data/ with its vertices moved on the sphere; one
thread, best of 3; prints seconds, vertex updates per second and the ratio.
The default BUILD_PYTHON_DIR is build/ci/python. Run from the repository root."""
import sys
import time

import numpy as np

sys.path.insert(0, sys.argv[1] if len(sys.argv) > 1 else "build/ci/python")
import dmo  # noqa: E402


def to_sphere(x):
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def moved_hemisphere():
    mesh = dmo.read("data/hemisphere.off")
    rng = np.random.default_rng(3)
    p = mesh.points + 0.01 * rng.uniform(-1, 1, mesh.points.shape)
    p[np.abs(mesh.points[:, 2]) < 1e-9, 2] = 0
    mesh.points = to_sphere(p)
    return mesh


def best_of_3(**surface):
    best = None
    for _ in range(3):
        mesh = moved_hemisphere()
        t0 = time.perf_counter()
        report = dmo.optimize(mesh, threads=1, **surface)
        seconds = time.perf_counter() - t0
        if best is None or seconds < best[0]:
            best = (seconds, report["vertex_updates"], report["after"]["min"])
    return best


builtin = best_of_3(surface="sphere:0,0,0,1")
python = best_of_3(surface=to_sphere, surface_normal=to_sphere)
print("| surface | seconds | vertex updates | updates/s | min after |")
print("|---|---:|---:|---:|---:|")
for name, (s, u, q) in (("built in (sphere spec)", builtin), ("Python projector", python)):
    print(f"| {name} | {s:.3f} | {u} | {u / s:.0f} | {q:.4f} |")
print(f"\nPython / built in, time per update: {(python[0] / python[1]) / (builtin[0] / builtin[1]):.2f}")
