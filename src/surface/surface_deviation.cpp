#include "surface/surface_deviation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/vec.hpp"
#include "parallel/thread_count.hpp"

namespace dmo {
namespace {

constexpr std::int32_t kLeafSize = 4;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Nodes of the tree build() makes over `count` triangles.
std::size_t node_count(std::int32_t count, int depth) {
    if (count <= kLeafSize || depth >= 60) return 1;
    return 1 + node_count(count / 2, depth + 1) + node_count(count - count / 2, depth + 1);
}

bool degenerate_indices(const std::int32_t* t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double l2 = norm2(ab);
    if (!(l2 > 0)) return a;
    return a + std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) * ab;
}

// Axis-aligned box of a triangle's corners.
void triangle_box(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& lo, Vec3& hi) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min({a[k], b[k], c[k]}), hi[k] = std::max({a[k], b[k], c[k]});
}

double box_dist2(const Vec3& lo, const Vec3& hi, const Vec3& x) {
    double d = 0;
    for (int c = 0; c < 3; ++c) {
        const double e = std::max({lo[c] - x[c], 0.0, x[c] - hi[c]});
        d += e * e;
    }
    return d;
}

}  // namespace

// Ericson, Real-Time Collision Detection, 5.1.5: Voronoi regions of the
// vertices, edges and face; degenerate triangles take the nearest edge point.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double n2 = norm2(cross(ab, ac));
    if (!(n2 > 1e-30 * norm2(ab) * norm2(ac))) {
        const Vec3 candidates[3] = {closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)};
        const Vec3* best = &candidates[0];
        for (const Vec3& q : candidates)
            if (norm2(p - q) < norm2(p - *best)) best = &q;
        return *best;
    }
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Vec3 cp = p - c;
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + (vb * denom) * ab + (vc * denom) * ac;
}

// ---------------------------------------------------------------------------
// BVH

TriangleDistance::TriangleDistance(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles) {
    const std::size_t faces = triangles.size() / 3;
    slot_of_.assign(faces, -1);
    // The tree is built over the kept triangles' centroids first; their corners
    // are then stored once, in tree order (leaves contiguous in memory).
    std::vector<Vec3> centroids;
    centroids.reserve(faces);
    ids_.reserve(faces);
    for (std::size_t f = 0; f < faces; ++f) {
        const std::int32_t* t = &triangles[3 * f];
        if (degenerate_indices(t)) continue;
        centroids.push_back((1.0 / 3.0) * (points[static_cast<std::size_t>(t[0])] + points[static_cast<std::size_t>(t[1])] +
                                           points[static_cast<std::size_t>(t[2])]));
        ids_.push_back(static_cast<std::int32_t>(f));
    }
    if (ids_.empty()) return;
    std::vector<std::int32_t> order(ids_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
    const auto corner = [&](std::int32_t kept, int k) -> const Vec3& {
        return points[static_cast<std::size_t>(triangles[3 * static_cast<std::size_t>(ids_[static_cast<std::size_t>(kept)]) + static_cast<std::size_t>(k)])];
    };
    nodes_.reserve(node_count(static_cast<std::int32_t>(order.size()), 0));
    nodes_.emplace_back();
    build(order, centroids, corner, 0, 0, static_cast<std::int32_t>(order.size()), 0);
    std::vector<std::int32_t> ids;
    ids.reserve(order.size());
    tris_.reserve(order.size());
    for (std::int32_t kept : order) {
        tris_.push_back({corner(kept, 0), corner(kept, 1), corner(kept, 2)});
        slot_of_[static_cast<std::size_t>(ids_[static_cast<std::size_t>(kept)])] = static_cast<std::int32_t>(ids.size());
        ids.push_back(ids_[static_cast<std::size_t>(kept)]);
    }
    ids_ = std::move(ids);
}

// Median split of the centroids along their longest extent; boxes bottom-up.
template <class Corner>
void TriangleDistance::build(std::vector<std::int32_t>& order, const std::vector<Vec3>& centroids, const Corner& corner,
                             std::int32_t slot, std::int32_t begin, std::int32_t end, int depth) {
    Node n;
    n.begin = begin;
    n.end = end;
    if (end - begin <= kLeafSize || depth >= 60) {
        n.lo = n.hi = corner(order[static_cast<std::size_t>(begin)], 0);
        for (std::int32_t i = begin; i < end; ++i)
            for (int k = 0; k < 3; ++k) {
                const Vec3& p = corner(order[static_cast<std::size_t>(i)], k);
                for (int c = 0; c < 3; ++c) n.lo[c] = std::min(n.lo[c], p[c]), n.hi[c] = std::max(n.hi[c], p[c]);
            }
        nodes_[static_cast<std::size_t>(slot)] = n;
        return;
    }
    Vec3 clo = {kInf, kInf, kInf}, chi = {-kInf, -kInf, -kInf};
    for (std::int32_t i = begin; i < end; ++i) {
        const Vec3& m = centroids[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
        for (int c = 0; c < 3; ++c) clo[c] = std::min(clo[c], m[c]), chi[c] = std::max(chi[c], m[c]);
    }
    int axis = 0;
    for (int c = 1; c < 3; ++c)
        if (chi[c] - clo[c] > chi[axis] - clo[axis]) axis = c;
    const std::int32_t mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](std::int32_t a, std::int32_t b) {
        const double ca = centroids[static_cast<std::size_t>(a)][axis], cb = centroids[static_cast<std::size_t>(b)][axis];
        return ca < cb || (ca == cb && a < b);
    });
    n.left = static_cast<std::int32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    build(order, centroids, corner, n.left, begin, mid, depth + 1);
    build(order, centroids, corner, n.left + 1, mid, end, depth + 1);
    const Node &l = nodes_[static_cast<std::size_t>(n.left)], &r = nodes_[static_cast<std::size_t>(n.left + 1)];
    for (int c = 0; c < 3; ++c) n.lo[c] = std::min(l.lo[c], r.lo[c]), n.hi[c] = std::max(l.hi[c], r.hi[c]);
    nodes_[static_cast<std::size_t>(slot)] = n;
}

