"""Discrete Mesh Optimization: improves the worst elements of triangle, quad
and volume meshes by moving vertices only (connectivity, vertex ids, element
order and tags are kept). The minimum element quality never decreases and
no element is inverted.

Example::

    import dmo
    mesh = dmo.read("in.msh")
    report = dmo.optimize(mesh, boundary="fixed")   # moves mesh.points in place
    print(report["stop_reason"], report["before"]["min"], "->", report["after"]["min"])
    dmo.write(mesh, "out.msh")

With meshio (optional)::

    import meshio, dmo
    out, report = dmo.optimize(meshio.read("in.inp"))  # a new meshio.Mesh
    meshio.write("out.inp", out)

dmo.from_meshio and dmo.to_meshio convert between the two mesh types.

Errors: dmo.InputError and dmo.OptionError (both ValueError) for bad meshes
and options, dmo.OutputError (an OSError) when a file cannot be written,
OSError (e.g. FileNotFoundError) when one cannot be read, TypeError for
arguments of the wrong type or unknown option names.
"""
import inspect as _inspect

from . import _dmo
from ._dmo import (METRICS, OPTIONS, Block, InputError, Mesh, OptimizeOptions, OptionError, OutputError,
                   __version__)
from ._meshio import from_meshio, is_meshio_mesh as _is_meshio_mesh, optimize_meshio as _optimize_meshio, to_meshio

__all__ = ["Block", "InputError", "METRICS", "Mesh", "OPTIONS", "OptimizeOptions", "OptionError", "OutputError",
           "from_meshio", "optimize", "quality", "quality_stats", "read", "to_meshio", "write"]

for _cls in (Block, Mesh, OptimizeOptions, InputError, OptionError, OutputError):
    _cls.__module__ = __name__


def _doc(function):
    """The extension function's docstring without pybind11's signature line
    (the Python function has a real signature)."""
    doc = function.__doc__ or ""
    first, _, rest = doc.partition("\n\n")
    return rest if first.startswith(function.__name__ + "(") else doc


def read(path, format=None):
    return _dmo.read(path, format)


def write(mesh, path, binary=False, format=None, msh_version="4.1"):
    _dmo.write(mesh, path, binary, format, msh_version)


def quality(mesh, metric="mean_ratio"):
    return _dmo.quality(mesh, metric)


def quality_stats(mesh, metric="mean_ratio", bins=10):
    return _dmo.quality_stats(mesh, metric, bins)


def optimize(mesh, options=None, *, fixed=None, surface=None, surface_normal=None, **values):
    if isinstance(mesh, Mesh):
        return _dmo.optimize(mesh, options, fixed=fixed, surface=surface, surface_normal=surface_normal, **values)
    if _is_meshio_mesh(mesh):
        return _optimize_meshio(mesh, options, fixed=fixed, surface=surface, surface_normal=surface_normal, **values)
    raise TypeError(f"mesh must be a dmo.Mesh or a meshio.Mesh, got {type(mesh).__name__}")


for _function in (read, write, quality, quality_stats):
    _function.__doc__ = _doc(getattr(_dmo, _function.__name__))

optimize.__doc__ = _doc(_dmo.optimize).replace(
    "\n\nReturns the report", """

`mesh` may also be a meshio.Mesh: it is left as it is, and optimize returns
(a new meshio.Mesh with the moved points, the report); every cell block, tag,
data array, set and field of the input is kept (connectivity unchanged).

fixed: None, or a boolean array with one value per point; the vertices
marked True do not move (added to mesh.required_vertices for this call).

Returns the report""", 1)


def _optimize_signature():
    """optimize's signature with every keyword of the option table (dmo.OPTIONS)
    and its default, for inspect.signature, help() and editors."""
    p = _inspect.Parameter
    types = {"int": int, "float": float, "bool": bool, "str": str}
    params = [p("mesh", p.POSITIONAL_OR_KEYWORD), p("options", p.POSITIONAL_OR_KEYWORD, default=None),
              p("fixed", p.KEYWORD_ONLY, default=None), p("surface", p.KEYWORD_ONLY, default=None),
              p("surface_normal", p.KEYWORD_ONLY, default=None)]
    params += [p(e["name"], p.KEYWORD_ONLY, default=e["default"], annotation=types[e["type"]])
               for e in OPTIONS if e["python"]]
    params.append(p("progress", p.KEYWORD_ONLY, default=None))
    return _inspect.Signature(params)


optimize.__signature__ = _optimize_signature()
