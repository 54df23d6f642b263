#!/usr/bin/python3
"""Tests of the `dmo` Python module (python/), standard library unittest only.

Run with the module's build folder on the import path, e.g.
    PYTHONPATH=build/ci/python python3 tests/python/test_bindings.py
(ctest does this: the `python_bindings` test), with the tests of
test_api.py and test_meshio.py. Exit status 77: skipped because numpy is
missing.
"""
import copy
import os
import sys
import tempfile
import unittest

SKIP = 77

try:
    import numpy as np
except ImportError as exc:  # pragma: no cover - depends on the machine
    print(f"SKIP: numpy not importable ({exc})")
    sys.exit(SKIP)

import dmo

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data")


# ---------------------------------------------------------------------------
# Test meshes, built in numpy with a fixed seed (the same mesh every run).

def planar_grid(n=12, jitter=0.3, seed=1):
    """Unit square, n x n squares split into two triangles, interior points
    moved by up to `jitter` of the spacing in x and y."""
    h = 1.0 / n
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    points = np.stack([i.ravel() * h, j.ravel() * h], axis=1)
    interior = ((i > 0) & (i < n) & (j > 0) & (j < n)).ravel()
    rng = np.random.default_rng(seed)
    points[interior] += rng.uniform(-jitter * h, jitter * h, size=(interior.sum(), 2))
    idx = lambda a, b: a * (n + 1) + b  # noqa: E731
    a, b = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a, b = a.ravel(), b.ravel()
    lower = np.stack([idx(a, b), idx(a + 1, b), idx(a + 1, b + 1)], axis=1)
    upper = np.stack([idx(a, b), idx(a + 1, b + 1), idx(a, b + 1)], axis=1)
    return points, np.concatenate([lower, upper]), interior