void TriangleDistance::consider(std::int32_t t, const Vec3& x, Hit& best) const {
    const auto& q = tris_[static_cast<std::size_t>(t)];
    Vec3 lo, hi;
    triangle_box(q[0], q[1], q[2], lo, hi);
    if (box_dist2(lo, hi, x) >= best.dist2) return;  // the distance to the triangle's box: a cheap lower bound
    const Vec3 p = closest_point_on_triangle(x, q[0], q[1], q[2]);
    const double d = norm2(x - p);
    if (d < best.dist2) best = {d, ids_[static_cast<std::size_t>(t)], p};
}

bool TriangleDistance::candidates(std::int32_t face, const Vec3& a, const Vec3& b, const Vec3& c,
                                  std::vector<std::int32_t>& out) const {
    out.clear();
    if (face < 0 || static_cast<std::size_t>(face) >= slot_of_.size() || slot_of_[static_cast<std::size_t>(face)] < 0) return false;
    const std::int32_t own = slot_of_[static_cast<std::size_t>(face)];
    const auto& q = tris_[static_cast<std::size_t>(own)];
    double reach2 = 0;
    for (const Vec3* corner : {&a, &b, &c}) reach2 = std::max(reach2, norm2(*corner - closest_point_on_triangle(*corner, q[0], q[1], q[2])));
    if (!std::isfinite(reach2)) return false;
    // A little above the largest corner distance: rounding must not drop a triangle at the limit.
    reach2 = reach2 * (1 + 1e-9) + 1e-300;
    Vec3 lo, hi;
    triangle_box(a, b, c, lo, hi);
    const auto gap2 = [&](const Vec3& l, const Vec3& h) {
        double d = 0;
        for (int k = 0; k < 3; ++k) {
            const double e = std::max({l[k] - hi[k], 0.0, lo[k] - h[k]});
            d += e * e;
        }
        return d;
    };
    out.push_back(own);
    std::int32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
        if (gap2(node.lo, node.hi) > reach2) continue;
        if (node.left >= 0) {
            stack[top++] = node.left;
            stack[top++] = node.left + 1;
            continue;
        }
        for (std::int32_t i = node.begin; i < node.end; ++i) {
            if (i == own) continue;
            const auto& t = tris_[static_cast<std::size_t>(i)];
            Vec3 tl, th;
            triangle_box(t[0], t[1], t[2], tl, th);
            if (gap2(tl, th) <= reach2) out.push_back(i);
        }
    }
    return true;
}

