#!/usr/bin/python3
"""Folded-mesh campaign: folded copies of meshes (1, 5, 20 vertices; mirrored
or displaced by 3x the local edge length; interior or boundary vertices), each
optimised with --boundary slide and fixed. Prints a table of cases: fully
untangled, still inverted, blow-ups (a vertex beyond 10x the bounding-box
diagonal from the input's box), more inverted than the input, exit status.
Inverted counts are measured here from the output (signed tet volumes, signed
planar areas), independently of dmo's report.

usage: run_folded.py --dmo build/release/apps/dmo MESH... [--seeds 1] [--jobs 2] [--option=--flag=value ...]
"""
import argparse
import concurrent.futures
import itertools
import json
import os
import subprocess
import sys
import tempfile

import meshio
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def signed_sizes(mesh):
    for kind in ("tetra", "triangle", "quad"):
        blocks = [c.data for c in mesh.cells if c.type == kind]
        if blocks:
            break
    cells = np.concatenate(blocks)
    p = np.asarray(mesh.points, float)
    if p.shape[1] == 2:
        p = np.c_[p, np.zeros(len(p))]
    if kind == "tetra":
        a, b, c, d = (p[cells[:, i]] for i in range(4))
        return kind, np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a)
    k = cells.shape[1]
    if np.ptp(p[:, 2]) > 0:  # a surface: folded when the normal opposes the mean of its corners' normals
        n = np.cross(p[cells[:, 1]] - p[cells[:, 0]], p[cells[:, -1]] - p[cells[:, 0]]) if k == 3 else \
            np.cross(p[cells[:, 2]] - p[cells[:, 0]], p[cells[:, 3]] - p[cells[:, 1]])
        def against_corners(excluded):  # corner normals without the excluded elements (all where none is left)
            corner, every = np.zeros_like(p), np.zeros_like(p)
            for i in range(k):
                np.add.at(every, cells[:, i], n)
                np.add.at(corner, cells[:, i], n * (~excluded)[:, None])
            empty = np.linalg.norm(corner, axis=1) == 0
            corner[empty] = every[empty]
            corner /= np.maximum(np.linalg.norm(corner, axis=1), 1e-300)[:, None]
            return np.einsum("ij,ij->i", n, corner[cells].sum(axis=1))
        s = against_corners(np.zeros(len(cells), bool))
        if np.any(s < 0):  # again without the folded ones: they skew their corners' normals
            s = against_corners(s < 0)
        return kind, s
    # corner areas along the plane normal (z for planar meshes), smallest per element
    corners = [np.cross(p[cells[:, (i + 1) % k]] - p[cells[:, i]], p[cells[:, (i - 1) % k]] - p[cells[:, i]])[:, 2]
               for i in range(k)]
    return kind, np.min(corners, axis=0) if k == 4 else corners[0]


def inverted(mesh, sign):
    kind, s = signed_sizes(mesh)
    return int(np.sum(~(s * sign > 0)))


def run_case(args, base, mesh_path, count, mode, where, boundary, seed):
    with tempfile.TemporaryDirectory() as tmp:
        folded = os.path.join(tmp, "folded.vtk")
        fold = subprocess.run([os.path.join(HERE, "fold_mesh.py"), base, folded, "--count", str(count), "--mode", mode,
                               "--where", where, "--seed", str(seed)], capture_output=True, text=True)
        if fold.returncode != 0:
            return None
        src = meshio.read(base)
        kind, s0 = signed_sizes(src)
        sign = 1.0 if np.sum(s0) >= 0 else -1.0
        fm = meshio.read(folded)
        inv_in = inverted(fm, sign)
        out = os.path.join(tmp, "out.vtk")
        rep = os.path.join(tmp, "r.json")
        r = subprocess.run([args.dmo, "optimize", folded, "-o", out, "--boundary", boundary, "--report", rep, "-q",
                            "--threads", "2"] + args.option, capture_output=True, text=True, timeout=600)
        row = dict(mesh=os.path.basename(mesh_path), count=count, mode=mode, where=where, boundary=boundary, seed=seed,
                   rc=r.returncode, inverted_in=inv_in)
        if not os.path.exists(out):
            row.update(inverted_out=None, blowup=None, stderr=r.stderr.strip()[-200:])
            return row
        om = meshio.read(out)
        p0 = np.asarray(src.points, float)
        p1 = np.asarray(om.points, float)
        lo, hi = p0.min(0), p0.max(0)
        diag = np.linalg.norm(hi - lo)
        outside = np.linalg.norm(np.maximum(0, np.maximum(lo - p1, p1 - hi)), axis=1) if np.all(np.isfinite(p1)) else np.array([np.inf])
        row.update(inverted_out=inverted(om, sign), blowup=bool(outside.max() > 10 * diag),
                   outside_box=float(outside.max() / diag))
        return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dmo", required=True)
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--json")
    ap.add_argument("--option", action="append", default=[], help="an extra dmo option (repeatable), e.g. --option=--focus=0")
    ap.add_argument("meshes", nargs="+")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = []
        for m in a.meshes:
            base = os.path.join(tmp, os.path.basename(m) + ".vtk")
            subprocess.run([a.dmo, "convert", m, base], check=True, capture_output=True)
            for count, mode, where, boundary, seed in itertools.product(
                    (1, 5, 20), ("mirror", "displace"), ("interior", "boundary"), ("slide", "fixed"), range(1, a.seeds + 1)):
                cases.append((a, base, m, count, mode, where, boundary, seed))
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            for row in pool.map(lambda c: run_case(*c), cases):
                if row:
                    rows.append(row)
    if a.json:
        json.dump(rows, open(a.json, "w"), indent=1)
    print("| mesh | cases | folded input | fully untangled | still inverted | blow-ups | more inverted | exit 5 | other exits |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    total = [0] * 8
    for name in sorted({r["mesh"] for r in rows}):
        rs = [r for r in rows if r["mesh"] == name]
        t = [len(rs), sum(r["inverted_in"] > 0 for r in rs),
             sum(r["inverted_in"] > 0 and r["inverted_out"] == 0 for r in rs),
             sum((r["inverted_out"] or 0) > 0 for r in rs), sum(bool(r["blowup"]) for r in rs),
             sum(r["inverted_out"] is not None and r["inverted_out"] > r["inverted_in"] for r in rs),
             sum(r["rc"] == 5 for r in rs), sum(r["rc"] not in (0, 5) for r in rs)]
        total = [x + y for x, y in zip(total, t)]
        print("| %s | %s |" % (name, " | ".join(map(str, t))))
    print("| **all** | %s |" % " | ".join(map(str, total)))
    bad = [r for r in rows if r["blowup"] or (r["inverted_out"] is not None and r["inverted_out"] > r["inverted_in"])
           or r["rc"] not in (0, 5) or ((r["inverted_out"] or 0) > 0) != (r["rc"] == 5)]
    for r in bad:
        print("FAIL", r, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
