"""dmo.Mesh <-> meshio.Mesh, and dmo.optimize for meshio meshes.

meshio is optional: this module imports it only when one of its functions
is called, and says how to install it when it is missing.
"""
import copy
import warnings

import numpy as np

from . import _dmo

# The meshio cell types dmo holds (its linear elements). meshio's "wedge" has
# Gmsh's node order (meshio's VTK readers and writers reorder VTK's wedges),
# which is a dmo prism's: no reordering here.
MESHIO_TYPES = ("vertex", "line", "triangle", "quad", "tetra", "hexahedron", "wedge", "pyramid")
_TO_MESHIO = {"point": "vertex", "tetrahedron": "tetra", "prism": "wedge"}

# The cell data taken as element references and entities, in order of
# preference: the names dmo's VTK readers use (CellDataPick in src/io/vtk_cells.hpp).
REF_NAMES = ("gmsh:physical", "medit:ref", "CellEntityIds", "ref")
ENTITY_NAMES = ("gmsh:geometrical", "entity")
_PHYSICAL_NAMES = "gmsh:PhysicalNames"  # the passthrough section of Gmsh's physical names

_INT32 = np.iinfo(np.int32)


def _require_meshio(function):
    try:
        import meshio
    except ImportError as exc:
        raise ImportError(f"dmo.{function} needs the meshio package, which is not installed "
                          "(Debian: apt-get install python3-meshio; or pip install meshio)") from exc
    return meshio


def is_meshio_mesh(obj):
    """True for a meshio.Mesh (without importing meshio for other objects)."""
    return type(obj).__module__.split(".")[0] == "meshio" and hasattr(obj, "cells") and hasattr(obj, "points")


def _as_int32(values):
    """The values as int32 when all are integers in its range (integer-valued
    floats too, as the VTK readers take them), else None."""
    a = np.asarray(values)
    if a.ndim != 1 or a.dtype.kind not in "iuf":
        return None
    if a.size and (a.dtype.kind == "f" and not (np.isfinite(a).all() and (a == np.trunc(a)).all())):
        return None
    if a.size and (a.min() < _INT32.min or a.max() > _INT32.max):
        return None
    return a.astype(np.int32)


def _tags(cell_data, names, block_count):
    """Per block, the int32 values of the first of `names` in `cell_data` that
    is an integer array (one per element), else None."""
    for name in names:
        arrays = cell_data.get(name)
        if arrays is None or len(arrays) != block_count:
            continue
        tags = [_as_int32(a) for a in arrays]
        if all(t is not None for t in tags):
            return tags
    return None


def _physical_names_text(entries):
    """Gmsh's $PhysicalNames body for {name: (tag, dim)}, sorted by (dim, tag)."""
    lines = sorted((dim, tag, name) for name, (tag, dim) in entries.items())
    return f"{len(lines)}\n" + "".join(f'{dim} {tag} "{name}"\n' for dim, tag, name in lines)


def _physical_names(text):
    """{name: array([tag, dim])}, as meshio's field_data, from a $PhysicalNames body."""
    out = {}
    for line in text.splitlines()[1:]:
        dim, tag, rest = line.strip().split(maxsplit=2)
        out[rest.strip().strip('"')] = np.array([int(tag), int(dim)])
    return out


def _name_pair(value):
    a = np.asarray(value)
    if a.shape == (2,) and a.dtype.kind in "iu":
        return int(a[0]), int(a[1])
    return None


def from_meshio(m, warn=True):
    """A dmo.Mesh of the meshio.Mesh `m`.

    Every cell block is kept, in order (meshio's types vertex, line,
    triangle, quad, tetra, hexahedron, wedge, pyramid; any other, e.g. a
    quadratic "tetra10", is a dmo.InputError). Every point_data and cell_data
    array becomes Mesh.point_data / cell_data in its dtype (cell data blocks
    concatenated in block order). The first integer cell array named
    gmsh:physical, medit:ref, CellEntityIds or ref gives the blocks' ref, the
    first named gmsh:geometrical or entity their entity, as dmo's VTK readers
    choose. field_data entries [tag, dim] (Gmsh's physical names) become
    Mesh.passthrough["gmsh:PhysicalNames"]. What a dmo.Mesh cannot hold
    (other field_data, point_sets, cell_sets, Gmsh periodic data) is named
    in a UserWarning unless warn=False; dmo.optimize on the meshio.Mesh
    itself keeps all of it.
    """
    meshio = _require_meshio("from_meshio")
    if not isinstance(m, meshio.Mesh):
        raise TypeError(f"from_meshio expects a meshio.Mesh, got {type(m).__name__}")
    blocks = []
    for i, block in enumerate(m.cells):
        if block.type not in MESHIO_TYPES:
            raise _dmo.InputError(f"cell block {i}: meshio cell type '{block.type}' is not one dmo holds "
                                  f"(linear elements only: {', '.join(MESHIO_TYPES)})")
        blocks.append((block.type, np.asarray(block.data)))
    mesh = _dmo.Mesh(m.points, blocks)
    mesh.point_data = {name: np.asarray(values) for name, values in m.point_data.items()}
    cell_data = {}
    for name, arrays in m.cell_data.items():
        if len(arrays) != len(blocks):
            raise _dmo.InputError(f"cell_data '{name}' has {len(arrays)} arrays for {len(blocks)} cell blocks")
        try:
            cell_data[name] = np.concatenate([np.asarray(a) for a in arrays]) if arrays else np.zeros(0)
        except ValueError as exc:
            raise _dmo.InputError(f"cell_data '{name}': its blocks' arrays have different shapes ({exc})") from None
    mesh.cell_data = cell_data
    for attribute, names in (("ref", REF_NAMES), ("entity", ENTITY_NAMES)):
        tags = _tags(m.cell_data, names, len(blocks))
        if tags is not None:
            for view, values in zip(mesh.blocks, tags):
                setattr(view, attribute, values)
    left = []
    names = {}
    for name, value in (m.field_data or {}).items():
        pair = _name_pair(value)
        if pair is None:
            left.append(f"field_data '{name}'")
        else:
            names[name] = pair
    if names:
        mesh.passthrough = {**mesh.passthrough, _PHYSICAL_NAMES: _physical_names_text(names)}
    for what in ("point_sets", "cell_sets", "gmsh_periodic"):
        if getattr(m, what, None):
            left.append(what)
    if left and warn:
        warnings.warn("dmo.from_meshio: " + ", ".join(left) + " not carried by dmo.Mesh "
                      "(dmo.optimize on the meshio.Mesh keeps them)", stacklevel=2)
    return mesh