TriangleDistance::Hit TriangleDistance::closest_of(const Vec3& x, const std::vector<std::int32_t>& slots) const {
    Hit best;
    best.dist2 = kInf;
    for (std::int32_t t : slots) consider(t, x, best);
    return best;
}

TriangleDistance::Hit TriangleDistance::closest(const Vec3& x, std::int32_t hint) const {
    Hit best;
    best.dist2 = kInf;
    if (nodes_.empty()) return best;
    if (hint >= 0 && static_cast<std::size_t>(hint) < slot_of_.size() && slot_of_[static_cast<std::size_t>(hint)] >= 0)
        consider(slot_of_[static_cast<std::size_t>(hint)], x, best);
    // Depth-first, nearer child first; entries carry their box distance.
    std::pair<std::int32_t, double> stack[128];
    int top = 0;
    stack[top++] = {0, box_dist2(nodes_[0].lo, nodes_[0].hi, x)};
    while (top > 0) {
        const auto [index, box] = stack[--top];
        if (box >= best.dist2) continue;
        const Node& node = nodes_[static_cast<std::size_t>(index)];
        if (node.left < 0) {
            for (std::int32_t i = node.begin; i < node.end; ++i) consider(i, x, best);
            continue;
        }
        const Node &l = nodes_[static_cast<std::size_t>(node.left)], &r = nodes_[static_cast<std::size_t>(node.left + 1)];
        const double dl = box_dist2(l.lo, l.hi, x), dr = box_dist2(r.lo, r.hi, x);
        const bool left_first = dl <= dr;
        const std::pair<std::int32_t, double> near{left_first ? node.left : node.left + 1, left_first ? dl : dr},
            far{left_first ? node.left + 1 : node.left, left_first ? dr : dl};
        if (far.second < best.dist2) stack[top++] = far;
        if (near.second < best.dist2) stack[top++] = near;
    }
    return best;
}

// ---------------------------------------------------------------------------
// Sampled distances

