"""Tests of dmo's Python API around the mesh model: blocks with their tags
and ids, data arrays in their own dtypes, the fixed-vertex mask, errors
that name the option, signatures and stubs, the report, the GIL. Run by
test_bindings.py (the python_bindings test)."""
import ast
import inspect
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

import dmo
from test_bindings import planar_grid, tet_cube, volume_mesh


class BlockTest(unittest.TestCase):
    def test_blocks_in_file_order_with_their_elements(self):
        points, hexes, prisms, pyramids, mesh = volume_mesh()
        blocks = mesh.blocks
        self.assertEqual([b.type for b in blocks], ["hexahedron", "prism", "pyramid", "tetrahedron", "triangle"])
        self.assertEqual([len(b) for b in blocks], [1, 1, 1, 1, 1])
        self.assertTrue(np.array_equal(blocks[1].elements, prisms))
        self.assertEqual(blocks[0].elements.dtype, np.int32)
        self.assertTrue(all(b.ref is None and b.entity is None and b.ids is None for b in blocks))

    def test_tags_and_ids_are_written_and_read_back(self):
        points, tets, _ = tet_cube(n=2)
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        block = mesh.blocks[0]
        refs = np.arange(len(tets), dtype=np.int64) % 3 + 1
        block.ref = refs
        block.entity = np.full(len(tets), 7)
        block.ids = np.arange(len(tets)) + 100
        mesh.add_elements([[0, 1, 2]])  # the view stays valid while blocks are added
        mesh.blocks[1].ids = [1]  # the Gmsh writer keeps ids when every element has one
        self.assertEqual(block.ref.dtype, np.int32)
        self.assertTrue(np.array_equal(block.ref, refs))
        self.assertTrue(np.array_equal(mesh.blocks[0].entity, np.full(len(tets), 7)))
        self.assertEqual(block.ids.dtype, np.int64)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "tags.msh")
            dmo.write(mesh, path, msh_version="2.2")  # 4.1 makes up entities of its own
            back = [b for b in dmo.read(path).blocks if b.type == "tetrahedron"]  # the reader splits by tag
        for name, values in (("ref", refs), ("entity", np.full(len(tets), 7)), ("ids", np.arange(len(tets)) + 100)):
            self.assertTrue(np.array_equal(np.concatenate([getattr(b, name) for b in back]), values), name)
        block.ref = None
        self.assertIsNone(mesh.blocks[0].ref)

    def test_bad_tags_raise(self):
        points, tris, _ = planar_grid(n=2)
        block = dmo.Mesh(points, tris).blocks[0]
        with self.assertRaisesRegex(ValueError, "ref must have one value per element"):
            block.ref = np.zeros(len(tris) + 1, int)
        with self.assertRaisesRegex(TypeError, "entity"):
            block.entity = np.zeros(len(tris))
        with self.assertRaisesRegex(ValueError, "does not fit int32"):
            block.ref = np.full(len(tris), 2 ** 40)
        with self.assertRaisesRegex(ValueError, "out of range"):
            block.ids = np.full(len(tris), 2 ** 64 - 1, dtype=np.uint64)

    def test_mesh_from_cell_blocks(self):
        points, tets, _ = tet_cube(n=2)
        lines = np.array([[0, 1], [1, 2]])
        mesh = dmo.Mesh(points, [("line", lines), ("tetra", tets), ("vertex", [[0]])])
        self.assertEqual([b.type for b in mesh.blocks], ["line", "tetrahedron", "point"])
        self.assertTrue(np.array_equal(mesh.elements("tetrahedron"), tets))
        self.assertEqual(dmo.Mesh(points, {"tetra": tets}).num_elements, len(tets))
        with self.assertRaisesRegex(ValueError, "only points or lines"):
            dmo.Mesh(points, [("line", lines)])
        with self.assertRaisesRegex(ValueError, r"block 1 \(tetra\)"):
            dmo.Mesh(points, [("line", lines), ("tetra", tets[:, :3])])
        with self.assertRaises(TypeError):
            dmo.Mesh(points, [("tetra", tets)], type="tetrahedron")
        with self.assertRaisesRegex(ValueError, "unknown element type 'tet10'"):
            dmo.Mesh(points, [("tet10", tets)])


