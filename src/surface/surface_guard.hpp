#pragma once
// Keeps sliding vertices close to the INPUT surface. The estimated surface
// interpolates the input vertices, but a quadratic patch fitted on a coarse or
// noisy one-ring can bend away from the input triangles a short distance from
// its vertex; a candidate is admissible only if it lies within `tolerance`
// times the local edge length of the input triangles around its nearest
// original vertex (its two-ring of faces), and so must the midpoints of the
// edges and the centroids of the surface triangles it would form with its
// neighbours (flat triangles must not cut through the input's creases); and
// the input vertices its triangles covered must stay within the tolerance of
// them (the other direction of the distance). This bounds the Hausdorff
// distance between input and output surfaces both ways by construction.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/point_triangle.hpp"
#include "mesh/element_slot.hpp"
#include "mesh/keep_if_new.hpp"
#include "mesh/surface_topology.hpp"
#include "mesh/topology.hpp"
#include "parallel/thread_count.hpp"

namespace dmo {

class SurfaceGuard {
public:
    /// `tolerance` is relative to the local edge length; `cap` is an absolute
    /// bound (long CAD triangles would otherwise allow large deviations).
    /// `topology`: the adjacency of `triangles` (kept by reference: it must
    /// outlive the guard). `threads`: for the set-up (0 = all hardware
    /// threads); the guard is the same for any count.
    SurfaceGuard(const std::vector<Vec3>& points, std::vector<std::int32_t> triangles, const SurfaceTopology& topology,
                 double tolerance, double cap, int threads = 0)
        : points_(points), triangles_(std::move(triangles)), tolerance_(tolerance),
          faces_(topology.vertex_all_faces) {  // degenerate faces too: they bound the distance like any other
        // Small surfaces on one thread: a parallel region costs more than their work.
        const int workers = points_.size() < 2048 ? 1 : resolve_threads(threads);
        shapes_.resize(triangles_.size() / 3);
        const auto face_count = static_cast<std::int64_t>(shapes_.size());
#pragma omp parallel for schedule(static) num_threads(workers)
        for (std::int64_t fi = 0; fi < face_count; ++fi) {
            const auto f = static_cast<std::size_t>(fi);
            const Vec3 &a = points_[triangles_[3 * f]], &b = points_[triangles_[3 * f + 1]], &c = points_[triangles_[3 * f + 2]];
            FaceShape& shape = shapes_[f];
            shape.centre = (1.0 / 3.0) * (a + b + c);
            shape.radius = std::max({norm(a - shape.centre), norm(b - shape.centre), norm(c - shape.centre)});
            const Vec3 n = cross(b - a, c - a);
            const double area2 = norm(n);
            // Needles and points have no reliable plane: they take the exact distance.
            shape.flat = area2 > 1e-12 * std::max({norm2(b - a), norm2(c - b), norm2(a - c)});
            if (!shape.flat) continue;
            shape.normal = (1.0 / area2) * n;
            // Inward normals of the edges: a point is over the face when it is on their inner side.
            const Vec3* corner[3] = {&a, &b, &c};
            for (int i = 0; i < 3; ++i) {
                const Vec3& p0 = *corner[i];
                const Vec3& p1 = *corner[(i + 1) % 3];
                shape.edge_normal[static_cast<std::size_t>(i)] = cross(shape.normal, p1 - p0);
                shape.edge_offset[static_cast<std::size_t>(i)] = dot(shape.edge_normal[static_cast<std::size_t>(i)], p0);
            }
        }
        limit2_.assign(points_.size(), 0.0);
        const auto vertex_count = static_cast<std::int64_t>(points_.size());
#pragma omp parallel for schedule(static) num_threads(workers)
        for (std::int64_t vi = 0; vi < vertex_count; ++vi) {
            const auto v = static_cast<std::size_t>(vi);
            double sum = 0;
            int count = 0;
            for (std::int32_t f : faces_.row(v))
                for (int j = 0; j < 3; ++j) {
                    const std::int32_t w = triangles_[3 * static_cast<std::size_t>(f) + j];
                    if (w != static_cast<std::int32_t>(v)) sum += norm(points_[w] - points_[v]), ++count;
                }
            const double h = count ? sum / count : 0.0;
            const double limit = std::min(tolerance_ * h, cap);
            limit2_[v] = limit * limit;
        }
        build_two_rings();
    }