def _holds(cell_data, names, values):
    """True when one of the arrays called `names` holds exactly `values`."""
    return any(name in cell_data and np.array_equal(np.concatenate(cell_data[name]), values) for name in names)


def _default_ids(ids):
    return ids is None or np.array_equal(ids, np.arange(1, len(ids) + 1))


def to_meshio(mesh, ref_name="gmsh:physical", entity_name="gmsh:geometrical"):
    """A meshio.Mesh of the dmo.Mesh `mesh` (copies).

    One cell block per dmo block, in order, named as meshio names them
    (point -> vertex, tetrahedron -> tetra, prism -> wedge, in the same node
    order). point_data and cell_data keep their dtypes (cell data split per
    block). Block refs become the cell data `ref_name`, entities
    `entity_name` (0 for blocks without), unless a cell array named like a
    reference (or entity) already holds them. vertex_places become point
    data "gmsh:dim_tags", Gmsh's physical names field_data {name: [tag, dim]}.
    2D meshes get (n, 2) points. Element and vertex ids other than 1..n and
    required_vertices have no place in a meshio.Mesh: a UserWarning names them.
    """
    meshio = _require_meshio("to_meshio")
    if not isinstance(mesh, _dmo.Mesh):
        raise TypeError(f"to_meshio expects a dmo.Mesh, got {type(mesh).__name__}")
    blocks = mesh.blocks
    cells = [(_TO_MESHIO.get(b.type, b.type), b.elements) for b in blocks]
    points = mesh.points[:, :2] if mesh.dimension == 2 else mesh.points
    splits = np.cumsum([len(b) for b in blocks])[:-1]
    cell_data = {name: np.split(values, splits) for name, values in mesh.cell_data.items()}
    for attribute, name, names in (("ref", ref_name, REF_NAMES), ("entity", entity_name, ENTITY_NAMES)):
        per_block = [getattr(b, attribute) for b in blocks]
        if all(t is None for t in per_block):
            continue
        per_block = [np.zeros(len(b), np.int32) if t is None else t for b, t in zip(blocks, per_block)]
        if not _holds(cell_data, names + (name,), np.concatenate(per_block)):
            if name in cell_data:
                raise _dmo.InputError(f"cell_data '{name}' differs from the blocks' {attribute} tags: "
                                      f"pass another {attribute}_name")
            cell_data[name] = per_block
    point_data = mesh.point_data
    places = mesh.vertex_places
    if len(places) and "gmsh:dim_tags" not in point_data:
        point_data["gmsh:dim_tags"] = places
    field_data = {}
    if _PHYSICAL_NAMES in mesh.passthrough:
        field_data = _physical_names(mesh.passthrough[_PHYSICAL_NAMES])
    left = []
    if not all(_default_ids(b.ids) for b in blocks) and not _default_ids(
            np.concatenate([b.ids if b.ids is not None else np.zeros(0, np.int64) for b in blocks])):
        left.append("element ids")
    if not _default_ids(mesh.point_ids):
        left.append("vertex ids")
    if len(mesh.required_vertices):
        left.append("required_vertices")
    if left:
        warnings.warn("dmo.to_meshio: " + ", ".join(left) + " have no place in a meshio.Mesh and are left out",
                      stacklevel=2)
    return meshio.Mesh(points, cells, point_data=point_data, cell_data=cell_data, field_data=field_data)


def optimize_meshio(m, options=None, *, fixed=None, **values):
    """dmo.optimize for a meshio.Mesh: (a new meshio.Mesh, the report)."""
    mesh = from_meshio(m, warn=False)  # what it cannot hold is copied from `m` below
    report = _dmo.optimize(mesh, options, fixed=fixed, **values)
    out = copy.deepcopy(m)
    given = np.asarray(m.points)
    out.points = mesh.points[:, :given.shape[1]].astype(given.dtype, copy=False)
    return out, report
