#!/usr/bin/python3
"""Checks with meshio that `dmo optimize` and `dmo convert` keep the user's
point and cell data arrays.

Usage: data_arrays_cli_check.py PATH_TO_DMO_CLI

A jittered tetrahedral cube with three cell arrays (Int32, Float64, a
3-component Float32) and two point arrays (Float64, Int64) is written by
meshio as VTU and as Gmsh 4.1 ($NodeData / $ElementData). After
`dmo optimize` (which moves vertices) meshio reads the output: every array is
there with its name, shape and (VTU) dtype, and the values are bit-identical
(point data is not re-interpolated at moved vertices). VTU -> msh -> VTU by
`dmo convert` keeps the arrays' values; writing OFF or Medit warns, naming each array.

Exit status: 0 all good, 1 a failure (printed), 77 skipped (no meshio/numpy).
"""
import os
import subprocess
import sys
import tempfile
import warnings

SKIP = 77
try:
    import numpy as np
    import meshio
except Exception as exc:  # pragma: no cover - depends on the machine
    print(f"SKIP: meshio/numpy not importable ({exc})")
    sys.exit(SKIP)

warnings.filterwarnings("ignore")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def tet_cube(n, rng):
    idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i  # noqa: E731
    g = np.linspace(0.0, 1.0, n + 1)
    points = np.array([[x, y, z] for z in g for y in g for x in g])
    interior = np.all((points > 1e-9) & (points < 1 - 1e-9), axis=1)
    points[interior] += 0.3 / n * rng.uniform(-1, 1, (interior.sum(), 3))
    tets = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                c = [idx(i + (v & 1), j + (v >> 1 & 1), k + (v >> 2 & 1)) for v in range(8)]
                for a, b in ((1, 3), (3, 2), (2, 6), (6, 4), (4, 5), (5, 1)):  # Kuhn: around the 0-7 diagonal
                    tets.append((c[0], c[a], c[b], c[7]))
    return points, np.array(tets)


def fix_orientation(points, tets):
    p = points[tets]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[vol < 0] = tets[vol < 0][:, [0, 2, 1, 3]]
    return tets


def dmo(*args):
    return subprocess.run([sys.argv[1], *args], capture_output=True, text=True)


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def cell_array(mesh, name):
    return np.concatenate([np.asarray(v) for v in mesh.cell_data[name]])


def main():
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        print("SKIP: no dmo CLI given")
        return SKIP
    rng = np.random.default_rng(7)
    points, tets = tet_cube(3, rng)
    tets = fix_orientation(points, tets)
    n = len(tets)
    cell_data = {
        # Two materials (the first layer of cells and the rest): an interface that slides.
        "material": [np.where(points[tets].mean(axis=1)[:, 0] < 1.0 / 3.0, -70001, 140002).astype(np.int32)],
        "heat": [np.sqrt(np.arange(n, dtype=np.float64)) / 7.0],
        "flux": [rng.standard_normal((n, 3)).astype(np.float32)],
    }
    point_data = {
        "temperature": np.cos(points[:, 0] * 3.0) + 1e-17,
        "label": np.arange(len(points), dtype=np.int64) * 3 - 5,
    }
    mesh = meshio.Mesh(points, [("tetra", tets)], point_data=point_data, cell_data=cell_data)
    with tempfile.TemporaryDirectory() as tmp:
        path = lambda name: os.path.join(tmp, name)  # noqa: E731

        # VTU through optimize: types and bits kept.
        meshio.write(path("in.vtu"), mesh)
        r = dmo("optimize", path("in.vtu"), "-o", path("out.vtu"), "--quiet")
        check(r.returncode == 0, f"optimize vtu failed: {r.stderr}")
        out = meshio.read(path("out.vtu"))
        check(not np.array_equal(out.points, points), "optimize moved no vertex (the test needs moves)")
        for name, values in cell_data.items():
            check(name in out.cell_data and same_bits(cell_array(out, name), values[0]),
                  f"vtu cell array {name} changed by optimize")
        for name, values in point_data.items():
            check(name in out.point_data and same_bits(out.point_data[name], values),
                  f"vtu point array {name} changed by optimize")

        # Gmsh 4.1 through optimize: $NodeData / $ElementData values kept (as doubles).
        meshio.write(path("in.msh"), mesh, file_format="gmsh", binary=False)
        r = dmo("optimize", path("in.msh"), "-o", path("out.msh"), "--quiet")
        check(r.returncode == 0, f"optimize msh failed: {r.stderr}")
        text = open(path("out.msh")).read()
        # The three cell arrays and the element quality.
        check(text.count("$NodeData") == 2 and text.count("$ElementData") == 4,
              "optimize msh: expected 2 $NodeData and 4 $ElementData sections")
        out, given = meshio.read(path("out.msh")), meshio.read(path("in.msh"))  # meshio's text may round
        for name in cell_data:
            got = cell_array(out, name) if name in out.cell_data else None
            check(got is not None and same_bits(got, cell_array(given, name)), f"msh cell array {name} changed by optimize")
        for name in point_data:
            got = out.point_data.get(name)
            check(got is not None and same_bits(got, given.point_data[name]), f"msh point array {name} changed by optimize")

        # VTU -> msh -> VTU by convert.
        for binary in ([], ["--binary"]):
            r1 = dmo("convert", path("in.vtu"), path("mid.msh"), *binary)
            r2 = dmo("convert", path("mid.msh"), path("back.vtu"), *binary)
            check(r1.returncode == 0 and r2.returncode == 0, f"convert vtu/msh failed: {r1.stderr}{r2.stderr}")
            back = meshio.read(path("back.vtu"))
            for name, values in cell_data.items():
                check(name in back.cell_data and
                      same_bits(cell_array(back, name).astype(np.float64), values[0].astype(np.float64)),
                      f"vtu->msh->vtu{' binary' if binary else ''}: cell array {name} changed")
            for name, values in point_data.items():
                check(name in back.point_data and
                      same_bits(back.point_data[name].astype(np.float64), values.astype(np.float64)),
                      f"vtu->msh->vtu{' binary' if binary else ''}: point array {name} changed")

        # OFF (a triangle surface) and Medit cannot carry arrays: one warning
        # per array, naming it and the format.
        tris = np.array([(0, 1, 2), (1, 3, 2)])
        surf = meshio.Mesh(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.2]], dtype=float), [("triangle", tris)],
                           point_data={"temperature": np.arange(4.0)}, cell_data={"material": [np.array([3, 4], np.int32)]})
        meshio.write(path("surf.vtu"), surf)
        for source, target, names in (("surf.vtu", "out.off", ["temperature", "material"]),
                                      ("in.vtu", "out.mesh", list(cell_data) + list(point_data))):
            r = dmo("convert", path(source), path(target))
            check(r.returncode == 0, f"convert to {target} failed: {r.stderr}")
            fmt = target.split(".")[1]
            warned = [line for line in r.stderr.splitlines() if line.startswith("warning:") and f"{fmt} files" in line]
            check(len(warned) == len(names), f"{target}: expected {len(names)} warnings: {r.stderr}")
            for name in names:
                check(any(f"'{name}'" in line for line in warned), f"no warning names array {name} for {fmt}: {r.stderr}")
        r = dmo("convert", path("in.vtu"), path("again.vtu"))
        check(r.returncode == 0 and "warning" not in r.stderr, f"vtu to vtu warned: {r.stderr}")

    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("data arrays kept through optimize and convert")
    return 0


if __name__ == "__main__":
    sys.exit(main())
