#!/usr/bin/python3
"""Writes a folded copy of a mesh: a few vertices mirrored through the opposite
face (tets) or edge (triangles, quads) of one of their elements, or displaced
by a multiple of their local edge length. Seeded, so every case can be rerun.

usage: fold_mesh.py IN OUT.vtk --count N --mode mirror|displace [--where interior|boundary]
                    [--factor 3] [--seed S]
"""
import argparse
import sys

import meshio
import numpy as np


def primary_cells(mesh):
    for kind in ("tetra", "triangle", "quad"):
        blocks = [c.data for c in mesh.cells if c.type == kind]
        if blocks:
            return kind, np.concatenate(blocks)
    sys.exit("no tetra, triangle or quad cells")


def boundary_vertices(kind, cells, npts):
    if kind == "tetra":
        faces = np.concatenate([cells[:, [1, 2, 3]], cells[:, [0, 2, 3]], cells[:, [0, 1, 3]], cells[:, [0, 1, 2]]])
    else:
        k = cells.shape[1]
        faces = np.concatenate([cells[:, [i, (i + 1) % k]] for i in range(k)])
    faces = np.sort(faces, axis=1)
    uniq, counts = np.unique(faces, axis=0, return_counts=True)
    flag = np.zeros(npts, bool)
    flag[uniq[counts == 1].ravel()] = True
    return flag


def jitter(pts, kind, cells, used, on_boundary, factor, rng):
    """Volume and planar meshes: interior vertices; surfaces: every vertex, in its tangent plane."""
    surface = kind != "tetra" and np.ptp(pts[:, 2]) > 0
    k = cells.shape[1]
    edges = np.concatenate([cells[:, [i, (i + 1) % k]] for i in range(k)]) if kind != "tetra" else \
        np.concatenate([cells[:, [i, j]] for i in range(4) for j in range(i + 1, 4)])
    length = np.zeros(len(pts)); count = np.zeros(len(pts))
    el = np.linalg.norm(pts[edges[:, 0]] - pts[edges[:, 1]], axis=1)
    for c in (0, 1):
        np.add.at(length, edges[:, c], el); np.add.at(count, edges[:, c], 1)
    length /= np.maximum(count, 1)
    normal = np.zeros_like(pts)
    if surface:
        n = np.cross(pts[cells[:, 1]] - pts[cells[:, 0]], pts[cells[:, 2]] - pts[cells[:, 0]])
        for c in range(k):
            np.add.at(normal, cells[:, c], n)
        normal /= np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]
    move = used if surface else used[~on_boundary[used]]
    d = rng.uniform(-1, 1, size=(len(move), 3))
    if kind != "tetra" and not surface:
        d[:, 2] = 0
    if surface:
        d -= np.sum(d * normal[move], axis=1)[:, None] * normal[move]
    pts[move] += factor * length[move][:, None] * d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--count", type=int, default=1)
    ap.add_argument("--mode", choices=["mirror", "displace", "jitter"], default="mirror")
    ap.add_argument("--where", choices=["interior", "boundary"], default="interior")
    ap.add_argument("--factor", type=float, default=3.0)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    mesh = meshio.read(a.input)
    kind, cells = primary_cells(mesh)
    pts = np.array(mesh.points, dtype=float)
    if pts.shape[1] == 2:
        pts = np.c_[pts, np.zeros(len(pts))]
    used = np.unique(cells)
    on_boundary = boundary_vertices(kind, cells, len(pts))
    pool = used[on_boundary[used]] if a.where == "boundary" else used[~on_boundary[used]]
    if len(pool) == 0:
        sys.exit("no %s vertices" % a.where)
    rng = np.random.default_rng(a.seed)
    if a.mode == "jitter":  # every vertex (surfaces: along the surface) by up to factor x its edge length
        jitter(pts, kind, cells, used, on_boundary, a.factor, rng)
        meshio.write(a.output, meshio.Mesh(pts, [(kind, cells)]), file_format="vtk", binary=False)
        return
    chosen = rng.choice(pool, size=min(a.count, len(pool)), replace=False)
    incident = {}
    for e, c in enumerate(cells):
        for v in c:
            incident.setdefault(int(v), []).append(e)
    planar = np.ptp(pts[:, 2]) == 0
    for v in chosen:
        v = int(v)
        ring = np.unique(cells[incident[v]])
        ring = ring[ring != v]
        length = np.mean(np.linalg.norm(pts[ring] - pts[v], axis=1))
        if a.mode == "displace":
            d = rng.normal(size=3)
            if planar:
                d[2] = 0
            pts[v] += a.factor * length * d / np.linalg.norm(d)
            continue
        e = incident[v][rng.integers(len(incident[v]))]
        others = [int(w) for w in cells[e] if w != v]
        if kind == "tetra":  # mirror through the plane of the opposite face
            p0, p1, p2 = pts[others]
            n = np.cross(p1 - p0, p2 - p0)
            n /= np.linalg.norm(n)
            pts[v] -= 2 * np.dot(pts[v] - p0, n) * n
        else:  # mirror through the line of an opposite edge (in the element's plane)
            k = len(cells[e])
            i = list(cells[e]).index(v)
            p0, p1 = pts[cells[e][(i + 1) % k]], pts[cells[e][(i + 2) % k]] if k == 3 else pts[cells[e][(i + 3) % k]]
            if k == 4:
                p0, p1 = pts[cells[e][(i + 1) % k]], pts[cells[e][(i + 3) % k]]
            t = p1 - p0
            t /= np.linalg.norm(t)
            foot = p0 + np.dot(pts[v] - p0, t) * t
            pts[v] = 2 * foot - pts[v]
    out = meshio.Mesh(pts, [(kind, cells)])
    meshio.write(a.output, out, file_format="vtk", binary=False)
    print(" ".join(str(int(v)) for v in chosen))


if __name__ == "__main__":
    main()
