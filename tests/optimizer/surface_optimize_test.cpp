// DMO on estimated surfaces: surface meshes and sliding tet boundaries keep
// corners bit-identical, feature vertices on the input feature lines, smooth
// vertices on their surface, volume, and never fold or invert.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "dmo/geometry_change.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "geometry/point_triangle.hpp"
#include "mesh/mesh_utils.hpp"
#include "support/test_meshes.hpp"
#include "surface/surface_deviation.hpp"
#include "surface/surface_meshes.hpp"

namespace dmo {
namespace {

double min_of(const std::vector<double>& q) { return *std::min_element(q.begin(), q.end()); }

bool is_corner(const Vec3& p) {
    for (double c : p)
        if (c != 0 && c != 1) return false;
    return true;
}
int on_faces(const Vec3& p) {  // how many cube faces the point lies on (exactly)
    int n = 0;
    for (double c : p) n += (c == 0 || c == 1);
    return n;
}

// Vertex v of the unit cube moved from p to q: a corner stays bit-identical,
// and q stays exactly on every cube face p was on (faces move in their plane,
// edges along their straight polyline).
void expect_kept_on_cube(const Vec3& p, const Vec3& q, std::size_t v) {
    if (is_corner(p)) {
        EXPECT_EQ(q, p) << "corner " << v;
    }
    for (int i = 0; i < 3; ++i)
        if (p[i] == 0 || p[i] == 1) {
            EXPECT_EQ(q[i], p[i]) << "vertex " << v;
        }
}

// A unit-cube surface mesh with vertices jittered within their faces/edges.
Mesh jittered_cube_surface(int n) {
    const auto s = test::cube_surface(n);
    Mesh m;
    m.points = s.points;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.3 / n, 0.3 / n);
    for (Vec3& p : m.points) {
        if (is_corner(p)) continue;
        for (double& c : p)
            if (c != 0 && c != 1) c += u(rng);  // only along the free directions: stays on its face or edge
    }
    ElementBlock b;
    b.type = ElementType::Triangle;
    b.nodes = s.triangles;
    m.blocks.push_back(b);
    return m;
}

TEST(SurfaceOptimize, CubeSurfaceKeepsCornersEdgesAndFaces) {
    Mesh m = jittered_cube_surface(8);
    const Mesh input = m;
    const OptimizeReport r = optimize(m, OptimizeOptions{}).report;
    EXPECT_EQ(r.vertices.corners, 8u);
    EXPECT_GT(r.vertices.feature, 50u);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.points.size(); ++v) {
        const Vec3 &p = input.points[v], &q = m.points[v];
        expect_kept_on_cube(p, q, v);  // edge vertices stay on both planes
        EXPECT_GE(on_faces(p), 1);
        moved += norm(q - p) > 1e-9;
    }
    EXPECT_GT(moved, m.points.size() / 2);
    EXPECT_GT(min_of(element_qualities(m, Metric::MeanRatio)), min_of(element_qualities(input, Metric::MeanRatio)));
    EXPECT_EQ(r.inverted_after, 0u);
    const GeometryChange g = compare_geometry(input, m);
    ASSERT_TRUE(g.relative_volume.has_value());
    EXPECT_NEAR(*g.relative_volume, 1.0, 1e-9);
}

TEST(SurfaceOptimize, SphereSurfaceStaysCloseToTheSphere) {
    Mesh m = test::jittered_icosphere(3, 0.3);
    const Mesh input = m;
    const OptimizeReport r = optimize(m, OptimizeOptions{}).report;
    EXPECT_EQ(r.vertices.surface, m.points.size());
    double worst = 0;
    for (const Vec3& p : m.points) worst = std::max(worst, std::abs(norm(p) - 1.0));
    EXPECT_LT(worst, 2e-3);  // the estimate of a sphere from an ~0.14-edge mesh
    EXPECT_GT(min_of(element_qualities(m, Metric::MeanRatio)), min_of(element_qualities(input, Metric::MeanRatio)) + 0.1);
    const GeometryChange g = compare_geometry(input, m);
    EXPECT_LT(g.hausdorff_relative(), 2e-3);
    EXPECT_NEAR(*g.relative_volume, 1.0, 5e-3);
}

