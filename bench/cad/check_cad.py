#!/usr/bin/python3
"""How faithful an optimised tet mesh is to the CAD model of its Gmsh input.

usage: check_cad.py INPUT.msh OUTPUT [--model MODEL.msh] [--geo GEO] [--hausdorff D]
                    [--name NAME] [--run RUN] [--header] [--json]

INPUT is the Gmsh mesh that was optimised (MSH 4, nodes classified on the model's entities);
OUTPUT the optimised mesh in any format meshio reads, with the same vertices in the same order
and the same tetrahedra (checked). MODEL is the same mesh saved with every element
(Mesh.SaveAll: the curves' line elements give their polylines exactly); by default INPUT's
NAME.model.msh beside it when it exists, else INPUT, whose curve polylines are then taken from
the boundary and interface triangle edges between the curve's nodes. Vertices are matched
across the files by their coordinates, bit for bit (an error when they differ). GEO gives the
faces' types (gmsh.model.getType: 'Plane', 'Cylinder', ...); without it a face is planar when
its input vertices lie within 1e-12 of the bounding-box diagonal of their fitted plane.

Prints one markdown row (--header: the table's header first; --json: also a JSON line with
every figure, per face, curve and point):
  q min, q mean   tet mean ratio 12*(3|V|)^(2/3)/sum(l^2), signed by V, before -> after
  inverted        tetrahedra with V <= 0 after
  planes          the largest distance of a vertex of a planar face (its nodes and those of its
                  curves and points; interfaces included) from the plane fitted on the face's
                  input vertices, relative to the diagonal; how many vertices are off by > 1e-12
  curves          the same for the vertices of each model curve and its input polyline; seams
                  (curves inside one face, such as a cylinder's) are counted apart in the JSON
  points          model points (dim-0 entity nodes) not bit-identical
  interface       nodes on faces shared by two volumes: how many moved, the largest distance
                  of one from the input interface triangles, the two-sided Hausdorff distance
                  of the interface (relative to the diagonal)
  boundary H      two-sided Hausdorff distance of the boundary (tet faces used once) relative
                  to the diagonal: vertices, edge midpoints and 10 inner points of each triangle
                  of one side, exact distances to the other side's triangles; 'yes' under
                  'within' when it is at most D (--hausdorff, relative to the diagonal)
"""
import argparse
import contextlib
import io
import json
import os
import sys

import gmsh
import meshio
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from distances import TriangleSurface, hausdorff, point_segments_distance  # noqa: E402

EXACT = 1e-12   # the faithfulness tolerance, relative to the bounding-box diagonal
TET_FACES = ((1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1))
TET_EDGES = ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))


def fail(msg):
    sys.exit("check_cad.py: " + msg)


def read_tets(path):
    """Points and tetrahedra of a mesh file (meshio), with each tet's Gmsh entity if stored."""
    try:
        with contextlib.redirect_stdout(io.StringIO()):  # meshio prints a blank line on some files
            m = meshio.read(path)
    except Exception as e:  # meshio raises many kinds
        fail("%s: cannot read: %s" % (path, e))
    tets, entity = [], []
    geo = m.cell_data.get("gmsh:geometrical")
    for i, block in enumerate(m.cells):
        if block.type == "tetra":
            tets.append(block.data)
            entity.append(geo[i] if geo is not None else np.zeros(len(block.data), dtype=int))
    if not tets:
        fail("%s: no tetrahedra" % path)
    return np.asarray(m.points, dtype=float)[:, :3], np.vstack(tets).astype(np.int64), np.concatenate(entity)


def mean_ratio(P, T):
    a, b, c, d = (P[T[:, i]] for i in range(4))
    vol = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0
    l2 = sum(np.einsum("ij,ij->i", P[T[:, i]] - P[T[:, j]], P[T[:, i]] - P[T[:, j]]) for i, j in TET_EDGES)
    return np.sign(vol) * 12.0 * np.cbrt(3.0 * np.abs(vol)) ** 2 / l2, vol


def tet_faces(T, entity):
    """Boundary faces (used by one tet) and interface faces (shared by tets of two entities)."""
    F = np.sort(np.vstack([T[:, f] for f in TET_FACES]), axis=1)
    owner = np.tile(entity, 4)
    order = np.lexsort(F.T[::-1])
    F, owner = F[order], owner[order]
    new = np.ones(len(F), dtype=bool)
    new[1:] = np.any(F[1:] != F[:-1], axis=1)
    start = np.flatnonzero(new)
    count = np.diff(np.append(start, len(F)))
    boundary = F[start[count == 1]]
    pair = start[count == 2]
    interface = F[pair[owner[pair] != owner[pair + 1]]]
    return boundary, interface


def face_types(geo):
    """{(dim, tag): type} of the CAD model in GEO."""
    gmsh.open(geo)
    types = {(d, t): gmsh.model.getType(d, t) for d, t in gmsh.model.getEntities()}
    gmsh.clear()
    return types