    /// What judging the candidates of one vertex update needs, gathered once
    /// (prepare()) because none of it depends on the candidate: the other two
    /// corners of each surface triangle of the vertex at their current
    /// positions, its neighbours, and the input vertices whose coverage the move
    /// can change, each with the triangles of the fan that decide it.
    struct Fan {
        std::int32_t vertex = -1;
        std::vector<std::array<Vec3, 2>> corners;  ///< per face of the vertex: the other two corners
        std::vector<std::int32_t> face_ids;        ///< those faces
        std::vector<Vec3> neighbors;               ///< current positions of the distinct neighbours
        std::vector<std::int32_t> neighbor_ids;    ///< their indices
        std::vector<std::array<std::int32_t, 2>> neighbor_faces;  ///< per neighbour: two faces of the edge to it (-1: none)
        struct Watch {
            Vec3 input;                            ///< the input position of the watched vertex
            double limit2 = 0;
            std::int32_t begin = 0, end = 0;       ///< its faces: watch_faces[begin, end) index `corners`
        };
        std::vector<Watch> watches;
        std::vector<std::int32_t> watch_faces;
    };

    /// Prepares `fan` for moves of vertex v with the other vertices at `current`.
    void prepare(std::int32_t v, const std::vector<Vec3>& current, Fan& fan) const {
        fan.vertex = v;
        fan.corners.clear();
        fan.face_ids.clear();
        fan.neighbors.clear();
        fan.neighbor_ids.clear();
        fan.neighbor_faces.clear();
        fan.watches.clear();
        fan.watch_faces.clear();
        const auto faces = faces_.row(static_cast<std::size_t>(v));
        std::vector<std::int32_t>& ids = fan.neighbor_ids;  // distinct (fans are small: linear search)
        for (std::int32_t f : faces) {
            const std::size_t i = 3 * static_cast<std::size_t>(f);
            const int slot = first_slot<3>(&triangles_[i], v);
            const std::int32_t a = triangles_[i + static_cast<std::size_t>((slot + 1) % 3)], b = triangles_[i + static_cast<std::size_t>((slot + 2) % 3)];
            fan.corners.push_back({current[a], current[b]});
            fan.face_ids.push_back(f);
            for (std::int32_t w : {a, b}) {
                const auto at = static_cast<std::size_t>(std::find(ids.begin(), ids.end(), w) - ids.begin());
                if (at == ids.size()) ids.push_back(w), fan.neighbors.push_back(current[w]), fan.neighbor_faces.push_back({f, -1});
                else if (fan.neighbor_faces[at][1] < 0) fan.neighbor_faces[at][1] = f;
            }
        }
        // The other direction of the distance: an input vertex w (v itself or a
        // neighbour) that lies within its tolerance of the current triangles
        // around w must stay so when v moves. Every input vertex starts on its
        // own fan, so by induction it stays within tolerance of the output
        // surface and the Hausdorff distance is bounded both ways (a point that
        // its fan no longer covers has been left to other faces and is not
        // checked). Only the faces of w that contain v move with v: w is
        // watched unless the others already cover it, or it is not covered now.
        const Vec3& here = current[static_cast<std::size_t>(v)];
        const auto watch = [&](std::int32_t w) {
            const Vec3& p = points_[static_cast<std::size_t>(w)];
            const double limit2 = limit2_[static_cast<std::size_t>(w)];
            // Covered by a face of w without v, whatever v does? (w's own current
            // position, a corner of each such face, answers first.)
            bool without_v = false;
            for (std::int32_t f : faces_.row(static_cast<std::size_t>(w))) {
                const std::size_t i = 3 * static_cast<std::size_t>(f);
                if (triangles_[i] == v || triangles_[i + 1] == v || triangles_[i + 2] == v) continue;
                if (!without_v && norm2(p - current[static_cast<std::size_t>(w)]) <= limit2) return;
                without_v = true;
                if (point_triangle_distance2(p, current[triangles_[i]], current[triangles_[i + 1]], current[triangles_[i + 2]]) <= limit2)
                    return;
            }
            Fan::Watch entry{p, limit2, static_cast<std::int32_t>(fan.watch_faces.size()), 0};
            bool now = false;  // covered by v's faces now
            for (std::size_t j = 0; j < faces.size(); ++j) {
                const auto& [a, b] = fan.corners[j];
                const std::size_t i = 3 * static_cast<std::size_t>(faces[j]);
                if (w != v && triangles_[i] != w && triangles_[i + 1] != w && triangles_[i + 2] != w) continue;
                fan.watch_faces.push_back(static_cast<std::int32_t>(j));
                now = now || point_triangle_distance2(p, here, a, b) <= limit2;
            }
            if (!now) {  // not covered now: left to other faces
                fan.watch_faces.resize(static_cast<std::size_t>(entry.begin));
                return;
            }
            entry.end = static_cast<std::int32_t>(fan.watch_faces.size());
            fan.watches.push_back(entry);
        };
        watch(v);
        for (std::int32_t w : ids) watch(w);
    }