class DataTest(unittest.TestCase):
    def test_data_arrays_keep_their_dtype(self):
        points, tris, _ = planar_grid(n=3)
        mesh = dmo.Mesh(points, tris)
        n, m = len(points), len(tris)
        given = {"i8": np.arange(n, dtype=np.int8), "u16": np.arange(n, dtype=np.uint16),
                 "i32": -np.arange(2 * n, dtype=np.int32).reshape(n, 2),
                 "u64": np.full(n, 2 ** 64 - 1, dtype=np.uint64), "f32": np.linspace(0, 1, n, dtype=np.float32),
                 "f64": np.random.default_rng(3).normal(size=(n, 3))}
        mesh.point_data = given
        got = mesh.point_data
        self.assertEqual(list(got), list(given))
        for name, values in given.items():
            self.assertEqual(got[name].dtype, values.dtype, name)
            self.assertTrue(np.array_equal(got[name], values), name)
        mesh.cell_data = {"mask": np.arange(m) % 2 == 0, "t": np.zeros((m, 3, 3), np.float32)}
        self.assertEqual(mesh.cell_data["mask"].dtype, np.uint8)  # no boolean type in the model
        self.assertEqual(mesh.cell_data["t"].shape, (m, 9))
        with tempfile.TemporaryDirectory() as tmp:  # written and read back bit for bit
            path = os.path.join(tmp, "data.vtu")
            dmo.write(mesh, path)
            back = dmo.read(path).point_data
        for name, values in given.items():
            self.assertEqual(back[name].dtype, values.dtype, name)
            self.assertTrue(np.array_equal(back[name], values), name)

    def test_bad_data_arrays_raise(self):
        points, tris, _ = planar_grid(n=2)
        mesh = dmo.Mesh(points, tris)
        with self.assertRaisesRegex(ValueError, "point_data array 'x' must have 9 rows"):
            mesh.point_data = {"x": np.zeros(8)}
        with self.assertRaisesRegex(TypeError, "cell_data array 's'"):
            mesh.cell_data = {"s": np.array(["a"] * len(tris))}
        with self.assertRaisesRegex(TypeError, "complex"):
            mesh.cell_data = {"c": np.zeros(len(tris), complex)}
        with self.assertRaises(TypeError):
            mesh.point_data = [np.zeros(9)]
        self.assertEqual(mesh.point_data, {})

    def test_ids_required_vertices_and_passthrough(self):
        points, tris, _ = planar_grid(n=2)
        mesh = dmo.Mesh(points, tris)
        self.assertIsNone(mesh.point_ids)
        mesh.point_ids = np.arange(9) * 10 + 5
        self.assertTrue(np.array_equal(mesh.point_ids, np.arange(9) * 10 + 5))
        with self.assertRaises(ValueError):
            mesh.point_ids = np.arange(8)
        mesh.required_vertices = [4]
        self.assertTrue(np.array_equal(mesh.required_vertices, [4]))
        with self.assertRaisesRegex(ValueError, "required_vertices refers to point 9"):
            mesh.required_vertices = [9]
        mesh.required_vertices = []
        self.assertEqual(len(mesh.required_vertices), 0)
        mesh.required_vertices = [4]
        mesh.passthrough = {"gmsh:PhysicalNames": '1\n2 1 "plate"\n'}
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "ids.msh")
            dmo.write(mesh, path)
            back = dmo.read(path)
            with open(path) as f:
                self.assertIn('"plate"', f.read())
        self.assertTrue(np.array_equal(back.point_ids, np.arange(9) * 10 + 5))
        self.assertEqual(back.passthrough["gmsh:PhysicalNames"], '1\n2 1 "plate"\n')


