"""Tests of dmo with meshio (dmo.from_meshio, dmo.to_meshio, dmo.optimize on
a meshio.Mesh, file round trips through meshio's formats). Skipped where
meshio is not installed; Exodus and XDMF also need netCDF4 and h5py. Run by
test_bindings.py (the python_bindings test)."""
import importlib.util
import os
import subprocess
import sys
import tempfile
import unittest
import warnings

import numpy as np

import dmo
from test_bindings import planar_grid, tet_cube, volume_mesh

try:
    import meshio
except ImportError:  # pragma: no cover - depends on the machine
    meshio = None

EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python", "examples",
                       "abaqus_roundtrip.py")


def has(module):
    return importlib.util.find_spec(module) is not None


def mixed_meshio():
    """A meshio.Mesh of every kind dmo holds, with tags, data of several
    dtypes and physical names."""
    points, hexes, prisms, pyramids, mesh = volume_mesh()
    cells = [("vertex", np.array([[10]])), ("line", np.array([[0, 1], [1, 8]])), ("triangle", np.array([[1, 2, 8]])),
             ("quad", np.array([[0, 1, 5, 4]])), ("hexahedron", hexes), ("wedge", prisms), ("pyramid", pyramids),
             ("tetra", np.array([[5, 9, 6, 11]]))]
    sizes = [len(c[1]) for c in cells]
    rng = np.random.default_rng(5)
    cell_data = {
        "gmsh:physical": [np.full(k, 10 + i, np.int32) for i, k in enumerate(sizes)],
        "gmsh:geometrical": [np.full(k, 20 + i, np.int32) for i, k in enumerate(sizes)],
        "stress": [rng.normal(size=(k, 3)) for k in sizes],
        "flag": [np.full(k, i, np.uint8) for i, k in enumerate(sizes)],
    }
    point_data = {"T": rng.normal(size=len(points)).astype(np.float32), "id": np.arange(len(points), dtype=np.int64)}
    field_data = {"volume": np.array([3, 3]), "wall": np.array([1, 2])}
    return meshio.Mesh(points, cells, point_data=point_data, cell_data=cell_data, field_data=field_data)


def same_arrays(test, a, b, what):
    test.assertEqual(set(a), set(b), what)
    for name in a:
        for x, y in zip(a[name], b[name]) if isinstance(a[name], list) else [(a[name], b[name])]:
            x, y = np.asarray(x), np.asarray(y)
            test.assertEqual(x.dtype, y.dtype, f"{what} {name}")
            test.assertEqual(x.tobytes(), y.tobytes(), f"{what} {name}")  # bit-identical


def tet_cube_meshio(n=5, jitter=0.3):
    points, tets, _ = tet_cube(n=n, jitter=jitter)
    return meshio.Mesh(points, [("tetra", tets)])


def min_quality(m):
    return dmo.quality(dmo.from_meshio(m, warn=False)).min()