    /// True when the prepared vertex may move to x: the watched input vertices
    /// stay covered, and x and the edge midpoints and centroids of its surface
    /// triangles lie near the input faces around original vertex k.
    bool admissible(std::int32_t k, const Fan& fan, const Vec3& x) const {
        // The watches first: they reject as often as the rest together, and cost least.
        for (const Fan::Watch& w : fan.watches) {
            bool covered = false;
            for (std::int32_t j = w.begin; j < w.end && !covered; ++j) {
                const auto& [a, b] = fan.corners[static_cast<std::size_t>(fan.watch_faces[static_cast<std::size_t>(j)])];
                covered = point_triangle_distance2(w.input, x, a, b) <= w.limit2;
            }
            if (!covered) return false;
        }
        std::size_t hint = 0;  // the face that took the last point is tried first for the next
        if (!near(k, x, hint)) return false;
        // An edge midpoint usually lies by the input edge between the vertex and
        // that neighbour (when k is the vertex itself, the edge is one of k's):
        // near that segment is near one of its faces.
        const bool own = k == fan.vertex;
        const double limit2 = limit2_[static_cast<std::size_t>(k)];
        const double limit = std::sqrt(limit2);
        for (std::size_t i = 0; i < fan.neighbors.size(); ++i) {
            const Vec3 mid = 0.5 * (x + fan.neighbors[i]);
            if (own) {
                // Or over one of the two input faces of that edge (a tangential move).
                if (segment_distance2(mid, points_[static_cast<std::size_t>(k)], points_[static_cast<std::size_t>(fan.neighbor_ids[i])]) <= limit2)
                    continue;
                const auto& [f0, f1] = fan.neighbor_faces[i];
                if (near_face(f0, mid, limit, limit2) || (f1 >= 0 && near_face(f1, mid, limit, limit2))) continue;
            }
            if (!near(k, mid, hint)) return false;
        }
        // A centroid usually lies over the input face it replaces (when k is the vertex itself).
        for (std::size_t j = 0; j < fan.corners.size(); ++j) {
            const Vec3 centroid = (1.0 / 3.0) * (x + fan.corners[j][0] + fan.corners[j][1]);
            if (own && near_face(fan.face_ids[j], centroid, limit, limit2)) continue;
            if (!near(k, centroid, hint)) return false;
        }
        return true;
    }

    /// The distance bound around original vertex k.
    double limit(std::int32_t k) const { return std::sqrt(limit2_[static_cast<std::size_t>(k)]); }