class FixedTest(unittest.TestCase):
    def test_fixed_vertices_do_not_move(self):
        points, tets, boundary = tet_cube(n=5)
        free = dmo.Mesh(points, tets, type="tetrahedron")
        dmo.optimize(free, boundary="fixed", threads=1)
        moved = np.linalg.norm(free.points - points, axis=1) > 0
        self.assertGreater(moved.sum(), 10)
        fixed = np.zeros(len(points), bool)
        fixed[np.flatnonzero(moved)[::2]] = True  # half the vertices that would move
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        mesh.required_vertices = [0]
        q0 = dmo.quality(mesh).min()
        report = dmo.optimize(mesh, boundary="fixed", threads=1, fixed=fixed)
        self.assertTrue(np.array_equal(mesh.points[fixed], points[fixed]))
        self.assertTrue((np.linalg.norm(mesh.points - points, axis=1) > 0)[~fixed].any())
        fixed_or_required = fixed.copy()
        fixed_or_required[0] = True
        self.assertEqual(report["vertices"]["user_fixed"], fixed_or_required.sum())
        self.assertGreaterEqual(dmo.quality(mesh).min(), q0)
        self.assertTrue(np.array_equal(mesh.required_vertices, [0]))  # the mesh's own list is restored

    def test_bad_masks_raise_naming_fixed(self):
        points, tris, _ = planar_grid(n=3)
        mesh = dmo.Mesh(points, tris)
        with self.assertRaisesRegex(TypeError, "fixed must be a boolean array"):
            dmo.optimize(mesh, fixed=np.zeros(len(points), int))
        with self.assertRaisesRegex(ValueError, "fixed must have one value per point"):
            dmo.optimize(mesh, fixed=np.zeros(len(points) - 1, bool))
        self.assertTrue(np.array_equal(mesh.points[:, :2], points))


class OptionErrorTest(unittest.TestCase):
    def test_wrong_types_name_the_option(self):
        points, tris, _ = planar_grid(n=3)
        mesh = dmo.Mesh(points, tris)
        for call in (lambda: dmo.optimize(mesh, grid="8"), lambda: dmo.optimize(mesh, {"grid": "8"}),
                     lambda: dmo.OptimizeOptions(grid="8")):
            with self.assertRaisesRegex(TypeError, r"option 'grid' must be an int, got str '8'"):
                call()
        with self.assertRaisesRegex(TypeError, "option 'tolerance' must be a float"):
            dmo.optimize(mesh, tolerance="small")
        with self.assertRaisesRegex(TypeError, "option 'metric' must be a str"):
            dmo.optimize(mesh, metric=3)
        with self.assertRaisesRegex(TypeError, "mesh must be a dmo.Mesh or a meshio.Mesh, got str"):
            dmo.optimize("mesh.msh")


class SignatureTest(unittest.TestCase):
    def test_signatures(self):
        sig = inspect.signature(dmo.optimize)
        names = [e["name"] for e in dmo.OPTIONS if e["python"]]
        self.assertEqual(list(sig.parameters), ["mesh", "options", "fixed", "surface", "surface_normal", *names, "progress"])
        for e in dmo.OPTIONS:
            if e["python"]:
                self.assertEqual(sig.parameters[e["name"]].default, e["default"])
        self.assertEqual(list(inspect.signature(dmo.read).parameters), ["path", "format"])
        self.assertEqual(list(inspect.signature(dmo.write).parameters),
                         ["mesh", "path", "binary", "format", "msh_version"])
        self.assertEqual(inspect.signature(dmo.quality_stats).parameters["bins"].default, 10)
        self.assertEqual(list(inspect.signature(dmo.to_meshio).parameters), ["mesh", "ref_name", "entity_name"])
        self.assertIn("fixed:", dmo.optimize.__doc__)
        self.assertIn("grid: ", dmo.optimize.__doc__)
        self.assertFalse(dmo.read.__doc__.startswith("read("))

    def test_stubs_cover_the_module(self):
        stub = os.path.join(os.path.dirname(dmo.__file__), "__init__.pyi")
        self.assertTrue(os.path.isfile(os.path.join(os.path.dirname(dmo.__file__), "py.typed")))
        with open(stub) as f:
            tree = ast.parse(f.read())
        top = {}
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                top[node.name] = node
            elif isinstance(node, ast.AnnAssign):
                top[node.target.id] = node
        self.assertEqual(set(dmo.__all__) | {"__version__"}, set(top))
        fields = {n.target.id for n in top["OptimizeOptions"].body if isinstance(n, ast.AnnAssign)}
        self.assertEqual(fields, {e["name"] for e in dmo.OPTIONS if e["python"]} | {"progress"})
        stub_optimize = [a.arg for a in top["optimize"].args.args + top["optimize"].args.kwonlyargs]
        self.assertEqual(stub_optimize, ["mesh", "options", "fixed", "surface", "surface_normal"])
        for cls in ("Mesh", "Block"):
            members = {n.name for n in top[cls].body if isinstance(n, ast.FunctionDef)}
            public = {name for name in dir(getattr(dmo, cls)) if not name.startswith("_")}
            self.assertEqual(public - members, set(), cls)