class Model:
    """The model's entities with their nodes as indices into INPUT's points."""

    def __init__(self, path, P):
        gmsh.open(path)
        key = {P[i].tobytes(): i for i in range(len(P))}
        if len(key) != len(P):
            fail("%s: two vertices at the same place: cannot match vertices by coordinates" % path)
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        xyz = xyz.reshape(-1, 3)
        self.index = {}
        for t, x in zip(tags, xyz):
            i = key.get(np.ascontiguousarray(x, dtype=float).tobytes())
            if i is None:
                fail("%s: node %d at %r is not a vertex of the input" % (path, t, tuple(x)))
            self.index[int(t)] = i
        if len(self.index) != len(P):
            fail("%s: %d nodes, the input %d vertices" % (path, len(self.index), len(P)))
        self.entities = gmsh.model.getEntities()
        self.own, self.closure, self.up, self.lines = {}, {}, {}, {}
        for d, t in self.entities:
            self.own[d, t] = self.nodes(gmsh.model.mesh.getNodes(d, t, includeBoundary=False)[0])
            self.closure[d, t] = self.nodes(gmsh.model.mesh.getNodes(d, t, includeBoundary=True)[0])
            self.up[d, t] = [int(u) for u in gmsh.model.getAdjacencies(d, t)[0]]
            if d == 1:
                etypes, _, enodes = gmsh.model.mesh.getElements(1, t)
                segs = [self.nodes(n).reshape(-1, 2) for et, n in zip(etypes, enodes) if et == 1]
                self.lines[t] = np.vstack(segs) if segs else None
        gmsh.clear()

    def nodes(self, tags):
        return np.array([self.index[int(t)] for t in tags], dtype=np.int64)


def derived_polyline(model, t, faces):
    """Edges of the given faces between nodes of curve t: at least one inside the curve, or its
    two end points when it has no inner node."""
    closure, own = set(model.closure[1, t].tolist()), set(model.own[1, t].tolist())
    edges = set()
    for f in faces:
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            if a in closure and b in closure and (a in own or b in own or not own):
                edges.add((min(a, b), max(a, b)))
    return np.array(sorted(edges), dtype=np.int64).reshape(-1, 2)


def plane_deviation(X_in, X_out, diag):
    c = X_in.mean(axis=0)
    n = np.linalg.svd(X_in - c)[2][-1]
    return np.abs((X_in - c) @ n) / diag, np.abs((X_out - c) @ n) / diag