namespace {

struct OneSided {
    double max = 0, weighted_sum = 0, weighted_sq = 0, weight = 0;
    std::size_t samples = 0;
};

// Where a surface is sampled: each non-degenerate triangle subdivided into
// r^2 sub-triangles (r from its area, for about options.samples_per_triangle
// samples per triangle on average), sampled at their centroids, and every
// vertex of a triangle.
struct SamplePlan {
    std::vector<double> area;               ///< per triangle
    std::vector<std::int32_t> subdivision;  ///< r per triangle; 0: degenerate, not sampled
    std::vector<std::size_t> first;         ///< per triangle: its first sample (prefix sums of r^2)
    std::vector<std::uint8_t> used;         ///< per vertex: a corner of a sampled triangle
    std::size_t kept = 0;                   ///< sampled triangles
};

SamplePlan plan_samples(const std::vector<Vec3>& pa, const std::vector<std::int32_t>& tria, const DeviationOptions& options) {
    SamplePlan plan;
    const std::size_t faces = tria.size() / 3;
    plan.area.assign(faces, 0.0);
    plan.used.assign(pa.size(), 0);
    double total = 0;
    for (std::size_t f = 0; f < faces; ++f) {
        const std::int32_t* t = &tria[3 * f];
        if (degenerate_indices(t)) continue;
        const Vec3 &a = pa[static_cast<std::size_t>(t[0])], &b = pa[static_cast<std::size_t>(t[1])],
                   &c = pa[static_cast<std::size_t>(t[2])];
        plan.area[f] = 0.5 * norm(cross(b - a, c - a));
        total += plan.area[f];
        ++plan.kept;
        for (int i = 0; i < 3; ++i) plan.used[static_cast<std::size_t>(t[i])] = 1;
    }
    plan.subdivision.assign(faces, 0);
    plan.first.assign(faces + 1, 0);
    const double density = total > 0 ? options.samples_per_triangle * static_cast<double>(plan.kept) / total : 0.0;
    for (std::size_t f = 0; f < faces; ++f) {
        if (!degenerate_indices(&tria[3 * f]))
            plan.subdivision[f] = static_cast<std::int32_t>(std::clamp(std::lround(std::sqrt(density * plan.area[f])), 1L, 64L));
        plan.first[f + 1] = plan.first[f] + static_cast<std::size_t>(plan.subdivision[f]) * static_cast<std::size_t>(plan.subdivision[f]);
    }
    return plan;
}

// The distances of the plan's samples (dist) and vertices (vertex_dist) to the target.
// `twin`: the target's triangle f is the same face as tria's f (one surface
// before and after vertex moves), so each face's samples search only the
// target triangles that can be nearest to it (TriangleDistance::candidates).
void measure_samples(const std::vector<Vec3>& pa, const std::vector<std::int32_t>& tria, const TriangleDistance& target,
                     const SamplePlan& plan, int threads, bool twin, std::vector<double>& dist, std::vector<double>& vertex_dist) {
    const std::size_t faces = tria.size() / 3;
    // With twin faces a vertex is measured with the candidates of its first face.
    std::vector<std::int32_t> owner;
    if (twin) {
        owner.assign(pa.size(), -1);
        for (std::size_t f = faces; f-- > 0;)
            if (plan.subdivision[f] > 0)
                for (int i = 0; i < 3; ++i) owner[static_cast<std::size_t>(tria[3 * f + static_cast<std::size_t>(i)])] = static_cast<std::int32_t>(f);
    }
    const auto nf = static_cast<std::int64_t>(faces);
#pragma omp parallel num_threads(threads)
    {
        // The hint (last triangle hit by this thread) only seeds the search bound: the
        // distance found is the exact minimum whatever the hint, so results do not
        // depend on scheduling.
        std::int32_t hint = -1;
        std::vector<std::int32_t> near;
#pragma omp for schedule(dynamic, 256)
        for (std::int64_t fi = 0; fi < nf; ++fi) {
            const auto f = static_cast<std::size_t>(fi);
            const std::int32_t r = plan.subdivision[f];
            if (r == 0) continue;
            const std::int32_t* t = &tria[3 * f];
            const Vec3 &a = pa[static_cast<std::size_t>(t[0])], &b = pa[static_cast<std::size_t>(t[1])],
                       &c = pa[static_cast<std::size_t>(t[2])];
            const bool local = twin && target.candidates(static_cast<std::int32_t>(f), a, b, c, near);
            const auto measure = [&](const Vec3& x) {
                const TriangleDistance::Hit hit = local ? target.closest_of(x, near) : target.closest(x, hint);
                hint = hit.triangle;
                return std::sqrt(hit.dist2);
            };
            const Vec3 e1 = b - a, e2 = c - a;
            std::size_t s = plan.first[f];
            // Centroids of the r^2 sub-triangles: (i + 1/3, j + 1/3) / r and (i + 2/3, j + 2/3) / r.
            for (std::int32_t i = 0; i < r; ++i)
                for (std::int32_t j = 0; i + j < r; ++j)
                    for (int up = 0; up < 2; ++up) {
                        if (up == 1 && i + j > r - 2) continue;
                        const double off = up == 0 ? 1.0 / 3.0 : 2.0 / 3.0;
                        dist[s++] = measure(a + ((i + off) / r) * e1 + ((j + off) / r) * e2);
                    }
            if (twin)
                for (int k = 0; k < 3; ++k)
                    if (owner[static_cast<std::size_t>(t[k])] == static_cast<std::int32_t>(f))
                        vertex_dist[static_cast<std::size_t>(t[k])] = measure(pa[static_cast<std::size_t>(t[k])]);
        }
        if (!twin) {
#pragma omp for schedule(dynamic, 256)
            for (std::int64_t vi = 0; vi < static_cast<std::int64_t>(pa.size()); ++vi) {
                if (!plan.used[static_cast<std::size_t>(vi)]) continue;
                const TriangleDistance::Hit hit = target.closest(pa[static_cast<std::size_t>(vi)], hint);
                hint = hit.triangle;
                vertex_dist[static_cast<std::size_t>(vi)] = std::sqrt(hit.dist2);
            }
        }
    }
}

OneSided one_sided(const std::vector<Vec3>& pa, const std::vector<std::int32_t>& tria, const TriangleDistance& target,
                   const DeviationOptions& options, bool twin) {
    OneSided out;
    const SamplePlan plan = plan_samples(pa, tria, options);
    if (plan.kept == 0) return out;
    const std::size_t faces = tria.size() / 3;
    std::vector<double> dist(plan.first[faces], 0.0), vertex_dist(pa.size(), 0.0);
    measure_samples(pa, tria, target, plan, resolve_threads(options.threads), twin, dist, vertex_dist);
    // Serial, ordered reduction: independent of the thread count.
    for (std::size_t f = 0; f < faces; ++f) {
        const std::size_t count = plan.first[f + 1] - plan.first[f];
        if (count == 0) continue;
        const double w = plan.area[f] / static_cast<double>(count);
        for (std::size_t s = plan.first[f]; s < plan.first[f + 1]; ++s) {
            out.max = std::max(out.max, dist[s]);
            out.weighted_sum += w * dist[s];
            out.weighted_sq += w * dist[s] * dist[s];
        }
        out.weight += plan.area[f];
        out.samples += count;
    }
    for (std::size_t v = 0; v < pa.size(); ++v)
        if (plan.used[v]) out.max = std::max(out.max, vertex_dist[v]), ++out.samples;
    return out;
}

}  // namespace

