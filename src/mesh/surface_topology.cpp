#include "mesh/surface_topology.hpp"

#include <algorithm>

#include "mesh/keep_if_new.hpp"

namespace dmo {
namespace {

// Faces per vertex (without and with the degenerate ones) and one-rings.
void build_vertex_adjacency(const std::vector<std::int32_t>& triangles, std::size_t n, SurfaceTopology& t) {
    const std::size_t faces = triangles.size() / 3;
    t.vertex_faces.offsets.assign(n + 1, 0);
    for (std::size_t f = 0; f < faces; ++f)
        if (!t.degenerate[f])
            for (int i = 0; i < 3; ++i)
                ++t.vertex_faces.offsets[static_cast<std::size_t>(triangles[3 * f + static_cast<std::size_t>(i)]) + 1];
    for (std::size_t v = 0; v < n; ++v) t.vertex_faces.offsets[v + 1] += t.vertex_faces.offsets[v];
    t.vertex_faces.items.resize(static_cast<std::size_t>(t.vertex_faces.offsets[n]));
    {
        std::vector<std::int32_t> fill(t.vertex_faces.offsets.begin(), t.vertex_faces.offsets.end() - 1);
        for (std::size_t f = 0; f < faces; ++f)
            if (!t.degenerate[f])
                for (int i = 0; i < 3; ++i)
                    t.vertex_faces.items[static_cast<std::size_t>(
                        fill[static_cast<std::size_t>(triangles[3 * f + static_cast<std::size_t>(i)])]++)] =
                        static_cast<std::int32_t>(f);
    }
    // One-rings: the distinct corners of v's faces (keep_if_new), then sorted.
    t.vertex_neighbors.items.resize(2 * static_cast<std::size_t>(t.vertex_faces.offsets[n]) + 1);  // + 1: the last write may be past the last kept
    t.vertex_neighbors.offsets.assign(n + 1, 0);
    {
        std::vector<std::int32_t> seen(n, -1);
        std::size_t end = 0;
        for (std::size_t v = 0; v < n; ++v) {
            const auto vi = static_cast<std::int32_t>(v);
            std::int32_t* ring = t.vertex_neighbors.items.data() + end;
            std::size_t kept = 0;
            seen[v] = vi;
            for (std::int32_t f : t.vertex_faces.row(v))
                for (int i = 0; i < 3; ++i)
                    keep_if_new(triangles[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(i)], vi, seen, ring, kept);
            std::sort(ring, ring + kept);
            end += kept;
            t.vertex_neighbors.offsets[v + 1] = static_cast<std::int32_t>(end);
        }
        t.vertex_neighbors.items.resize(end);
    }

    // Degenerate faces too: they bound the guard's distance like any other.
    t.vertex_all_faces = vertex_incidence(triangles, 3, n);
}

// Edges in vertex-pair order with their faces.
void build_edges(const std::vector<std::int32_t>& triangles, std::size_t n, SurfaceTopology& t) {
    // Face edges bucketed by their smaller vertex (a counting sort), each
    // bucket sorted by (larger vertex, face, place in the face): the edges in
    // vertex-pair order with their faces ascending, in linear time but for
    // the small per-vertex sorts.
    const std::size_t faces = triangles.size() / 3;
    std::vector<std::int32_t> start(n + 1, 0);
    for (std::size_t f = 0; f < faces; ++f) {
        if (t.degenerate[f]) continue;
        const std::int32_t* tri = &triangles[3 * f];
        for (int i = 0; i < 3; ++i) ++start[static_cast<std::size_t>(std::min(tri[i], tri[(i + 1) % 3])) + 1];
    }
    for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
    std::vector<std::uint64_t> recs(static_cast<std::size_t>(start[n]));  // (larger vertex, face * 4 + place)
    {
        std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t f = 0; f < faces; ++f) {
            if (t.degenerate[f]) continue;
            const std::int32_t* tri = &triangles[3 * f];
            for (int i = 0; i < 3; ++i) {
                const std::int32_t a = tri[i], b = tri[(i + 1) % 3];
                const std::array<std::int32_t, 2> e = a < b ? std::array<std::int32_t, 2>{a, b} : std::array<std::int32_t, 2>{b, a};
                recs[static_cast<std::size_t>(fill[static_cast<std::size_t>(e[0])]++)] =
                    (static_cast<std::uint64_t>(static_cast<std::uint32_t>(e[1])) << 32) | (4 * static_cast<std::uint64_t>(f) + static_cast<std::uint64_t>(i));
            }
        }
    }
    t.edges.clear();
    t.edge_faces = Csr{};
    t.face_edges.assign(3 * faces, -1);
    t.edge_faces.items.reserve(recs.size());
    for (std::size_t a = 0; a < n; ++a) {
        const auto begin = recs.begin() + start[a], end = recs.begin() + start[a + 1];
        std::sort(begin, end);
        for (auto it = begin; it != end; ++it) {
            const auto b = static_cast<std::int32_t>(*it >> 32);
            if (it == begin || (*(it - 1) >> 32) != (*it >> 32)) {
                if (!t.edges.empty()) t.edge_faces.offsets.push_back(static_cast<std::int32_t>(t.edge_faces.items.size()));
                t.edges.push_back({static_cast<std::int32_t>(a), b});
            }
            const std::uint64_t slot = *it & 0xffffffffu;
            const auto face = static_cast<std::int32_t>(slot / 4);
            t.edge_faces.items.push_back(face);
            t.face_edges[3 * static_cast<std::size_t>(face) + slot % 4] = static_cast<std::int32_t>(t.edges.size() - 1);
        }
    }
    if (!t.edges.empty()) t.edge_faces.offsets.push_back(static_cast<std::int32_t>(t.edge_faces.items.size()));
}

}  // namespace

SurfaceTopology build_surface_topology(const std::vector<std::int32_t>& triangles, std::size_t vertex_count) {
    SurfaceTopology t;
    const std::size_t faces = triangles.size() / 3;
    t.degenerate.assign(faces, 0);
    for (std::size_t f = 0; f < faces; ++f) {
        const std::int32_t* tri = &triangles[3 * f];
        t.degenerate[f] = static_cast<std::uint8_t>(tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]);
        t.degenerate_faces += t.degenerate[f];
    }
    build_vertex_adjacency(triangles, vertex_count, t);
    build_edges(triangles, vertex_count, t);
    return t;
}

}  // namespace dmo
