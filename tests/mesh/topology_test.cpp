// build_topology against brute force: neighbours, boundary facets (the set,
// their outward orientation and their order: that of one global sort of the
// sorted vertex triples) and non-manifold facets, for tets and triangles.
#include "mesh/topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "support/test_meshes.hpp"

namespace dmo {
namespace {

// Facets of element e as in the topology's convention (outward for a positive tet).
std::vector<std::vector<std::int32_t>> facets_of(ElementType type, const std::int32_t* e) {
    if (type == ElementType::Tetrahedron)
        return {{e[1], e[2], e[3]}, {e[0], e[3], e[2]}, {e[0], e[1], e[3]}, {e[0], e[2], e[1]}};
    return {{e[0], e[1]}, {e[1], e[2]}, {e[2], e[0]}};
}

struct Expected {
    std::vector<std::vector<std::int32_t>> boundary;  ///< oriented, in sorted-key order
    std::size_t non_manifold_facets = 0;
    std::set<std::int32_t> non_manifold_vertices;
    std::vector<std::set<std::int32_t>> neighbors;
};

Expected brute_force(ElementType type, const std::vector<std::int32_t>& elements, std::size_t vertex_count) {
    const int nodes = type == ElementType::Tetrahedron ? 4 : 3;
    Expected x;
    x.neighbors.resize(vertex_count);
    std::map<std::vector<std::int32_t>, std::vector<std::vector<std::int32_t>>> by_key;  // sorted facet -> oriented uses
    for (std::size_t e = 0; e * static_cast<std::size_t>(nodes) < elements.size(); ++e) {
        const std::int32_t* el = &elements[e * static_cast<std::size_t>(nodes)];
        for (int i = 0; i < nodes; ++i)
            for (int j = 0; j < nodes; ++j)
                if (i != j) x.neighbors[static_cast<std::size_t>(el[i])].insert(el[j]);
        for (const auto& f : facets_of(type, el)) {
            std::vector<std::int32_t> key = f;
            std::sort(key.begin(), key.end());
            by_key[key].push_back(f);
        }
    }
    for (const auto& [key, uses] : by_key) {
        if (uses.size() == 1) x.boundary.push_back(uses.front());
        if (uses.size() > 2) {
            ++x.non_manifold_facets;
            x.non_manifold_vertices.insert(key.begin(), key.end());
        }
    }
    return x;
}

void expect_matches(ElementType type, const std::vector<std::int32_t>& elements, std::size_t vertex_count) {
    const Topology t = build_topology(type, elements, vertex_count);
    const Expected x = brute_force(type, elements, vertex_count);
    const std::size_t k = type == ElementType::Tetrahedron ? 3 : 2;
    ASSERT_EQ(t.boundary_facets.size(), x.boundary.size() * k);
    for (std::size_t f = 0; f < x.boundary.size(); ++f)
        for (std::size_t i = 0; i < k; ++i) EXPECT_EQ(t.boundary_facets[f * k + i], x.boundary[f][i]) << "boundary facet " << f;
    EXPECT_EQ(t.non_manifold_facets, x.non_manifold_facets);
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const auto row = t.vertex_neighbors.row(v);
        EXPECT_EQ(std::vector<std::int32_t>(row.begin(), row.end()),
                  std::vector<std::int32_t>(x.neighbors[v].begin(), x.neighbors[v].end())) << "vertex " << v;
        EXPECT_EQ(t.non_manifold[v] != 0, x.non_manifold_vertices.count(static_cast<std::int32_t>(v)) > 0) << "vertex " << v;
    }
}

TEST(Topology, TetCubeMatchesBruteForce) {
    const Mesh m = test::jittered_tet_cube(9, 0.3);  // 1000 vertices, 4374 tets: one chunk
    expect_matches(ElementType::Tetrahedron, m.elements_of(ElementType::Tetrahedron), m.points.size());
    const Mesh big = test::jittered_tet_cube(12, 0.3);  // 2197 vertices: vertex chunks in parallel
    expect_matches(ElementType::Tetrahedron, big.elements_of(ElementType::Tetrahedron), big.points.size());
}

TEST(Topology, ShuffledTetsMatchBruteForce) {
    // Elements in random order: the boundary order must still be the sorted-key order.
    const Mesh m = test::jittered_tet_cube(11, 0.3);
    std::vector<std::int32_t> tets = m.elements_of(ElementType::Tetrahedron);
    std::vector<std::size_t> order(tets.size() / 4);
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(4));
    std::vector<std::int32_t> shuffled;
    for (std::size_t e : order) shuffled.insert(shuffled.end(), tets.begin() + static_cast<std::ptrdiff_t>(4 * e), tets.begin() + static_cast<std::ptrdiff_t>(4 * e + 4));
    expect_matches(ElementType::Tetrahedron, shuffled, m.points.size());
}

TEST(Topology, FacetInThreeTetsIsNonManifold) {
    // Tets (0 1 2 a) for a = 3, 4, 5 share facet (0 1 2); each also has three boundary facets.
    const std::vector<std::int32_t> tets = {0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5};
    expect_matches(ElementType::Tetrahedron, tets, 6);
    const Topology t = build_topology(ElementType::Tetrahedron, tets, 6);
    EXPECT_EQ(t.non_manifold_facets, 1u);
    EXPECT_EQ(t.boundary_facets.size(), 9u * 3u);
    // And with many tets around (the vertices of the shared facet also have ordinary facets).
    const Mesh m = test::jittered_tet_cube(4, 0.2);
    std::vector<std::int32_t> more = m.elements_of(ElementType::Tetrahedron);
    const std::array<std::int32_t, 4> first = {more[0], more[1], more[2], more[3]};
    const auto extra = static_cast<std::int32_t>(m.points.size());
    more.insert(more.end(), {first[0], first[1], first[2], extra});      // a third tet on one of the first tet's facets ...
    more.insert(more.end(), {first[1], first[0], first[2], extra + 1});  // ... and a fourth, mirrored
    expect_matches(ElementType::Tetrahedron, more, m.points.size() + 2);
}

TEST(Topology, TrianglesMatchBruteForceWithANonManifoldEdge) {
    const Mesh sq = test::jittered_square(20, 0.3, false);
    std::vector<std::int32_t> tris = sq.elements_of(ElementType::Triangle);
    expect_matches(ElementType::Triangle, tris, sq.points.size());
    // A fin on the first triangle's first edge: that edge is in three triangles.
    const auto extra = static_cast<std::int32_t>(sq.points.size());
    tris.insert(tris.end(), {tris[1], tris[0], extra});
    tris.insert(tris.end(), {tris[0], tris[1], extra + 1});
    expect_matches(ElementType::Triangle, tris, sq.points.size() + 2);
}

}  // namespace
}  // namespace dmo
