"""A given surface as Python callables (dmo.optimize(surface=..., surface_normal=...)):
vectorised (one call per candidate grid level, not per candidate), the same
result as the built-in surface of the same shape, and a callable that raises
or returns something malformed or non-finite leaves the mesh unchanged with a
ValueError naming the problem. Run by test_bindings.py."""
import unittest

import numpy as np

import dmo
from test_bindings import data_path


class Counted:
    def __init__(self, f):
        self.f, self.calls, self.points = f, 0, 0

    def __call__(self, x):
        self.calls += 1
        self.points += len(x)
        return self.f(x)


def to_sphere(x):
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def sphere_normal(x):
    return x / np.linalg.norm(x, axis=1, keepdims=True)


class PythonSurfaceTest(unittest.TestCase):
    def setUp(self):
        # The unit hemisphere, its vertices moved on the sphere so that there is work to do.
        self.mesh = dmo.read(data_path("hemisphere.off"))
        rng = np.random.default_rng(3)
        moved = self.mesh.points + 0.01 * rng.uniform(-1, 1, self.mesh.points.shape)
        rim = np.abs(self.mesh.points[:, 2]) < 1e-9  # the boundary circle stays on it
        moved[rim, 2] = 0
        self.mesh.points = to_sphere(moved)
        self.points = self.mesh.points.copy()

    def test_same_as_the_built_in_sphere_and_vectorised(self):
        builtin = dmo.read(data_path("hemisphere.off"))
        builtin.points = self.points
        r0 = dmo.optimize(builtin, max_iterations=5, threads=1, surface="sphere:0,0,0,1")
        project = Counted(to_sphere)
        r1 = dmo.optimize(self.mesh, max_iterations=5, threads=1, surface=project, surface_normal=sphere_normal)
        np.testing.assert_allclose(self.mesh.points, builtin.points, rtol=0, atol=1e-9)  # to rounding
        self.assertAlmostEqual(r1["after"]["min"], r0["after"]["min"], places=9)
        self.assertGreater(r1["after"]["min"], r1["before"]["min"])
        np.testing.assert_allclose(np.linalg.norm(self.mesh.points, axis=1), 1.0, atol=1e-12)
        # A grid level or a descent step per call, not one call per candidate.
        self.assertGreater(project.points, 5 * project.calls)
        self.assertLess(project.calls, 12 * r1["vertex_updates"])

    def test_a_raising_projector_leaves_the_mesh_unchanged(self):
        def broken(x):
            raise RuntimeError("projector broke")
        with self.assertRaisesRegex(ValueError, "surface raised .*projector broke"):
            dmo.optimize(self.mesh, max_iterations=3, surface=broken, surface_normal=sphere_normal)
        self.assertTrue(np.array_equal(self.mesh.points, self.points))

    def test_nan_wrong_shapes_and_bad_normals_are_errors(self):
        cases = [(lambda x: np.full_like(x, np.nan), sphere_normal, "non-finite point"),
                 (lambda x: x[:, :2], sphere_normal, r"\(m, 3\) array"),
                 (lambda x: "sphere", sphere_normal, r"\(m, 3\) array"),
                 (to_sphere, lambda x: np.zeros_like(x), "zero or non-finite normal")]
        for project, normal, message in cases:
            with self.assertRaisesRegex(ValueError, message):
                dmo.optimize(self.mesh, max_iterations=3, surface=project, surface_normal=normal)
            self.assertTrue(np.array_equal(self.mesh.points, self.points))

    def test_argument_errors(self):
        with self.assertRaisesRegex(TypeError, "surface_normal"):
            dmo.optimize(self.mesh, surface=to_sphere)
        with self.assertRaisesRegex(TypeError, "surface must be"):
            dmo.optimize(self.mesh, surface=3, surface_normal=sphere_normal)
        with self.assertRaises(ValueError):
            dmo.optimize(self.mesh, surface="sphere:nan,0,0,1")


if __name__ == "__main__":
    unittest.main()