def check(a):
    gmsh.initialize(["check_cad"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    P0, T0, entity = read_tets(a.input)
    P1, T1, _ = read_tets(a.output)
    if len(P0) != len(P1) or not np.array_equal(T0, T1):
        fail("%s: not the vertices and tetrahedra of %s (%d vs %d vertices, %d vs %d tets, same order needed)"
             % (a.output, a.input, len(P1), len(P0), len(T1), len(T0)))
    diag = float(np.linalg.norm(P0.max(axis=0) - P0.min(axis=0)))
    model_path = a.model or (a.input[:-4] + ".model.msh" if a.input.endswith(".msh") else a.input)
    if not os.path.exists(model_path):
        model_path = a.input
    types = face_types(a.geo) if a.geo else None
    model = Model(model_path, P0)
    boundary, interface = tet_faces(T0, entity)
    moved = np.any(P0 != P1, axis=1)
    r = {"mesh": a.name or os.path.basename(a.input), "run": a.run, "input": a.input, "output": a.output,
         "model": model_path, "diagonal": diag, "vertices": len(P0), "tets": len(T0),
         "moved_vertices": int(moved.sum())}

    q0, _ = mean_ratio(P0, T0)
    q1, v1 = mean_ratio(P1, T1)
    r["quality"] = {"min_before": float(q0.min()), "min_after": float(q1.min()), "mean_before": float(q0.mean()),
                    "mean_after": float(q1.mean()), "inverted_after": int((v1 <= 0).sum())}

    # planar faces, boundary and interface
    planes, off_planes, plane_vertices, plane_max = [], set(), set(), 0.0
    for d, t in model.entities:
        if d != 2 or not model.up[d, t] or len(model.closure[d, t]) < 3:
            continue
        V = model.closure[d, t]
        dev_in, dev_out = plane_deviation(P0[V], P1[V], diag)
        planar = types[d, t] == "Plane" if types else dev_in.max() <= EXACT
        if not planar:
            continue
        off = V[dev_out > EXACT]
        planes.append({"face": t, "interface": len(model.up[d, t]) > 1, "vertices": len(V),
                       "input_flatness": float(dev_in.max()), "max_distance": float(dev_out.max()),
                       "off": len(off), "off_inner": int(np.isin(off, model.own[d, t]).sum())})
        off_planes.update(off.tolist())
        plane_vertices.update(V.tolist())
        plane_max = max(plane_max, float(dev_out.max()))
    surfaces = sum(1 for d, t in model.entities if d == 2 and model.up[d, t])
    r["planes"] = {"faces": len(planes), "of_faces": surfaces, "vertices": len(plane_vertices), "max_distance": plane_max,
                   "off": len(off_planes), "per_face": planes}

    # curves against their input polylines
    curves, off_curves, curve_vertices, curve_max, sources, degenerate = [], set(), set(), 0.0, set(), 0
    faces = np.vstack([boundary, interface])
    for d, t in model.entities:
        if d != 1:
            continue
        segs = model.lines.get(t)
        if segs is None and len(model.own[d, t]) == 0 and len(np.unique(model.closure[d, t])) <= 1:
            degenerate += 1  # a curve of zero length (a sphere's pole): its point is checked as a point
            continue
        sources.add("elements" if segs is not None else "derived")
        if segs is None:
            segs = derived_polyline(model, t, faces)
        if len(segs) == 0:
            fail("%s: curve %d has nodes but no polyline" % (model_path, t))
        V = model.closure[d, t]
        dist = point_segments_distance(P1[V], P0[segs[:, 0]], P0[segs[:, 1]]) / diag
        off = V[dist > EXACT]
        seam = len(model.up[d, t]) == 1
        curves.append({"curve": t, "seam": seam, "surfaces": model.up[d, t], "vertices": len(V),
                       "segments": len(segs), "max_distance": float(dist.max()), "off": len(off)})
        off_curves.update(off.tolist())
        curve_vertices.update(V.tolist())
        curve_max = max(curve_max, float(dist.max()))
    r["curves"] = {"curves": len(curves), "vertices": len(curve_vertices), "max_distance": curve_max,
                   "off": len(off_curves), "degenerate": degenerate, "polylines": "+".join(sorted(sources)),
                   "per_curve": curves}

    # model points, bit for bit
    points = []
    for d, t in model.entities:
        if d == 0:
            for i in model.own[d, t]:
                points.append({"point": t, "moved": bool(np.any(P0[i].view(np.uint64) != P1[i].view(np.uint64))),
                               "distance": float(np.linalg.norm(P1[i] - P0[i]) / diag),
                               "curves": [c for (e, c), V in model.closure.items() if e == 1 and i in V]})
    r["points"] = {"points": len(points), "moved": sum(p["moved"] for p in points), "per_point": points}

    # material interfaces
    if len(interface):
        V = np.unique(interface)
        dist = TriangleSurface(P0, interface).distance(P1[V]) / diag
        r["interface"] = {"triangles": len(interface), "vertices": len(V), "moved": int(moved[V].sum()),
                          "max_distance": float(dist.max()),
                          "hausdorff": hausdorff(P0, interface, P1, interface) / diag}
    else:
        r["interface"] = None

    r["boundary"] = {"triangles": len(boundary), "hausdorff": hausdorff(P0, boundary, P1, boundary) / diag,
                     "bound": a.hausdorff}
    r["boundary"]["within"] = None if a.hausdorff is None else bool(r["boundary"]["hausdorff"] <= a.hausdorff)
    gmsh.finalize()
    return r


HEADER = ("| mesh | run | q min | q mean | inverted | planes: max d/diag | off planes | curves: max d/diag "
          "| off curves | points moved | interface moved | interface max d/diag | interface H/diag "
          "| boundary H/diag | within |\n|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")


def row(r):
    q, pl, cu, pt, it, bd = r["quality"], r["planes"], r["curves"], r["points"], r["interface"], r["boundary"]
    e = lambda x: "%.1e" % x  # noqa: E731
    cells = [r["mesh"], r["run"] or "", "%.3f → %.3f" % (q["min_before"], q["min_after"]),
             "%.3f → %.3f" % (q["mean_before"], q["mean_after"]), str(q["inverted_after"]),
             e(pl["max_distance"]), "%d of %d" % (pl["off"], pl["vertices"]),
             e(cu["max_distance"]), "%d of %d" % (cu["off"], cu["vertices"]),
             "%d of %d" % (pt["moved"], pt["points"])]
    if it:
        cells += ["%d of %d" % (it["moved"], it["vertices"]), e(it["max_distance"]), e(it["hausdorff"])]
    else:
        cells += ["-", "-", "-"]
    within = "-" if bd["within"] is None else ("yes" if bd["within"] else "NO (> %g)" % bd["bound"])
    cells += [e(bd["hausdorff"]), within]
    return "| " + " | ".join(cells) + " |"


def main():
    ap = argparse.ArgumentParser(description="CAD faithfulness of an optimised Gmsh tet mesh (see the module doc)")
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--model", help="the input saved with every element (default: INPUT's .model.msh if present)")
    ap.add_argument("--geo", help="the CAD model the input was meshed from (face types)")
    ap.add_argument("--hausdorff", type=float, help="bound on the boundary's Hausdorff distance / diagonal")
    ap.add_argument("--name", help="mesh name in the row (default: INPUT's file name)")
    ap.add_argument("--run", default="", help="what was run, for the row")
    ap.add_argument("--header", action="store_true", help="print the table header first")
    ap.add_argument("--json", action="store_true", help="also print a JSON line with every figure")
    a = ap.parse_args()
    r = check(a)
    if a.header:
        print(HEADER)
    print(row(r))
    if a.json:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