@unittest.skipIf(meshio is None, "meshio is not installed")
class ConversionTest(unittest.TestCase):
    def test_from_and_to_meshio_keep_everything(self):
        m = mixed_meshio()
        mesh = dmo.from_meshio(m)
        self.assertEqual([b.type for b in mesh.blocks],
                         ["point", "line", "triangle", "quad", "hexahedron", "prism", "pyramid", "tetrahedron"])
        for block, cells, ref, entity in zip(mesh.blocks, m.cells, m.cell_data["gmsh:physical"],
                                             m.cell_data["gmsh:geometrical"]):
            self.assertTrue(np.array_equal(block.elements, cells.data), block.type)
            self.assertTrue(np.array_equal(block.ref, ref) and np.array_equal(block.entity, entity), block.type)
        self.assertEqual(mesh.cell_data["flag"].dtype, np.uint8)
        self.assertEqual(mesh.point_data["T"].dtype, np.float32)
        back = dmo.to_meshio(mesh)
        self.assertEqual([c.type for c in back.cells], [c.type for c in m.cells])
        for got, want in zip(back.cells, m.cells):
            self.assertTrue(np.array_equal(got.data, want.data), want.type)
        same_arrays(self, back.point_data, m.point_data, "point_data")
        same_arrays(self, back.cell_data, m.cell_data, "cell_data")  # no tag array added twice
        self.assertEqual({k: list(v) for k, v in back.field_data.items()}, {k: list(v) for k, v in m.field_data.items()})
        np.testing.assert_array_equal(back.points, m.points)

    def test_tags_are_chosen_as_the_vtk_readers_choose(self):
        points, tris, _ = planar_grid(n=2)
        k = len(tris)
        cell_data = {"CellEntityIds": [np.arange(k, dtype=np.int32)], "medit:ref": [np.full(k, 4.0)],
                     "entity": [np.full(k, 9, np.int64)], "ref": [np.full(k, 0.5)]}
        m = meshio.Mesh(np.column_stack([points, np.zeros(len(points))]), [("triangle", tris)], cell_data=cell_data)
        mesh = dmo.from_meshio(m)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "tags.vtu")
            meshio.write(path, m)
            read = dmo.read(path)
        for name, want in (("ref", np.full(k, 4)), ("entity", np.full(k, 9))):
            self.assertTrue(np.array_equal(getattr(mesh.blocks[0], name), want), name)
            self.assertTrue(np.array_equal(getattr(read.blocks[0], name), want), name)
        # dmo's own blocks' tags go to gmsh:physical / gmsh:geometrical, or the names asked for.
        grid = dmo.Mesh(points, tris)
        grid.blocks[0].ref = np.full(k, 2)
        out = dmo.to_meshio(grid, ref_name="medit:ref")
        self.assertEqual(set(out.cell_data), {"medit:ref"})
        self.assertTrue(np.array_equal(out.cell_data["medit:ref"][0], np.full(k, 2)))
        self.assertEqual(out.points.shape, (len(points), 2))

    def test_wedges_keep_their_orientation_through_vtk_files(self):
        _, _, prisms, _, mesh = volume_mesh()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "dmo.vtu")
            dmo.write(mesh, path)  # VTK's wedge order in the file
            read = meshio.read(path)
            self.assertTrue(np.array_equal(dmo.from_meshio(read).elements("prism"), prisms))
            path = os.path.join(tmp, "meshio.vtu")
            meshio.write(path, dmo.to_meshio(mesh))
            self.assertTrue(np.array_equal(dmo.read(path).elements("prism"), prisms))
        self.assertGreater(dmo.quality(dmo.from_meshio(read)).min(), 0)

    def test_what_dmo_cannot_hold(self):
        points, tets, _ = tet_cube(n=2)
        with self.assertRaisesRegex(dmo.InputError, "cell block 1: meshio cell type 'tetra10'"):
            dmo.from_meshio(meshio.Mesh(points, [("tetra", tets), ("tetra10", np.zeros((1, 10), int))]))
        m = meshio.Mesh(points, [("tetra", tets)], cell_sets={"all": [np.arange(len(tets))]},
                        field_data={"info": np.array([1.5])})
        with self.assertWarnsRegex(UserWarning, "field_data 'info', cell_sets not carried"):
            dmo.from_meshio(m)
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        mesh.blocks[0].ids = np.arange(len(tets)) + 7
        with self.assertWarnsRegex(UserWarning, "element ids"):
            dmo.to_meshio(mesh)
        with self.assertRaises(TypeError):
            dmo.from_meshio(mesh)
        with self.assertRaises(TypeError):
            dmo.to_meshio(m)


@unittest.skipIf(meshio is None, "meshio is not installed")
class OptimizeMeshioTest(unittest.TestCase):
    def test_returns_a_new_mesh_with_everything_kept(self):
        m = mixed_meshio()
        m.cell_sets = {"solid": [np.array([], int)] * 4 + [np.array([0])] * 4}
        m.point_sets = {"top": np.array([4, 5, 6, 7])}
        given = m.points.copy()
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # nothing is left out: no warning
            out, report = dmo.optimize(m, boundary="slide", threads=1)
        self.assertIsNot(out, m)
        np.testing.assert_array_equal(m.points, given)  # the input is left as it is
        self.assertEqual([c.type for c in out.cells], [c.type for c in m.cells])
        for got, want in zip(out.cells, m.cells):
            self.assertTrue(np.array_equal(got.data, want.data))
        same_arrays(self, out.point_data, m.point_data, "point_data")
        same_arrays(self, out.cell_data, m.cell_data, "cell_data")
        self.assertEqual(out.cell_sets.keys(), m.cell_sets.keys())
        self.assertTrue(np.array_equal(out.point_sets["top"], [4, 5, 6, 7]))
        self.assertEqual(set(out.field_data), set(m.field_data))
        self.assertIn("before", report)
        self.assertGreaterEqual(min_quality(out), min_quality(m))

    def test_points_keep_their_shape_and_dtype_and_fixed_applies(self):
        points, tris, interior = planar_grid(n=6)
        m = meshio.Mesh(points.astype(np.float32), [("triangle", tris)])
        fixed = np.zeros(len(points), bool)
        fixed[np.flatnonzero(interior)[:5]] = True
        out, report = dmo.optimize(m, fixed=fixed, threads=1)
        self.assertEqual((out.points.shape, out.points.dtype), ((len(points), 2), np.float32))
        np.testing.assert_array_equal(out.points[fixed], m.points[fixed])
        self.assertFalse(np.array_equal(out.points, m.points))
        self.assertEqual(report["vertices"]["user_fixed"], 5)
        self.assertGreater(report["after"]["min"], report["before"]["min"])
        with self.assertRaisesRegex(TypeError, "option 'grid'"):
            dmo.optimize(m, grid="8")