    /// True when x lies within the tolerance of the input faces of the two-ring
    /// of original vertex k. `hint`: the position in the two-ring of the face to
    /// try first; set to the face that took x.
    bool near(std::int32_t k, const Vec3& x, std::size_t& hint) const {
        const double limit2 = limit2_[static_cast<std::size_t>(k)], limit = std::sqrt(limit2);
        const auto ring = two_ring_.row(static_cast<std::size_t>(k));
        if (hint < ring.size() && near_face(ring[hint], x, limit, limit2)) return true;
        for (std::size_t i = 0; i < ring.size(); ++i)
            if (i != hint && near_face(ring[i], x, limit, limit2)) return hint = i, true;
        return false;
    }
    bool near(std::int32_t k, const Vec3& x) const {
        std::size_t hint = 0;
        return near(k, x, hint);
    }

private:
    // Per vertex: the faces of its two-ring, each once, its own faces first
    // (where an admissible point is found soonest).
    // Serial: in parallel, each thread's fresh buffers cost more page faults
    // than the work they share (measured on small meshes, one run per process).
    void build_two_rings() {
        const std::size_t n = points_.size();
        std::vector<std::int32_t> mark(triangles_.size() / 3, -1), ring;
        two_ring_.offsets.assign(n + 1, 0);
        two_ring_.items.clear();
        // About four times a vertex's own faces on a regular surface (6 of its
        // own, 24 in its two-ring): room for that and a little more, so that
        // the list does not grow by doubling (it still may, on odd meshes).
        two_ring_.items.reserve(5 * faces_.items.size() + 64);
        for (std::size_t v = 0; v < n; ++v) {
            const auto vi = static_cast<std::int32_t>(v);
            // The faces of v, then those of each neighbour (each neighbour once).
            ring.clear();
            std::size_t bound = faces_.row(v).size();
            for (std::int32_t f : faces_.row(v))
                for (int j = 0; j < 3; ++j) {
                    const std::int32_t w = triangles_[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(j)];
                    if (w != vi && std::find(ring.begin(), ring.end(), w) == ring.end())
                        ring.push_back(w), bound += faces_.row(static_cast<std::size_t>(w)).size();
                }
            // Each face once (keep_if_new).
            const std::size_t first = two_ring_.items.size();
            two_ring_.items.resize(first + bound);
            std::int32_t* dst = two_ring_.items.data() + first;
            std::size_t kept = 0;
            for (std::int32_t f : faces_.row(v)) keep_if_new(f, vi, mark, dst, kept);
            for (std::int32_t w : ring)
                for (std::int32_t g : faces_.row(static_cast<std::size_t>(w))) keep_if_new(g, vi, mark, dst, kept);
            two_ring_.items.resize(first + kept);
            two_ring_.offsets[v + 1] = static_cast<std::int32_t>(first + kept);
        }
    }

    // Within `limit` of input face f. Most faces of a two-ring are ruled out by
    // their bounding sphere or their plane; a point over the face is as far as
    // its plane; only points beside it need the full point-triangle distance.
    bool near_face(std::int32_t f, const Vec3& x, double limit, double limit2) const {
        const FaceShape& s = shapes_[static_cast<std::size_t>(f)];
        const double reach = s.radius + limit;
        if (norm2(x - s.centre) > reach * reach) return false;
        if (s.flat) {
            if (std::abs(dot(x - s.centre, s.normal)) > limit) return false;
            if (dot(s.edge_normal[0], x) >= s.edge_offset[0] && dot(s.edge_normal[1], x) >= s.edge_offset[1] &&
                dot(s.edge_normal[2], x) >= s.edge_offset[2])
                return true;
        }
        const std::size_t i = 3 * static_cast<std::size_t>(f);
        return point_triangle_distance2(x, points_[triangles_[i]], points_[triangles_[i + 1]], points_[triangles_[i + 2]]) <= limit2;
    }

    static double segment_distance2(const Vec3& x, const Vec3& a, const Vec3& b) {
        const Vec3 ab = b - a, ax = x - a;
        const double len2 = norm2(ab);
        const double t = len2 > 0 ? std::clamp(dot(ax, ab) / len2, 0.0, 1.0) : 0.0;
        return norm2(ax - t * ab);
    }

    std::vector<Vec3> points_;  ///< input positions (a copy: the mesh moves)
    std::vector<std::int32_t> triangles_;
    double tolerance_;
    const Csr& faces_;  ///< per vertex: its faces (the shared surface topology's)
    Csr two_ring_;
    std::vector<double> limit2_;
    struct FaceShape {
        Vec3 centre{};                 ///< of a bounding sphere (the centroid) ...
        double radius = 0;             ///< ... and its radius
        bool flat = false;             ///< non-degenerate: the plane tests below apply
        Vec3 normal{};                 ///< unit normal
        std::array<Vec3, 3> edge_normal{};  ///< normal x edge, pointing into the face
        std::array<double, 3> edge_offset{};
    };
    std::vector<FaceShape> shapes_;  ///< per input face
};

}  // namespace dmo