TEST(SurfaceOptimize, EveryInputVertexStaysWithinTheGuardOfTheOutput) {
    // The surface guard bounds both directions of the distance: output points
    // near the input (checked at candidates, edge midpoints, centroids) and, by
    // induction over moves, every input vertex near the output surface.
    Mesh m = test::jittered_icosphere(3, 0.3);
    const Mesh input = m;
    const OptimizeOptions o;
    optimize(m, o);
    const double limit = o.surface_tolerance_diagonal * bounding_diagonal(input.points);
    const std::vector<std::int32_t> tris = m.elements_of(ElementType::Triangle);
    double worst = 0;
    for (const Vec3& p : input.points) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t f = 0; f + 3 <= tris.size(); f += 3)
            best = std::min(best, point_triangle_distance2(p, m.points[tris[f]], m.points[tris[f + 1]], m.points[tris[f + 2]]));
        worst = std::max(worst, std::sqrt(best));
    }
    EXPECT_GT(worst, 0.0);
    EXPECT_LE(worst, limit * (1 + 1e-9));
}

// The promise is about the whole surfaces, not the guard's sample points:
// densely sampled (256 points per triangle), both ways, within the tolerance.
TEST(SurfaceOptimize, DenseTwoSidedDistanceStaysWithinTheTolerance) {
    for (unsigned seed : {1u, 2u, 3u}) {
        Mesh m = test::jittered_icosphere(3, 0.4, seed);
        const Mesh input = m;
        const OptimizeOptions o;
        optimize(m, o);
        const std::vector<std::int32_t> tris = m.elements_of(ElementType::Triangle);
        DeviationOptions dense;
        dense.samples_per_triangle = 256;
        const SurfaceDeviation d = two_sided_distance(input.points, tris, m.points, tris, dense);
        const double limit = o.surface_tolerance_diagonal * bounding_diagonal(input.points);
        EXPECT_GT(d.max_distance, 0.0) << seed;
        EXPECT_LE(d.max_distance, limit) << seed;
    }
}

TEST(SurfaceOptimize, SlidingTetBoundaryBeatsFixedAndKeepsTheCube) {
    Mesh base = test::jittered_tet_cube(6, 0.3);
    // Jitter boundary vertices within their faces too, so sliding has work to do.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-0.04, 0.04);
    for (Vec3& p : base.points)
        if (!is_corner(p) && on_faces(p) > 0)
            for (double& c : p)
                if (c != 0 && c != 1) c += u(rng);
    Mesh fixed = base, slide = base, offset = base;
    OptimizeOptions o;
    o.boundary = BoundaryMode::Fixed;
    optimize(fixed, o);
    o.boundary = BoundaryMode::Slide;
    o.boundary_offset = false;  // flat faces stay exactly flat
    const OptimizeReport r = optimize(slide, o).report;
    // With the normal offset, face vertices may leave their plane, by at most the tolerance.
    o.boundary_offset = true;
    optimize(offset, o);
    const double limit = o.boundary_tolerance_diagonal * std::sqrt(3.0);
    double off_plane = 0;
    for (std::size_t v = 0; v < base.points.size(); ++v)
        for (int i = 0; i < 3; ++i)
            if (base.points[v][i] == 0 || base.points[v][i] == 1) off_plane = std::max(off_plane, std::abs(offset.points[v][i] - base.points[v][i]));
    EXPECT_GT(off_plane, 0.0);
    EXPECT_LE(off_plane, limit * (1 + 1e-9));
    EXPECT_GT(min_of(element_qualities(offset, Metric::MeanRatio)), min_of(element_qualities(fixed, Metric::MeanRatio)));
    EXPECT_GT(min_of(element_qualities(slide, Metric::MeanRatio)), min_of(element_qualities(fixed, Metric::MeanRatio)));
    EXPECT_EQ(r.inverted_after, 0u);
    EXPECT_EQ(r.vertices.corners, 8u);
    for (std::size_t v = 0; v < base.points.size(); ++v) expect_kept_on_cube(base.points[v], slide.points[v], v);
    const GeometryChange g = compare_geometry(base, slide);
    EXPECT_NEAR(*g.relative_volume, 1.0, 1e-9);
}