class ReportTest(unittest.TestCase):
    def test_report_carries_the_command_line_measurements(self):
        points, tris, _ = planar_grid(n=8)
        mesh = dmo.Mesh(points, tris)
        before = dmo.quality_stats(mesh)
        report = dmo.optimize(mesh, boundary="fixed", threads=1, grid=5)
        json.dumps(report)  # plain data
        self.assertEqual(report["before"], before)
        self.assertEqual(report["after"], dmo.quality_stats(mesh))
        self.assertGreater(report["after"]["min"], report["before"]["min"])
        self.assertEqual(report["element_type"], "triangle")
        self.assertEqual(report["element_counts"], {"triangle": len(tris)})
        self.assertIn("mean ratio", report["metric_definition"].lower())
        self.assertEqual(report["inverted"], {"before": 0, "after": 0, "untangled": 0, "remaining_elements": []})
        self.assertEqual(report["options"], dmo.OptimizeOptions(boundary="fixed", threads=1, grid=5).to_dict())
        g = report["geometry"]
        self.assertLess(g["hausdorff"], 1e-12)  # a fixed boundary keeps the shape
        self.assertAlmostEqual(g["relative_volume"], 1.0, places=12)
        self.assertAlmostEqual(g["bounding_box_diagonal"], np.sqrt(2.0))
        self.assertGreater(g["max_vertex_move_relative"], 0)

    def test_remaining_inverted_elements_are_file_ids(self):
        points, tris, interior = planar_grid(n=6)
        mesh = dmo.Mesh(points, tris)
        mesh.blocks[0].ids = np.arange(len(tris)) + 1000
        fold = np.flatnonzero(interior)[7]
        moved = points.copy()
        moved[fold] += [0.4, 0.3]  # folds the triangles around it
        mesh.points = moved
        fixed = np.ones(len(points), bool)  # nothing may move: the folds remain
        report = dmo.optimize(mesh, fixed=fixed)
        inverted = np.flatnonzero(dmo.quality(mesh) <= 0)
        self.assertGreater(len(inverted), 0)
        self.assertEqual(report["inverted"]["before"], len(inverted))
        self.assertEqual(report["inverted"]["remaining_elements"], list(inverted + 1000))


class GilTest(unittest.TestCase):
    def test_other_threads_run_while_it_optimises(self):
        points, tets, _ = tet_cube(n=10, jitter=0.3)
        mesh = dmo.Mesh(points, tets, type="tetrahedron")
        sweeps = []
        done = threading.Event()

        def work():
            dmo.optimize(mesh, threads=1, focus=0.0, max_iterations=8,
                         progress=lambda sweep, q, mean: sweeps.append(sweep))
            done.set()

        worker = threading.Thread(target=work)
        start = time.perf_counter()
        worker.start()
        ticks = 0
        while not done.is_set():
            time.sleep(0.001)
            ticks += 1
        worker.join()
        seconds = time.perf_counter() - start
        # With the GIL held during the sweeps this thread would run only between
        # them (about once per sweep); released, it wakes every millisecond or so.
        self.assertGreater(seconds, 0.05, "the optimisation is too short to tell")
        self.assertGreater(ticks, 4 * len(sweeps) + 10, (ticks, len(sweeps), seconds))


class WithoutMeshioTest(unittest.TestCase):
    def test_module_imports_without_meshio_and_says_what_is_missing(self):
        code = ("import sys; sys.modules['meshio'] = None\n"
                "import numpy as np, dmo\n"
                "m = dmo.Mesh(np.eye(3), [[0, 1, 2]])\n"
                "try:\n    dmo.to_meshio(m)\nexcept ImportError as e:\n    print(e)\n")
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        self.assertIn("dmo.to_meshio needs the meshio package", out.stdout)