def tet_cube(n=8, jitter=0.12, seed=2):
    """Unit cube, n^3 cubes split into 6 tetrahedra each (Freudenthal: one per
    path along the axes from corner 000 to 111, conforming across cubes),
    positively oriented; interior points jittered by up to `jitter` of the
    spacing per axis. Returns points, tets and the boundary mask."""
    h = 1.0 / n
    g = np.stack(np.meshgrid(*[np.arange(n + 1)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    points = g * h
    boundary = ((g == 0) | (g == n)).any(axis=1)
    rng = np.random.default_rng(seed)
    points[~boundary] += rng.uniform(-jitter * h, jitter * h, size=((~boundary).sum(), 3))
    idx = lambda c: (c[:, 0] * (n + 1) + c[:, 1]) * (n + 1) + c[:, 2]  # noqa: E731
    base = np.stack(np.meshgrid(*[np.arange(n)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    unit = np.eye(3, dtype=int)
    tets = []
    for perm in [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]:
        c1 = base + unit[perm[0]]
        c2 = c1 + unit[perm[1]]
        tets.append(np.stack([idx(base), idx(c1), idx(c2), idx(c2 + unit[perm[2]])], axis=1))
    tets = np.concatenate(tets)
    p = points[tets]
    volume = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    tets[volume < 0] = tets[volume < 0][:, [0, 2, 1, 3]]
    return points, tets, boundary


def volume_mesh():
    """A hexahedron, a prism beside it, a pyramid on top (Gmsh's node orders,
    positively oriented), a tetrahedron on the prism and a boundary triangle.
    Returns points, hexes, prisms, pyramids and the mesh, built from k = 8,
    6 and 5 columns without a type name."""
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1],
                       [0, 1, 1], [2, 0, 0], [2, 0, 1], [0.5, 0.5, 1.7], [1.3, 0.3, 1.6]], dtype=float) * 0.3
    hexes = np.array([[0, 1, 2, 3, 4, 5, 6, 7]])
    prisms = np.array([[1, 8, 2, 5, 9, 6]])
    pyramids = np.array([[4, 5, 6, 7, 10]])
    mesh = dmo.Mesh(points, hexes)
    mesh.add_elements(prisms)
    mesh.add_elements(pyramids)
    mesh.add_elements([[5, 9, 6, 11]], type="tetrahedron")
    mesh.add_elements([[1, 2, 8]])
    return points, hexes, prisms, pyramids, mesh


def data_path(name):
    return os.path.join(DATA, name)


def points_3d(points):
    return np.column_stack([points, np.zeros(len(points))]) if points.shape[1] == 2 else points


# ---------------------------------------------------------------------------

class MeshTest(unittest.TestCase):
    def test_construct_and_read_back(self):
        points, tris, _ = planar_grid()
        mesh = dmo.Mesh(points, tris)
        self.assertEqual(mesh.primary_type, "triangle")
        self.assertEqual(mesh.dimension, 2)
        self.assertEqual((mesh.num_points, mesh.num_elements), (len(points), len(tris)))
        got = mesh.points
        self.assertEqual((got.dtype, got.shape), (np.float64, (len(points), 3)))
        self.assertTrue(np.array_equal(got, points_3d(points)))
        elements = mesh.elements()
        self.assertEqual((elements.dtype, elements.shape), (np.int32, tris.shape))
        self.assertTrue(np.array_equal(elements, tris))
        self.assertTrue(np.array_equal(mesh.elements("triangle"), tris))
        self.assertEqual(mesh.elements("tetrahedron").shape, (0, 4))
        self.assertIn("triangle", repr(mesh))

    def test_points_are_copies_and_settable(self):
        points, tets, _ = tet_cube(n=3)
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        got = mesh.points
        got[0] = 42.0
        self.assertTrue(np.array_equal(mesh.points, points))
        moved = points * 2.0
        mesh.points = moved
        self.assertTrue(np.array_equal(mesh.points, moved))
        twin = copy.copy(mesh)
        twin.points = points
        self.assertTrue(np.array_equal(mesh.points, moved))

    def test_quads_and_tets_need_their_type(self):
        points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
        quad = dmo.Mesh(points, [[0, 1, 2, 3]], type="quad")
        self.assertEqual(quad.primary_type, "quad")
        with self.assertRaises(ValueError):
            dmo.Mesh(points, [[0, 1, 2, 3]])
        with self.assertRaises(ValueError):
            dmo.Mesh(points, [[0, 1, 2]], type="tetrahedron")
        with self.assertRaises(ValueError):
            dmo.Mesh(points, [[0, 1, 2, 3]], type="hexahedron")

    def test_volume_kinds(self):
        points, hexes, prisms, pyramids, mesh = volume_mesh()
        self.assertEqual(mesh.element_types, ["hexahedron", "prism", "pyramid", "tetrahedron", "triangle"])
        for name, elements in (("hexahedron", hexes), ("prism", prisms), ("pyramid", pyramids)):
            got = mesh.elements(name)
            self.assertEqual((got.dtype, got.shape), (np.int32, elements.shape), name)
            self.assertTrue(np.array_equal(got, elements), name)
            self.assertIn(f"1 {name}", repr(mesh))
        for name, k in (("prism", 6), ("pyramid", 5), ("hexahedron", 8)):
            self.assertEqual(dmo.Mesh(points, np.arange(k).reshape(1, k), type=name).element_types, [name])
            with self.assertRaises(ValueError, msg=name):
                dmo.Mesh(points, np.arange(k - 1).reshape(1, k - 1), type=name)
            with self.assertRaises(ValueError, msg=name):  # volume elements need 3D points
                dmo.Mesh(points[:, :2], np.arange(k).reshape(1, k))
        with self.assertRaisesRegex(ValueError, "1 to 6 or 8 columns"):
            dmo.Mesh(points, np.arange(7).reshape(1, 7))
        # meshio's and VTK's names: wedge is a prism in meshio's (= Gmsh's) node order.
        self.assertTrue(np.array_equal(mesh.elements("wedge"), prisms))
        self.assertTrue(np.array_equal(mesh.elements("tetra"), mesh.elements("tetrahedron")))
        with self.assertRaisesRegex(ValueError, "hexahedron, prism, pyramid"):
            mesh.elements("wedge6")

    def test_volume_kinds_measured_and_optimised_together(self):
        points, hexes, prisms, pyramids, mesh = volume_mesh()
        self.assertEqual(mesh.optimised_types, ["tetrahedron", "hexahedron", "prism", "pyramid"])
        self.assertEqual(mesh.num_elements, 4)
        q = dmo.quality(mesh)
        self.assertEqual(q.shape, (4,))
        self.assertAlmostEqual(q[0], 1.0, places=12)  # the cube
        self.assertTrue(np.all(q > 0))
        # A free vertex (the pyramid's apex, the tet's tip) pushed off: optimising brings the minimum back up.
        moved = points.copy()
        moved[10] += [0.12, -0.05, -0.1]
        moved[11] += [-0.1, 0.1, 0.05]
        mesh.points = moved
        before = dmo.quality(mesh).min()
        dmo.optimize(mesh, boundary="fixed")
        after = dmo.quality(mesh)
        self.assertGreaterEqual(after.min(), before)
        self.assertTrue(np.all(after > 0))

    def test_add_elements(self):
        points, tets, _ = tet_cube(n=2)
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        mesh.add_elements([[0, 1]])
        self.assertEqual(mesh.element_types, ["tetrahedron", "line"])
        self.assertTrue(np.array_equal(mesh.elements("line"), [[0, 1]]))
        self.assertEqual(mesh.primary_type, "tetrahedron")

    def test_bad_input_raises(self):
        points, tris, _ = planar_grid(n=3)
        bad = points.copy()
        bad[5, 1] = np.nan
        with self.assertRaises(ValueError):
            dmo.Mesh(bad, tris)
        with self.assertRaises(dmo.InputError):
            dmo.Mesh(np.where(bad == bad, bad, np.inf), tris)
        for index in (len(points), -1, 2**40):
            out_of_range = tris.copy()
            out_of_range[2, 1] = index
            with self.assertRaises(ValueError, msg=f"index {index}"):
                dmo.Mesh(points, out_of_range)
        with self.assertRaises(ValueError):
            dmo.Mesh(np.zeros((4, 4)), tris)
        with self.assertRaises(ValueError):
            dmo.Mesh(points, np.zeros((0, 3), dtype=int))
        with self.assertRaises(TypeError):
            dmo.Mesh(points, tris.astype(float))
        with self.assertRaises(TypeError):
            dmo.Mesh([["a", "b"]], tris)
        mesh = dmo.Mesh(points, tris)
        with self.assertRaises(ValueError):
            mesh.points = bad
        with self.assertRaises(ValueError):
            mesh.points = points[:-1]
        self.assertTrue(np.array_equal(mesh.points, points_3d(points)))


class OptionsTest(unittest.TestCase):
    def test_defaults_are_the_library_defaults(self):
        o = dmo.OptimizeOptions()
        expected = dict(metric="mean_ratio", grid=8, depth=3, initial_scale=0.5, max_recenters=4,
                        max_iterations=100, tolerance=1e-4, stall_sweeps=3, min_improvement=0.0,
                        focus=0.1, polish_sweeps=2, boundary="slide", surface_tolerance=0.15,
                        surface_tolerance_diagonal=1.5e-3, boundary_tolerance=0.6,
                        boundary_tolerance_diagonal=3e-3, boundary_offset=False, hausdorff=0.0, feature_angle=40.0,
                        min_feature_edges=40, threads=0, fast_path=True, active_set=True)
        self.assertEqual(o.to_dict(), expected)
        self.assertIsNone(o.progress)

    def test_keywords(self):
        o = dmo.OptimizeOptions(boundary="fixed", grid=5, metric="min_angle", threads=1)
        self.assertEqual((o.boundary, o.grid, o.metric, o.threads), ("fixed", 5, "min_angle", 1))
        self.assertEqual(dmo.OptimizeOptions(**o.to_dict()).to_dict(), o.to_dict())
        o.focus = 0.0
        self.assertEqual(o.focus, 0.0)
        self.assertIn("grid=5", repr(o))

    def test_bad_names_and_values(self):
        with self.assertRaises(TypeError):
            dmo.OptimizeOptions(gird=8)
        with self.assertRaises(TypeError):
            dmo.OptimizeOptions(grid="8")
        with self.assertRaises(ValueError):
            dmo.OptimizeOptions(metric="nope")
        with self.assertRaises(ValueError):
            dmo.OptimizeOptions(boundary="loose")
        with self.assertRaises(TypeError):
            dmo.OptimizeOptions(progress=3)
        points, tris, _ = planar_grid(n=4)
        mesh = dmo.Mesh(points, tris)
        before = mesh.points
        with self.assertRaises(TypeError):
            dmo.optimize(mesh, bogus=1)
        with self.assertRaises(TypeError):
            dmo.optimize(mesh, 42)
        for bad in (dict(grid=1), dict(threads=-1), dict(tolerance=-1.0), dict(metric="radius_ratio_x")):
            with self.assertRaises(ValueError, msg=str(bad)):
                dmo.optimize(mesh, **bad)
        with self.assertRaises(dmo.OptionError):
            dmo.optimize(mesh, dmo.OptimizeOptions(grid=100))
        self.assertTrue(np.array_equal(mesh.points, before))

    def test_every_table_entry_is_a_keyword(self):
        defaults = dmo.OptimizeOptions().to_dict()
        python = [e for e in dmo.OPTIONS if e["python"]]
        self.assertEqual(set(defaults), {e["name"] for e in python})
        for entry in python:
            self.assertEqual(defaults[entry["name"]], entry["default"], entry["name"])
            self.assertIs(type(defaults[entry["name"]]), {"int": int, "float": float, "bool": bool, "str": str}[entry["type"]])
            doc = getattr(dmo.OptimizeOptions, entry["name"]).__doc__
            self.assertIn(entry["help"], doc)
            self.assertIn(entry["name"] + ": ", dmo.optimize.__doc__)

    def test_every_out_of_range_value_is_refused(self):
        points, tris, _ = planar_grid(n=4)
        mesh = dmo.Mesh(points, tris)
        before = mesh.points
        for entry in dmo.OPTIONS:
            if entry["type"] not in ("int", "float") or not entry["python"]:
                continue
            step = 1 if entry["type"] == "int" else max(1e-3 * (entry["max"] - entry["min"]), 1e-9)
            for bad in (entry["min"] - step, entry["max"] + step):
                value = int(bad) if entry["type"] == "int" else bad
                with self.assertRaises(dmo.OptionError, msg=f"{entry['name']}={value}") as caught:
                    dmo.optimize(mesh, **{"max_iterations": 1, entry["name"]: value})
                self.assertTrue(str(caught.exception).startswith(entry["name"] + " must be within"), caught.exception)
        self.assertTrue(np.array_equal(mesh.points, before))


class OptimizeTest(unittest.TestCase):
    def check_improves(self, mesh, **options):
        q0 = dmo.quality(mesh)
        report = dmo.optimize(mesh, **options)
        q1 = dmo.quality(mesh)
        self.assertGreaterEqual(q1.min(), q0.min())
        self.assertEqual(report["inverted_after"], 0)
        self.assertTrue((q1 > 0).all())
        self.assertEqual(len(report["history"]), report["iterations"])
        return report, q0, q1

    def test_planar_triangles(self):
        points, tris, interior = planar_grid()
        mesh = dmo.Mesh(points, tris)
        self.assertGreater(dmo.quality(mesh).min(), 0)
        report, q0, q1 = self.check_improves(mesh, threads=1)
        self.assertGreater(q1.min(), q0.min())
        after = mesh.points
        self.assertTrue((after[:, 2] == 0).all())
        # Sliding boundary points stay exactly on the straight sides.
        for axis in (0, 1):
            for side in (0.0, 1.0):
                on_side = points[:, axis] == side
                self.assertTrue((after[on_side, axis] == side).all())
        for key in ("iterations", "vertex_updates", "seconds", "setup_seconds", "setup_phases", "colors",
                    "threads", "stop_reason", "vertices", "inverted_before", "inverted_after", "inverted_elements",
                    "history", "warnings"):
            self.assertIn(key, report)
        self.assertEqual(report["threads"], 1)
        self.assertTrue(set(report["history"][0]) >= {"sweep", "min_quality", "mean_quality", "updates", "moved"})
        self.assertAlmostEqual(report["history"][-1]["min_quality"], q1.min(), places=12)

    def test_folded_planar_grid_is_untangled(self):
        points, tris, interior = planar_grid()
        folded = points.copy()
        v = int(np.flatnonzero(interior)[0])
        folded[v, :2] += 3.0 * np.linalg.norm(points[1] - points[0])  # far across its neighbours
        mesh = dmo.Mesh(folded, tris)
        self.assertGreater(dmo.quality_stats(mesh)["inverted"], 0)
        report = dmo.optimize(mesh, boundary="fixed", threads=2)
        self.assertGreater(report["inverted_before"], 0)
        self.assertEqual(report["inverted_after"], 0)
        self.assertEqual(report["inverted_elements"], [])
        self.assertTrue((dmo.quality(mesh) > 0).all())
        lo, hi = folded.min(axis=0), folded.max(axis=0)
        inside = (mesh.points[:, :2] >= lo - 0.02) & (mesh.points[:, :2] <= hi + 0.02)
        self.assertTrue(inside.all())

    def test_tet_cube_fixed_boundary_is_bit_identical(self):
        points, tets, boundary = tet_cube()
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        self.assertGreater(dmo.quality(mesh).min(), 0)
        _, q0, q1 = self.check_improves(mesh, boundary="fixed")
        self.assertGreater(q1.min(), q0.min())
        after = mesh.points
        self.assertTrue(np.array_equal(after[boundary], points[boundary]))
        self.assertFalse(np.array_equal(after[~boundary], points[~boundary]))
        self.assertTrue(np.array_equal(mesh.elements(), tets))

    def test_tet_cube_sliding_boundary(self):
        points, tets, _ = tet_cube()
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        options = dmo.OptimizeOptions(boundary="slide", max_iterations=20)
        self.check_improves(mesh, **options.to_dict())

    def test_threads_do_not_change_results(self):
        points, tets, _ = tet_cube()
        meshes = [dmo.Mesh(points, tets, type="tetrahedron"), dmo.read(data_path("cube_tet.msh")),
                  dmo.Mesh(*planar_grid(n=30)[:2])]
        for mesh in meshes:
            one, two = mesh.copy(), mesh.copy()
            r1 = dmo.optimize(one, threads=1)
            r2 = dmo.optimize(two, {"threads": 2})
            self.assertEqual((r1["threads"], r2["threads"]), (1, 2))
            self.assertTrue(np.array_equal(one.points, two.points), repr(mesh))
            self.assertEqual(r1["iterations"], r2["iterations"])
            self.assertFalse(np.array_equal(one.points, mesh.points))

    def test_progress_callback_and_its_exceptions(self):
        points, tris, _ = planar_grid()
        mesh = dmo.Mesh(points, tris)
        calls = []
        report = dmo.optimize(mesh, progress=lambda *args: calls.append(args), threads=1)
        self.assertEqual(len(calls), report["iterations"])
        self.assertEqual(calls[0][0], 1)

        class Stop(Exception):
            pass

        def stop(sweep, min_quality, mean_quality):
            raise Stop(sweep)

        fresh = dmo.Mesh(points, tris)
        with self.assertRaises(Stop):
            dmo.optimize(fresh, dmo.OptimizeOptions(progress=stop))
        self.assertTrue(np.array_equal(fresh.points, points_3d(points)))

    def test_data_meshes(self):
        for name, options in [("cube_tet.msh", {}), ("lquad_jittered.off", {}),
                              ("hemisphere.off", {"max_iterations": 10}),
                              ("transition4to1.off", {"metric": "min_angle"})]:
            mesh = dmo.read(data_path(name))
            metric = options.get("metric", "mean_ratio")
            q0 = dmo.quality(mesh, metric)
            report = dmo.optimize(mesh, **options)
            q1 = dmo.quality(mesh, metric)
            self.assertGreaterEqual(q1.min(), q0.min(), name)
            self.assertEqual(report["inverted_after"], 0, name)
            stats = dmo.quality_stats(mesh, metric)
            self.assertEqual((stats["count"], stats["min"], stats["max"]), (len(q1), q1.min(), q1.max()), name)
            self.assertEqual(stats["inverted"], int((q1 <= 0).sum()), name)
            self.assertEqual(sum(stats["histogram"]), len(q1), name)

    def test_quality_errors(self):
        quads = dmo.read(data_path("lquad_jittered.off"))
        self.assertEqual(quads.primary_type, "quad")
        with self.assertRaises(ValueError):
            dmo.quality(quads, "radius_ratio")
        with self.assertRaises(ValueError):
            dmo.quality(quads, "nope")
        with self.assertRaises(ValueError):
            dmo.quality_stats(quads, bins=0)


class IoTest(unittest.TestCase):
    def assert_same(self, a, b, what):
        self.assertTrue(np.array_equal(a.points, b.points), what)
        self.assertEqual(a.element_types, b.element_types, what)
        for t in a.element_types:
            self.assertTrue(np.array_equal(a.elements(t), b.elements(t)), f"{what}: {t}")

    def test_round_trips(self):
        points, tets, _ = tet_cube(n=4)
        cube = dmo.Mesh(points, tets, type="tetrahedron")
        grid = dmo.Mesh(*planar_grid(n=5)[:2])
        data = dmo.read(data_path("cube_tet.msh"))
        cases = [(cube, "a.msh", {}), (cube, "b.msh", {"binary": True}), (cube, "c.msh", {"msh_version": "2.2"}),
                 (cube, "d.vtu", {}), (cube, "e.mesh", {}), (cube, "f.vtk", {"binary": True}),
                 (grid, "g.off", {}), (grid, "h.ply", {"binary": True}), (data, "i.msh", {}),
                 (data, "j.vtu", {})]
        with tempfile.TemporaryDirectory() as tmp:
            for mesh, name, kwargs in cases:
                path = os.path.join(tmp, name)
                dmo.write(mesh, path, **kwargs)
                self.assert_same(mesh, dmo.read(path), name)
            from pathlib import Path
            dmo.write(grid, Path(tmp) / "k.dat", format="off")
            self.assert_same(grid, dmo.read(Path(tmp) / "k.dat", format="off"), "format=off")

    def test_volume_kinds_round_trip(self):
        mesh = volume_mesh()[-1]
        with tempfile.TemporaryDirectory() as tmp:
            for name, kwargs in (("a.msh", {}), ("b.msh", {"msh_version": "2.2", "binary": True}), ("c.vtk", {}),
                                 ("d.vtu", {"binary": True}), ("e.mesh", {})):
                path = os.path.join(tmp, name)
                dmo.write(mesh, path, **kwargs)
                self.assert_same(mesh, dmo.read(path), name)
            with self.assertRaisesRegex(dmo.OutputError, "OFF cannot store tetrahedra, hexahedra, prisms and pyramids"):
                dmo.write(mesh, os.path.join(tmp, "f.off"))
            with self.assertRaisesRegex(dmo.OutputError, "TetGen .ele files store tetrahedra or triangles, not hexahedra"):
                dmo.write(mesh, os.path.join(tmp, "g.node"))

    def test_data_arrays_are_read_and_kept(self):
        vtu = (
            '<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="3" NumberOfCells="1">'
            '<PointData><DataArray type="Float32" Name="T" format="ascii">0.5 1.5 2.5</DataArray></PointData>'
            '<CellData><DataArray type="Int32" Name="mat" NumberOfComponents="2" format="ascii">7 -8</DataArray>'
            '</CellData><Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">'
            '0 0 0 1 0 0 0 1 0</DataArray></Points><Cells><DataArray type="Int32" Name="connectivity">0 1 2'
            '</DataArray><DataArray type="Int32" Name="offsets">3</DataArray><DataArray type="UInt8" '
            'Name="types">5</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>')
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "in.vtu")
            with open(path, "w") as f:
                f.write(vtu)
            mesh = dmo.read(path)
            self.assertTrue(np.array_equal(mesh.point_data["T"], [0.5, 1.5, 2.5]))
            self.assertTrue(np.array_equal(mesh.cell_data["mat"], [[7, -8]]))
            mesh.add_elements(np.array([[0, 1]]))  # a new element gets 0 in integer cell data
            self.assertTrue(np.array_equal(mesh.cell_data["mat"], [[7, -8], [0, 0]]))
            dmo.write(mesh, os.path.join(tmp, "out.vtu"))
            back = dmo.read(os.path.join(tmp, "out.vtu"))
            self.assertTrue(np.array_equal(back.cell_data["mat"], [[7, -8], [0, 0]]))
            self.assertTrue(np.array_equal(back.point_data["T"], [0.5, 1.5, 2.5]))

    def test_vertex_places(self):
        # Nodes on model points 1 and 2, on curve 1, inside volume 1; tags out of order.
        msh = ("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n2 1 0 1\n1 0 0 0 0\n2 1 0 0 0\n"
               "1 0 0 0 1 0 0 0 2 1 -2\n1 0 0 0 1 1 1 0 0\n$EndEntities\n$Nodes\n4 4 1 9\n"
               "3 1 0 1\n9\n0.2 0.2 0.2\n0 1 0 1\n1\n0 0 0\n0 2 0 1\n2\n1 0 0\n1 1 0 1\n5\n0.5 0 0\n"
               "$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 1 5 2 9\n$EndElements\n")
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "model.msh")
            with open(path, "w") as f:
                f.write(msh)
            places = dmo.read(path).vertex_places
            self.assertEqual(places.dtype, np.int32)
            self.assertTrue(np.array_equal(places, [[3, 1], [0, 1], [0, 2], [1, 1]]))
        points, tets, _ = tet_cube(n=2)
        self.assertEqual(dmo.Mesh(points, tets, type="tetrahedron").vertex_places.shape, (0, 2))

    def test_io_errors(self):
        grid = dmo.Mesh(*planar_grid(n=3)[:2])
        with tempfile.TemporaryDirectory() as tmp:
            with self.assertRaises(FileNotFoundError):
                dmo.read(os.path.join(tmp, "missing.msh"))
            with self.assertRaises(FileNotFoundError):
                dmo.read(os.path.join(tmp, "missing.node"))
            with self.assertRaises(IsADirectoryError):
                dmo.read(tmp)
            garbage = os.path.join(tmp, "garbage.off")
            with open(garbage, "w") as f:
                f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n")
            with self.assertRaises(dmo.InputError):
                dmo.read(garbage)
            with self.assertRaises(ValueError):
                dmo.read(garbage, format="nope")
            with self.assertRaises(OSError):
                dmo.write(grid, os.path.join(tmp, "no", "such", "dir.off"))
            with self.assertRaises(dmo.OutputError):
                dmo.write(grid, os.path.join(tmp, "no", "such", "dir.off"))
            with self.assertRaises(ValueError):
                dmo.write(grid, os.path.join(tmp, "x.unknown"))
            with self.assertRaises(ValueError):
                dmo.write(grid, os.path.join(tmp, "x.msh"), msh_version="3.0")
            self.assertEqual(sorted(os.listdir(tmp)), ["garbage.off"])  # atomic: no partial files


def load_tests(loader, tests, pattern):
    """The other test files of this folder run with this one (the python_bindings test)."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    for name in ("test_api", "test_meshio", "test_surface"):
        tests.addTests(loader.loadTestsFromName(name))
    return tests


if __name__ == "__main__":
    unittest.main(verbosity=2)
