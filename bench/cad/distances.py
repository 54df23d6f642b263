"""Exact point-to-triangle and point-to-segment distances and a sampled two-sided Hausdorff
distance between triangle surfaces, for bench/cad/check_cad.py."""
import numpy as np
from scipy.spatial import cKDTree


def _dot(u, v):
    return np.einsum("ij,ij->i", u, v)


def closest_on_triangles(p, a, b, c):
    """The closest point of triangle (a[i], b[i], c[i]) to p[i], for arrays of shape (n, 3):
    the Voronoi-region walk of Ericson, Real-Time Collision Detection, 5.1.5."""
    ab, ac, ap = b - a, c - a, p - a
    bp, cp = p - b, p - c
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        t_ab = d1 / (d1 - d3)
        t_ac = d2 / (d2 - d6)
        t_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        s = va + vb + vc
        v_in, w_in = vb / s, vc / s
    regions = [
        (d1 <= 0) & (d2 <= 0),
        (d3 >= 0) & (d4 <= d3),
        (vc <= 0) & (d1 >= 0) & (d3 <= 0),
        (d6 >= 0) & (d5 <= d6),
        (vb <= 0) & (d2 >= 0) & (d6 <= 0),
        (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),
    ]
    points = [a, b, a + t_ab[:, None] * ab, c, a + t_ac[:, None] * ac, b + t_bc[:, None] * (c - b)]
    out = a + v_in[:, None] * ab + w_in[:, None] * ac
    taken = np.zeros(len(p), dtype=bool)
    for region, q in zip(regions, points):
        pick = region & ~taken
        out[pick] = q[pick]
        taken |= pick
    return out


def point_segments_distance(p, a, b):
    """Distance of each point p[i] to the nearest of the segments (a[j], b[j]): shape (n,)."""
    if len(a) == 0:
        return np.full(len(p), np.inf)
    d = b - a                                                   # (m, 3)
    len2 = np.einsum("ij,ij->i", d, d)
    rel = p[:, None, :] - a[None, :, :]                         # (n, m, 3)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(len2 > 0, np.einsum("nmk,mk->nm", rel, d) / len2, 0.0)
    t = np.clip(t, 0.0, 1.0)
    gap = rel - t[:, :, None] * d[None, :, :]
    return np.sqrt(np.einsum("nmk,nmk->nm", gap, gap)).min(axis=1)


class TriangleSurface:
    """A triangle set (points P, triangles T) answering exact distances of query points."""

    def __init__(self, P, T):
        self.A, self.B, self.C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
        centroid = (self.A + self.B + self.C) / 3.0
        self.reach = max(float(np.max(np.linalg.norm(X - centroid, axis=1))) for X in (self.A, self.B, self.C))
        self.centroids = cKDTree(centroid)
        self.vertices = cKDTree(P[np.unique(T)])

    def distance(self, Q, chunk=4096):
        """Exact distance of each point of Q to the triangles: the nearest vertex bounds it from
        above, so only triangles whose centroid lies within that bound plus the largest
        centroid-to-corner reach can hold a closer point."""
        out = np.empty(len(Q))
        for s in range(0, len(Q), chunk):
            q = Q[s:s + chunk]
            bound, _ = self.vertices.query(q)
            lists = self.centroids.query_ball_point(q, bound + self.reach)
            rows = np.repeat(np.arange(len(q)), [len(c) for c in lists])
            tris = np.fromiter((t for c in lists for t in c), dtype=np.int64, count=len(rows))
            best = bound.copy()
            if len(rows):
                x = closest_on_triangles(q[rows], self.A[tris], self.B[tris], self.C[tris])
                np.minimum.at(best, rows, np.linalg.norm(x - q[rows], axis=1))
            out[s:s + chunk] = best
        return out


# Barycentric sample pattern inside a triangle: the 10 interior points of the lattice of
# sixths (corners and edge midpoints are sampled separately).
_INNER = np.array([[i, j, 6 - i - j] for i in range(1, 5) for j in range(1, 6 - i)], dtype=float) / 6.0


def surface_samples(P, T):
    """Vertices, edge midpoints and 10 inner points of each triangle of (P, T)."""
    A, B, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
    inner = (_INNER[None, :, 0:1] * A[:, None, :] + _INNER[None, :, 1:2] * B[:, None, :] +
             _INNER[None, :, 2:3] * C[:, None, :]).reshape(-1, 3)
    return np.vstack([P[np.unique(T)], (A + B) / 2, (B + C) / 2, (C + A) / 2, inner])


def hausdorff(P1, T1, P2, T2):
    """Two-sided Hausdorff distance between the triangle sets (P1, T1) and (P2, T2): samples of
    each side, exact distances to the other side's triangles."""
    if len(T1) == 0 or len(T2) == 0:
        return 0.0 if len(T1) == len(T2) else float("inf")
    one = TriangleSurface(P2, T2).distance(surface_samples(P1, T1)).max()
    two = TriangleSurface(P1, T1).distance(surface_samples(P2, T2)).max()
    return float(max(one, two))
