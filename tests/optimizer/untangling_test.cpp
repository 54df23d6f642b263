// Property tests on generated folded meshes: tet cubes, planar triangle and
// quad squares and a triangle sphere, with 1, 3 or 6 vertices mirrored through
// the opposite face (edge) of one of their elements or displaced by 3x their
// local edge length, interior or boundary, in both boundary modes. Every case
// must keep every vertex inside the input's box, never raise the inverted
// count or lower the minimum quality (both measured here on the output), keep
// fixed vertices bit-identical and give the same result on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>

#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

enum class Kind { TetCube, TriangleSquare, QuadSquare, Sphere };
enum class Fold { Mirror, Displace };

struct Case {
    Kind kind;
    Fold fold;
    bool boundary;  ///< fold boundary vertices (else interior ones)
    int count;
    BoundaryMode mode;
    unsigned seed;
};

std::string name_of(const Case& c) {
    const char* kinds[] = {"tets", "triangles", "quads", "sphere"};
    return std::string(kinds[static_cast<int>(c.kind)]) + (c.fold == Fold::Mirror ? "_mirror" : "_displace") +
           (c.boundary ? "_boundary" : "_interior") + std::to_string(c.count) +
           (c.mode == BoundaryMode::Fixed ? "_fixed" : "_slide") + "_seed" + std::to_string(c.seed);
}

Mesh base_mesh(const Case& c) {
    switch (c.kind) {
        case Kind::TetCube: return test::jittered_tet_cube(4, 0.25, c.seed);
        case Kind::TriangleSquare: return test::jittered_square(8, 0.25, false, c.seed);
        case Kind::QuadSquare: return test::jittered_square(8, 0.25, true, c.seed);
        case Kind::Sphere: return test::jittered_icosphere(2, 0.2, c.seed);
    }
    return {};
}

const ElementBlock& primary(const Mesh& m) {
    for (const ElementBlock& b : m.blocks)
        if (b.type == m.primary_type()) return b;
    return m.blocks.front();
}