SurfaceDeviation two_sided_distance(const std::vector<Vec3>& pa, const std::vector<std::int32_t>& tria,
                                    const std::vector<Vec3>& pb, const std::vector<std::int32_t>& trib,
                                    const DeviationOptions& options) {
    const TriangleDistance to_b(pb, trib), to_a(pa, tria);
    SurfaceDeviation d;
    if (to_a.empty() && to_b.empty()) return d;
    if (to_a.empty() || to_b.empty()) {
        d.max_distance = d.mean_distance = d.max_a_to_b = d.max_b_to_a = d.mean_a_to_b = d.mean_b_to_a = d.rms_distance = kInf;
        return d;
    }
    // The same triangles on both sides (one surface before and after moves): each face searches near its twin.
    const bool twin = &tria == &trib || tria == trib;
    const OneSided ab = one_sided(pa, tria, to_b, options, twin), ba = one_sided(pb, trib, to_a, options, twin);
    d.max_a_to_b = ab.max;
    d.max_b_to_a = ba.max;
    d.max_distance = std::max(ab.max, ba.max);
    d.mean_a_to_b = ab.weight > 0 ? ab.weighted_sum / ab.weight : 0.0;
    d.mean_b_to_a = ba.weight > 0 ? ba.weighted_sum / ba.weight : 0.0;
    const double weight = ab.weight + ba.weight;
    d.mean_distance = weight > 0 ? (ab.weighted_sum + ba.weighted_sum) / weight : 0.0;
    d.rms_distance = weight > 0 ? std::sqrt((ab.weighted_sq + ba.weighted_sq) / weight) : 0.0;
    d.samples = ab.samples + ba.samples;
    return d;
}

double enclosed_volume(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles) {
    if (points.empty()) return 0.0;
    Vec3 centre{0, 0, 0};
    for (const Vec3& p : points) centre = centre + p;
    centre = (1.0 / static_cast<double>(points.size())) * centre;
    double six_v = 0;
    for (std::size_t f = 0; f + 2 < triangles.size(); f += 3) {
        const std::int32_t* t = &triangles[f];
        if (degenerate_indices(t)) continue;
        six_v += det3(points[static_cast<std::size_t>(t[0])] - centre, points[static_cast<std::size_t>(t[1])] - centre,
                      points[static_cast<std::size_t>(t[2])] - centre);
    }
    return six_v / 6.0;
}

double surface_area(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles) {
    double area = 0;
    for (std::size_t f = 0; f + 2 < triangles.size(); f += 3) {
        const Vec3 &a = points[static_cast<std::size_t>(triangles[f])], &b = points[static_cast<std::size_t>(triangles[f + 1])],
                   &c = points[static_cast<std::size_t>(triangles[f + 2])];
        area += 0.5 * norm(cross(b - a, c - a));
    }
    return area;
}

}  // namespace dmo
