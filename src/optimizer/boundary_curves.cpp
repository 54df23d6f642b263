#include "optimizer/boundary_curves.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/vec.hpp"

namespace dmo {

Vec3 PolylineCurve::at(double s) const {
    const double total = length();
    if (closed && total > 0) {
        s = std::fmod(s, total);
        if (s < 0) s += total;
    } else {
        s = std::clamp(s, 0.0, total);
    }
    // Segment k holds arc[k] <= s <= arc[k+1].
    auto it = std::upper_bound(arc.begin(), arc.end(), s);
    std::size_t k = it == arc.begin() ? 0 : static_cast<std::size_t>(it - arc.begin()) - 1;
    k = std::min(k, points.size() - 2);
    const double len = arc[k + 1] - arc[k];
    if (!(len > 0)) return points[k];
    const double t = (s - arc[k]) / len;
    if (t <= 0) return points[k];
    if (t >= 1) return points[k + 1];
    // Componentwise lerp: a coordinate shared by both ends is reproduced exactly.
    Vec3 p;
    for (int i = 0; i < 3; ++i)
        p[i] = points[k][i] == points[k + 1][i] ? points[k][i] : points[k][i] + t * (points[k + 1][i] - points[k][i]);
    return p;
}

namespace {

// Boundary graph adjacency: each boundary vertex has its boundary-edge neighbours.
std::vector<std::vector<std::int32_t>> boundary_adjacency(std::size_t n, const std::vector<std::int32_t>& edges) {
    std::vector<std::vector<std::int32_t>> adj(n);
    for (std::size_t i = 0; i + 1 < edges.size(); i += 2) {
        adj[edges[i]].push_back(edges[i + 1]);
        adj[edges[i + 1]].push_back(edges[i]);
    }
    return adj;
}

}  // namespace

BoundaryCurves build_boundary_curves(const std::vector<Vec3>& points, const std::vector<std::int32_t>& edges,
                                     const std::vector<std::uint8_t>& slides) {
    BoundaryCurves out;
    out.position.assign(points.size(), {});
    const auto adj = boundary_adjacency(points.size(), edges);
    std::vector<std::uint8_t> done(points.size(), 0);
    for (std::size_t seed = 0; seed < points.size(); ++seed) {
        if (!slides[seed] || done[seed] || adj[seed].size() != 2) continue;
        // Walk backwards to a chain end (a non-sliding vertex) or around the loop.
        std::int32_t start = static_cast<std::int32_t>(seed), prev = adj[seed][1];
        bool closed = false;
        while (slides[start]) {
            const std::int32_t next = adj[start][0] == prev ? adj[start][1] : adj[start][0];
            prev = start;
            start = next;
            if (start == static_cast<std::int32_t>(seed)) {
                closed = true;
                break;
            }
        }
        // Walk forwards from the chain end `start` back towards `prev`, recording the chain.
        PolylineCurve curve;
        curve.closed = closed;
        std::vector<std::int32_t> chain{start};
        std::int32_t from = start, cur = prev;
        while (true) {
            chain.push_back(cur);
            if (cur == start || !slides[cur] || adj[cur].size() != 2) break;
            const std::int32_t next = adj[cur][0] == from ? adj[cur][1] : adj[cur][0];
            from = cur;
            cur = next;
        }
        curve.points.reserve(chain.size());
        curve.arc.reserve(chain.size());
        for (std::size_t i = 0; i < chain.size(); ++i) {
            curve.points.push_back(points[chain[i]]);
            curve.arc.push_back(i == 0 ? 0.0 : curve.arc.back() + norm(points[chain[i]] - points[chain[i - 1]]));
        }
        const auto id = static_cast<std::int32_t>(out.curves.size());
        const std::size_t last = closed ? chain.size() - 1 : chain.size();
        for (std::size_t i = 0; i < last; ++i)
            if (slides[chain[i]]) {
                out.position[chain[i]] = {id, curve.arc[i]};
                done[chain[i]] = 1;
            }
        out.curves.push_back(std::move(curve));
    }
    return out;
}

}  // namespace dmo