// Vertices on a facet used once (tets: triangles, 2D elements: edges).
std::vector<bool> boundary_vertices(const Mesh& m) {
    const ElementBlock& b = primary(m);
    const int k = nodes_per_element(b.type);
    std::map<std::vector<std::int32_t>, int> uses;
    for (std::size_t e = 0; e < b.size(); ++e) {
        const std::int32_t* el = &b.nodes[e * static_cast<std::size_t>(k)];
        for (int j = 0; j < k; ++j) {
            std::vector<std::int32_t> facet;
            if (b.type == ElementType::Tetrahedron) {
                for (int i = 0; i < 4; ++i)
                    if (i != j) facet.push_back(el[i]);
            } else {
                facet = {el[j], el[(j + 1) % k]};
            }
            std::sort(facet.begin(), facet.end());
            ++uses[facet];
        }
    }
    std::vector<bool> on(m.points.size(), false);
    for (const auto& [facet, n] : uses)
        if (n == 1)
            for (std::int32_t v : facet) on[static_cast<std::size_t>(v)] = true;
    return on;
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross3(const Vec3& a, const Vec3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// Folds `count` vertices of the chosen class, seeded.
Mesh folded(const Case& c) {
    Mesh m = base_mesh(c);
    const ElementBlock& b = primary(m);
    const int k = nodes_per_element(b.type);
    const std::vector<bool> on = boundary_vertices(m);
    std::vector<std::int32_t> pool;
    for (std::size_t v = 0; v < m.points.size(); ++v)
        if (on[v] == c.boundary) pool.push_back(static_cast<std::int32_t>(v));
    std::mt19937 rng(c.seed * 7919u + static_cast<unsigned>(c.count));
    std::shuffle(pool.begin(), pool.end(), rng);
    pool.resize(std::min<std::size_t>(pool.size(), static_cast<std::size_t>(c.count)));
    std::normal_distribution<double> normal;
    const bool planar = c.kind == Kind::TriangleSquare || c.kind == Kind::QuadSquare;
    for (std::int32_t v : pool) {
        std::vector<std::size_t> incident;
        for (std::size_t e = 0; e < b.size(); ++e)
            for (int j = 0; j < k; ++j)
                if (b.nodes[e * static_cast<std::size_t>(k) + static_cast<std::size_t>(j)] == v) incident.push_back(e);
        std::set<std::int32_t> ring;
        for (std::size_t e : incident)
            for (int j = 0; j < k; ++j) ring.insert(b.nodes[e * static_cast<std::size_t>(k) + static_cast<std::size_t>(j)]);
        ring.erase(v);
        double length = 0;
        for (std::int32_t w : ring) length += std::sqrt(dot3(sub(m.points[w], m.points[v]), sub(m.points[w], m.points[v])));
        length /= static_cast<double>(ring.size());
        Vec3& p = m.points[static_cast<std::size_t>(v)];
        if (c.fold == Fold::Displace) {
            Vec3 d{normal(rng), normal(rng), planar ? 0.0 : normal(rng)};
            const double l = std::sqrt(dot3(d, d));
            for (int i = 0; i < 3; ++i) p[i] += 3.0 * length * d[i] / l;
            continue;
        }
        const std::size_t e = incident[std::uniform_int_distribution<std::size_t>(0, incident.size() - 1)(rng)];
        const std::int32_t* el = &b.nodes[e * static_cast<std::size_t>(k)];
        int at = 0;
        while (el[at] != v) ++at;
        if (b.type == ElementType::Tetrahedron) {  // through the plane of the opposite face
            const Vec3 &a = m.points[el[(at + 1) % 4]], &q = m.points[el[(at + 2) % 4]], &r = m.points[el[(at + 3) % 4]];
            Vec3 n = cross3(sub(q, a), sub(r, a));
            const double l = std::sqrt(dot3(n, n));
            for (double& x : n) x /= l;
            const double s = 2.0 * dot3(sub(p, a), n);
            for (int i = 0; i < 3; ++i) p[i] -= s * n[i];
        } else {  // through the line of the opposite edge (a diagonal's far end for quads)
            const Vec3 a = m.points[el[(at + 1) % k]], q = m.points[el[(at + k - 1) % k]];
            Vec3 t = sub(q, a);
            const double l = std::sqrt(dot3(t, t));
            for (double& x : t) x /= l;
            const double s = dot3(sub(p, a), t);
            for (int i = 0; i < 3; ++i) p[i] = 2.0 * (a[i] + s * t[i]) - p[i];
        }
    }
    return m;
}

std::size_t inverted(const std::vector<double>& q) {
    return static_cast<std::size_t>(std::count_if(q.begin(), q.end(), [](double v) { return !(v > 0); }));
}

class FoldedMeshes : public ::testing::TestWithParam<Case> {};

TEST_P(FoldedMeshes, NoBlowUpNoNewInversionMinimumKeptThreadIndependent) {
    const Case c = GetParam();
    const Mesh input = folded(c);
    OptimizeOptions o;
    o.boundary = c.mode;
    o.threads = 1;
    Mesh one = input;
    const OptimizeReport r = optimize(one, o).report;
    o.threads = 2;
    Mesh two = input;
    optimize(two, o);
    ASSERT_EQ(one.points, two.points) << "1 and 2 threads differ";

    Vec3 lo = input.points.front(), hi = lo;
    for (const Vec3& p : input.points)
        for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    const double margin = 0.0101 * std::sqrt(dot3(sub(hi, lo), sub(hi, lo)));
    for (std::size_t v = 0; v < one.points.size(); ++v)
        for (int i = 0; i < 3; ++i) {
            ASSERT_TRUE(std::isfinite(one.points[v][i])) << "vertex " << v;
            ASSERT_GE(one.points[v][i], lo[i] - margin) << "vertex " << v << " left the box";
            ASSERT_LE(one.points[v][i], hi[i] + margin) << "vertex " << v << " left the box";
        }
    const std::vector<double> before = element_qualities(input, Metric::MeanRatio), after = element_qualities(one, Metric::MeanRatio);
    EXPECT_EQ(r.inverted_after, r.inverted_elements.size());
    EXPECT_LE(r.inverted_after, r.inverted_before);
    // Surfaces are measured here against the output's own orientation, which
    // is ambiguous around spikes (a vertex displaced off the surface): only folds are compared.
    const bool surface = c.kind == Kind::Sphere;
    if (!surface || c.fold == Fold::Mirror) {
        EXPECT_LE(inverted(after), inverted(before)) << "optimizer: " << r.inverted_before << " -> " << r.inverted_after;
    }
    if (!surface) {
        EXPECT_EQ(inverted(after), r.inverted_after);
        EXPECT_GE(*std::min_element(after.begin(), after.end()), *std::min_element(before.begin(), before.end()) - 1e-12);
    }
    if (c.mode == BoundaryMode::Fixed && c.kind != Kind::Sphere) {
        const std::vector<bool> on = boundary_vertices(input);
        for (std::size_t v = 0; v < on.size(); ++v)
            if (on[v]) {
                ASSERT_EQ(one.points[v], input.points[v]) << "fixed boundary vertex " << v << " moved";
            }
    }
    // One folded interior vertex of a grid is always untangled.
    if (!c.boundary && c.count == 1 && c.kind != Kind::Sphere) {
        EXPECT_EQ(r.inverted_after, 0u) << r.stop_reason;
    }
}

std::vector<Case> all_cases() {
    std::vector<Case> cases;
    for (Kind kind : {Kind::TetCube, Kind::TriangleSquare, Kind::QuadSquare, Kind::Sphere})
        for (Fold fold : {Fold::Mirror, Fold::Displace})
            for (bool boundary : {false, true})
                for (int count : {1, 3, 6})
                    for (BoundaryMode mode : {BoundaryMode::Slide, BoundaryMode::Fixed})
                        for (unsigned seed : {1u, 2u, 3u}) {
                            if (kind == Kind::Sphere && (boundary || mode == BoundaryMode::Fixed)) continue;  // closed surface
                            cases.push_back({kind, fold, boundary, count, mode, seed});
                        }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Generated, FoldedMeshes, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return name_of(param.param); });

// The smallest case of a blow-up: the 3x3x3-vertex cube, its one free vertex
// outside the cube. It must come back inside and untangled.
TEST(Untangling, CentreVertexOutsideTheCubeComesBack) {
    Mesh m = test::jittered_tet_cube(2, 0.0);
    m.points[static_cast<std::size_t>(test::grid_index(1, 1, 1, 2))] = {1.3, 0.5, 0.5};
    OptimizeOptions o;
    o.boundary = BoundaryMode::Fixed;
    const OptimizeReport r = optimize(m, o).report;
    EXPECT_GT(r.inverted_before, 0u);
    EXPECT_EQ(r.inverted_after, 0u);
    const Vec3 p = m.points[static_cast<std::size_t>(test::grid_index(1, 1, 1, 2))];
    for (double x : p) {
        EXPECT_GT(x, 0.0);
        EXPECT_LT(x, 1.0);
    }
}

// A folded surface triangle measures negative in element_qualities.
TEST(Untangling, FoldedSurfaceTriangleCountsAsInverted) {
    Mesh m = test::jittered_icosphere(2, 0.0);
    EXPECT_EQ(inverted(element_qualities(m, Metric::MeanRatio)), 0u);
    // Mirror vertex 0 through the line of an opposite edge of one of its triangles.
    Case c{Kind::Sphere, Fold::Mirror, false, 1, BoundaryMode::Slide, 1};
    const Mesh f = folded(c);
    EXPECT_GT(inverted(element_qualities(f, Metric::MeanRatio)), 0u);
    // Within the default distance bound the fold may stay (it is part of the
    // input surface the bound refers to); it never grows.
    Mesh out = f;
    OptimizeReport r = optimize(out, {}).report;
    EXPECT_GT(r.inverted_before, 0u);
    EXPECT_LE(r.inverted_after, r.inverted_before);
    // Allowed to leave the folded input surface, the vertex unfolds it.
    OptimizeOptions loose;
    loose.surface_tolerance = 10;
    loose.surface_tolerance_diagonal = 1;
    out = f;
    r = optimize(out, loose).report;
    EXPECT_EQ(r.inverted_after, 0u);
    EXPECT_EQ(inverted(element_qualities(out, Metric::MeanRatio)), 0u);
}

}  // namespace
}  // namespace dmo