ABAQUS = """*HEADING
two tets
*NODE
1, 0.0, 0.0, 0.0
2, 1.0, 0.0, 0.0
3, 0.0, 1.0, 0.0
4, 0.0, 0.0, 1.0
5, 1.0, 1.0, 1.0
*ELEMENT, TYPE=C3D4
1, 1, 2, 3, 4
2, 2, 3, 4, 5
*ELSET, ELSET=SOLID
1, 2
*NSET, NSET=BASE
1, 2, 3
"""


def abaqus_text(n=4):
    """A jittered tet cube as an Abaqus input file with an element set and a node set."""
    points, tets, boundary = tet_cube(n=n, jitter=0.3)
    lines = ["*HEADING", "jittered cube", "*NODE"]
    lines += [f"{i + 1}, {x!r}, {y!r}, {z!r}" for i, (x, y, z) in enumerate(points)]
    lines.append("*ELEMENT, TYPE=C3D4, ELSET=SOLID")
    lines += [f"{e + 1}, " + ", ".join(str(v + 1) for v in t) for e, t in enumerate(tets)]
    lines.append("*NSET, NSET=SKIN")
    skin = np.flatnonzero(boundary) + 1
    lines += [", ".join(str(v) for v in skin[i:i + 16]) for i in range(0, len(skin), 16)]
    return "\n".join(lines) + "\n", len(points), len(tets)


@unittest.skipIf(meshio is None, "meshio is not installed")
class FileRoundTripTest(unittest.TestCase):
    def round_trip(self, path, **write):
        """Reads `path` with meshio, optimises it, writes and reads it back;
        returns (input, result as read back)."""
        m = meshio.read(path)
        out, report = dmo.optimize(m, threads=1, max_iterations=5)
        self.assertGreater(report["after"]["min"], report["before"]["min"])
        back_path = path + ".out" + os.path.splitext(path)[1]
        meshio.write(back_path, out, **write)
        back = meshio.read(back_path)
        self.assertEqual([c.type for c in back.cells], [c.type for c in m.cells])
        for got, want in zip(back.cells, m.cells):
            self.assertTrue(np.array_equal(got.data, want.data))  # connectivity unchanged
        np.testing.assert_array_equal(back.points, out.points)
        self.assertFalse(np.array_equal(back.points, m.points))
        self.assertGreater(min_quality(back), min_quality(m))
        return m, back

    def test_abaqus(self):
        text, n_points, n_tets = abaqus_text()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cube.inp")
            with open(path, "w") as f:
                f.write(text)
            m, back = self.round_trip(path)
        self.assertEqual((len(m.points), len(m.cells[0].data)), (n_points, n_tets))
        self.assertEqual(set(back.cell_sets), {"SOLID"})
        self.assertTrue(np.array_equal(np.concatenate(back.cell_sets["SOLID"]), np.arange(n_tets)))
        self.assertTrue(np.array_equal(back.point_sets["SKIN"], m.point_sets["SKIN"]))

    def data_mesh(self):
        points, tets, _ = tet_cube(n=4, jitter=0.3)
        rng = np.random.default_rng(7)
        return meshio.Mesh(points, [("tetra", tets)],
                           point_data={"T": rng.normal(size=len(points)), "n": np.arange(len(points), dtype=np.int32)},
                           cell_data={"mat": [np.arange(len(tets), dtype=np.int32) % 4],
                                      "s": [rng.normal(size=(len(tets), 3)).astype(np.float32)]})

    @unittest.skipUnless(has("h5py"), "XDMF needs h5py (python3-h5py)")
    def test_xdmf(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cube.xdmf")
            meshio.write(path, self.data_mesh())
            m, back = self.round_trip(path)
        self.assertEqual(set(m.point_data), {"T", "n"})
        self.assertEqual(set(m.cell_data), {"mat", "s"})
        same_arrays(self, back.point_data, m.point_data, "point_data")
        same_arrays(self, back.cell_data, m.cell_data, "cell_data")

    @unittest.skipUnless(has("netCDF4"), "Exodus needs netCDF4 (python3-netcdf4)")
    def test_exodus(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cube.e")
            meshio.write(path, self.data_mesh())
            m, back = self.round_trip(path)
        self.assertEqual(set(m.point_data), {"T", "n"})  # meshio's Exodus writer keeps point data only
        same_arrays(self, back.point_data, m.point_data, "point_data")
        same_arrays(self, back.cell_data, m.cell_data, "cell_data")

    def test_example_script(self):
        with tempfile.TemporaryDirectory() as tmp:
            path, out = os.path.join(tmp, "two.inp"), os.path.join(tmp, "two_opt.inp")
            with open(path, "w") as f:
                f.write(abaqus_text(n=3)[0])
            env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
            run = subprocess.run([sys.executable, EXAMPLE, path, out, "--boundary", "fixed"], capture_output=True,
                                 text=True, env=env)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertIn("min quality", run.stdout)
            m, back = meshio.read(path), meshio.read(out)
        self.assertTrue(np.array_equal(back.cells[0].data, m.cells[0].data))
        self.assertGreater(min_quality(back), min_quality(m))
        self.assertEqual(set(back.cell_sets), set(m.cell_sets))