TEST(SurfaceOptimize, IdenticalForOneAndTwoThreads) {
    // 10 242 vertices: the surface model's parallel construction steps run too.
    Mesh a = test::jittered_icosphere(5, 0.3);
    Mesh b = a;
    OptimizeOptions o;
    o.max_iterations = 3;
    o.threads = 1;
    optimize(a, o);
    o.threads = 2;
    optimize(b, o);
    EXPECT_EQ(a.points, b.points);
}

double segment_distance2(const Vec3& x, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a, ax = x - a;
    const double t = std::clamp(dot(ax, ab) / norm2(ab), 0.0, 1.0);
    return norm2(ax - t * ab);
}

// Stored triangles of different references meet along feature lines (the
// seams): a sphere tagged 1 above z = 0.1 and 2 below gets a feature curve
// along the tag border whatever its (absent) crease angle, and its vertices
// stay on the input seam edges; with one tag throughout there is none.
TEST(SurfaceOptimize, ReferenceSeamsBecomeFeatureCurves) {
    Mesh m = test::jittered_icosphere(3, 0.3);
    ElementBlock& b = m.blocks.front();
    ASSERT_EQ(b.type, ElementType::Triangle);
    b.ref.assign(b.size(), 1);
    Mesh same = m;
    std::vector<std::uint8_t> on_seam_side(m.points.size(), 0);  // 1: has a face of tag 1, 2: of tag 2
    for (std::size_t e = 0; e < b.size(); ++e) {
        const std::int32_t* t = &b.nodes[3 * e];
        const double z = (m.points[t[0]][2] + m.points[t[1]][2] + m.points[t[2]][2]) / 3;
        b.ref[e] = z > 0.1 ? 1 : 2;
        for (int j = 0; j < 3; ++j) on_seam_side[t[j]] |= static_cast<std::uint8_t>(b.ref[e]);
    }
    std::size_t seam_vertices = 0;
    for (std::uint8_t s : on_seam_side) seam_vertices += s == 3;
    ASSERT_GT(seam_vertices, 10u);
    const Mesh input = m;
    const OptimizeReport tagged = optimize(m, {}).report;
    EXPECT_EQ(tagged.vertices.feature + tagged.vertices.corners, seam_vertices);
    EXPECT_GT(tagged.vertices.feature, 0u);
    const OptimizeReport untagged = optimize(same, {}).report;
    EXPECT_EQ(untagged.vertices.feature, 0u);
    // Seam vertices end on an input seam edge (a segment between two seam vertices).
    std::vector<std::array<std::int32_t, 2>> seam_edges;
    for (std::size_t e = 0; e < b.size(); ++e)
        for (int j = 0; j < 3; ++j) {
            const std::int32_t a = b.nodes[3 * e + j], c = b.nodes[3 * e + (j + 1) % 3];
            if (on_seam_side[a] == 3 && on_seam_side[c] == 3) seam_edges.push_back({a, c});
        }
    for (std::size_t v = 0; v < m.points.size(); ++v) {
        if (on_seam_side[v] != 3) continue;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [a, c] : seam_edges)
            best = std::min(best, segment_distance2(m.points[v], input.points[a], input.points[c]));
        EXPECT_LT(std::sqrt(best), 1e-9) << "seam vertex " << v;
    }
}

}  // namespace
}  // namespace dmo
