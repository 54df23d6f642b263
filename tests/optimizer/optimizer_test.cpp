// Properties of the optimizer on generated meshes: quality never drops, nothing
// inverts, fixed vertices stay bit-identical, boundaries stay on the boundary,
// results are identical for any thread count and with or without the active set.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "dmo/error.hpp"
#include "dmo/geometry_change.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

double min_quality(const Mesh& m) {
    const auto q = element_qualities(m, Metric::MeanRatio);
    return *std::min_element(q.begin(), q.end());
}

OptimizeOptions quick(int iterations = 3) {
    OptimizeOptions o;
    o.grid = 5;
    o.depth = 2;
    o.max_iterations = iterations;
    return o;
}

bool on_square_boundary(const Vec3& p) { return p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1; }

TEST(Optimizer, TetInteriorImprovesMonotonicallyAndKeepsBoundary) {
    Mesh m = test::jittered_tet_cube(4, 0.35);
    const Mesh input = m;
    OptimizeOptions o = quick(4);
    o.boundary = BoundaryMode::Fixed;
    const OptimizeReport r = optimize(m, o).report;
    double previous = min_quality(input);
    for (const SweepRecord& s : r.history) {
        EXPECT_GE(s.min_quality, previous);
        previous = s.min_quality;
    }
    EXPECT_GT(min_quality(m), min_quality(input) + 0.05);
    EXPECT_EQ(r.inverted_after, 0u);
    EXPECT_EQ(m.blocks[0].nodes, input.blocks[0].nodes);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.points.size(); ++v) {
        const Vec3& p = input.points[v];
        const bool boundary = std::min({p[0], p[1], p[2]}) == 0 || std::max({p[0], p[1], p[2]}) == 1;
        if (boundary) {
            EXPECT_EQ(m.points[v], p) << "boundary vertex " << v << " moved";
        }
        moved += m.points[v] != p;
    }
    EXPECT_GT(moved, 0u);
}

TEST(Optimizer, PlanarTrianglesSlideAlongBoundaryAndKeepCorners) {
    Mesh m = test::jittered_square(10, 0.4, false);
    // Jitter boundary vertices along the boundary as well, so sliding has work to do.
    for (std::size_t v = 0; v < m.points.size(); ++v) {
        Vec3& p = m.points[v];
        const bool corner = (p[0] == 0 || p[0] == 1) && (p[1] == 0 || p[1] == 1);
        if (corner) continue;
        if (p[1] == 0 || p[1] == 1) p[0] += 0.03 * std::sin(37.0 * static_cast<double>(v));
        else if (p[0] == 0 || p[0] == 1) p[1] += 0.03 * std::sin(37.0 * static_cast<double>(v));
    }
    const Mesh input = m;
    OptimizeOptions o = quick(5);
    const OptimizeReport r = optimize(m, o).report;
    EXPECT_EQ(r.vertices.corners, 4u);
    EXPECT_GT(r.vertices.boundary_sliding, 30u);
    std::size_t slid = 0;
    for (std::size_t v = 0; v < m.points.size(); ++v) {
        const Vec3& p = input.points[v];
        EXPECT_EQ(m.points[v][2], 0.0);
        if (!on_square_boundary(p)) continue;
        EXPECT_TRUE(on_square_boundary(m.points[v])) << "boundary vertex " << v << " left the outline";
        // Each straight side keeps its constant coordinate exactly.
        if (p[0] == 0 || p[0] == 1) {
            EXPECT_EQ(m.points[v][0], p[0]);
        }
        if (p[1] == 0 || p[1] == 1) {
            EXPECT_EQ(m.points[v][1], p[1]);
        }
        const bool corner = (p[0] == 0 || p[0] == 1) && (p[1] == 0 || p[1] == 1);
        if (corner) {
            EXPECT_EQ(m.points[v], p);
        }
        slid += m.points[v] != p;
    }
    EXPECT_GT(slid, 0u);
    EXPECT_GT(min_quality(m), min_quality(input));
}

TEST(Optimizer, FixedBoundaryModeKeepsPlanarBoundaryBitIdentical) {
    Mesh m = test::jittered_square(8, 0.4, true);
    const Mesh input = m;
    OptimizeOptions o = quick(3);
    o.boundary = BoundaryMode::Fixed;
    optimize(m, o);
    for (std::size_t v = 0; v < m.points.size(); ++v)
        if (on_square_boundary(input.points[v])) {
            EXPECT_EQ(m.points[v], input.points[v]);
        }
    EXPECT_GT(min_quality(m), min_quality(input));
}

TEST(Optimizer, IdenticalForOneAndTwoThreads) {
    for (int kind = 0; kind < 3; ++kind) {
        SCOPED_TRACE(kind);
        Mesh a = kind == 0 ? test::jittered_tet_cube(8, 0.35) : test::jittered_square(40, 0.4, kind == 2);
        Mesh b = a;
        OptimizeOptions o = quick(3);
        o.grid = 4;
        o.depth = 1;
        o.boundary = kind == 0 ? BoundaryMode::Fixed : BoundaryMode::Slide;
        o.threads = 1;
        const OptimizeReport ra = optimize(a, o).report;
        o.threads = 2;
        const OptimizeReport rb = optimize(b, o).report;
        EXPECT_EQ(rb.threads, 2);
        EXPECT_EQ(a.points, b.points);
        EXPECT_EQ(ra.vertex_updates, rb.vertex_updates);
        EXPECT_EQ(ra.iterations, rb.iterations);
    }
}

TEST(Optimizer, ActiveSetChangesNothingButWork) {
    Mesh a = test::jittered_square(12, 0.4, false);
    Mesh b = a;
    OptimizeOptions o = quick(8);
    o.active_set = true;
    const OptimizeReport ra = optimize(a, o).report;
    o.active_set = false;
    const OptimizeReport rb = optimize(b, o).report;
    EXPECT_EQ(a.points, b.points);
    EXPECT_LE(ra.vertex_updates, rb.vertex_updates);
}

TEST(Optimizer, FocusSpendsLaterSweepsOnTheWorstVertices) {
    const Mesh input = test::jittered_tet_cube(8, 0.35);
    OptimizeOptions o;
    o.max_iterations = 12;
    o.boundary = BoundaryMode::Fixed;
    Mesh all = input, focused = input;
    o.focus = 0;
    const OptimizeReport ra = optimize(all, o).report;
    o.focus = 0.1;
    const OptimizeReport rf = optimize(focused, o).report;
    EXPECT_EQ(rf.history[0].updates, ra.history[0].updates);  // the first sweep visits every vertex
    ASSERT_GE(rf.history.size(), 2u);
    EXPECT_LT(rf.history[1].updates, ra.history[1].updates / 2);
    EXPECT_LT(rf.vertex_updates, ra.vertex_updates / 2);
    EXPECT_GE(min_quality(focused), min_quality(input));
    EXPECT_GT(min_quality(focused), min_quality(all) - 0.05);  // the worst elements got the work
    EXPECT_EQ(rf.inverted_after, 0u);
}

TEST(Optimizer, MinImprovementSkipsSmallMoves) {
    const Mesh input = test::jittered_tet_cube(5, 0.35);
    OptimizeOptions o = quick(1);
    o.boundary = BoundaryMode::Fixed;
    Mesh a = input, b = input, c = input;
    const OptimizeReport any = optimize(a, o).report;
    o.min_improvement = 0.02;
    const OptimizeReport some = optimize(b, o).report;
    EXPECT_LT(some.history[0].moved, any.history[0].moved);
    EXPECT_GT(some.history[0].moved, 0u);
    EXPECT_GE(min_quality(b), min_quality(input));
    o.min_improvement = 10.0;  // no mean-ratio gain can exceed 1
    const OptimizeReport none = optimize(c, o).report;
    EXPECT_EQ(none.history[0].moved, 0u);
    EXPECT_EQ(c.points, input.points);
}

TEST(Optimizer, MirroredTetConventionIsDetected) {
    Mesh a = test::jittered_tet_cube(3, 0.3);
    Mesh b = a;
    for (std::size_t e = 0; e < b.blocks[0].size(); ++e) std::swap(b.blocks[0].nodes[4 * e + 1], b.blocks[0].nodes[4 * e + 2]);
    const Mesh b_input = b;
    OptimizeOptions o = quick(2);
    o.boundary = BoundaryMode::Fixed;
    const OptimizeReport rb = optimize(b, o).report;
    optimize(a, o);
    EXPECT_EQ(rb.inverted_before, 0u);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(b.blocks[0].nodes, b_input.blocks[0].nodes);  // connectivity restored as given
}

// The CLI summarises the input and writes the output's qualities from these
// values instead of evaluating the meshes again: the initial ones must be
// exactly what element_qualities() gives for the input, the final ones for
// the output (tets and planar meshes, bit for bit); a surface triangle
// measured against its input normal is at most its quality against its own.
TEST(Optimizer, ResultQualitiesAreTheElementQualities) {
    Mesh mirrored = test::jittered_tet_cube(3, 0.3);
    for (std::size_t e = 0; e < mirrored.blocks[0].size(); ++e)
        std::swap(mirrored.blocks[0].nodes[4 * e + 1], mirrored.blocks[0].nodes[4 * e + 2]);
    const std::vector<Mesh> meshes = {test::jittered_tet_cube(3, 0.3), mirrored, test::jittered_square(5, 0.3, false),
                                      test::jittered_square(5, 0.3, true), test::jittered_icosphere(2, 0.2)};
    for (Metric metric : {Metric::MeanRatio, Metric::ScaledJacobian, Metric::MinAngle}) {
        int moved = 0;
        for (const Mesh& input : meshes) {
            Mesh m = input;
            OptimizeOptions o = quick(2);
            o.metric = metric;
            const OptimizeResult result = optimize(m, o);
            const std::vector<double>& initial = result.quality_before;
            const std::vector<double>& final = result.quality_after;
            const std::vector<double> before = element_qualities(input, metric), after = element_qualities(m, metric);
            EXPECT_EQ(initial, before) << metric_name(metric);
            ASSERT_EQ(final.size(), after.size());
            moved += after != before;
            if (!detect_frame(m).planar && detect_frame(m).type == ElementType::Triangle) {
                for (std::size_t e = 0; e < after.size(); ++e) EXPECT_LE(final[e], after[e] + 1e-12) << e;
            } else {
                EXPECT_EQ(final, after) << metric_name(metric);
            }
        }
        EXPECT_GE(moved, 4) << metric_name(metric);  // the final values compared are not the input's
    }
}

// The surface the optimizer hands over is the input's surface (as triangles in
// the input numbering, listed in another order), and the geometry report
// measured on it is the one derived from the mesh.
TEST(Optimizer, SurfaceTrianglesAreTheInputsSurface) {
    const auto canonical = [](std::vector<std::int32_t> t) {
        std::vector<std::array<std::int32_t, 3>> out;
        for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
            std::array<std::int32_t, 3> f{t[i], t[i + 1], t[i + 2]};
            std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());  // same cycle, smallest first
            out.push_back(f);
        }
        std::sort(out.begin(), out.end());
        return out;
    };
    const std::vector<Mesh> meshes = {test::jittered_tet_cube(3, 0.3), test::jittered_square(5, 0.3, false),
                                      test::jittered_square(5, 0.3, true), test::jittered_icosphere(2, 0.2)};
    for (const Mesh& input : meshes) {
        Mesh m = input;
        OptimizeOptions o = quick(2);
        const std::vector<std::int32_t> seen = optimize(m, o).surface_triangles;
        const std::vector<std::int32_t> derived = surface_triangles(input);
        ASSERT_FALSE(derived.empty());
        EXPECT_EQ(canonical(seen), canonical(derived));
        const GeometryChange given = compare_geometry(input.points, m, seen), own = compare_geometry(input.points, m);
        EXPECT_GT(own.hausdorff, 0.0);
        EXPECT_EQ(given.hausdorff, own.hausdorff);
        EXPECT_NEAR(given.mean_distance, own.mean_distance, 1e-12 * own.mean_distance);  // summed in another order
        EXPECT_EQ(given.relative_volume.has_value(), own.relative_volume.has_value());
        if (own.relative_volume) {
            EXPECT_NEAR(*given.relative_volume, *own.relative_volume, 1e-12);
        }
        EXPECT_EQ(given.max_vertex_move, own.max_vertex_move);
        // The same triangles in the same order give the same report, bit for bit.
        const GeometryChange same = compare_geometry(input.points, m, derived);
        EXPECT_EQ(same.mean_distance, own.mean_distance);
    }
    const Mesh cube = test::jittered_tet_cube(2, 0.1);
    EXPECT_THROW(compare_geometry(cube.points, cube, {0, 1}), InputError);
    EXPECT_THROW(compare_geometry(cube.points, cube, {0, 1, static_cast<std::int32_t>(cube.points.size())}), InputError);
    EXPECT_THROW(compare_geometry(cube.points, cube, {0, -1, 2}), InputError);
}

// Degenerate input: an element that names a vertex twice. optimize accepts
// the mesh: the element's repeated facets count as non-manifold, so its
// vertices are held fixed (bit for bit, with a warning) while the rest of the
// mesh is optimised as usual. No crash either (the sanitizer build runs this).
TEST(Optimizer, ElementNamingAVertexTwiceIsHeldAndTheRestOptimised) {
    const auto inside = [](const Vec3& p) {
        return p[0] > 0 && p[0] < 1 && p[1] > 0 && p[1] < 1 && p[2] > 0 && p[2] < 1;
    };
    Mesh tet = test::jittered_tet_cube(3, 0.2);
    auto& c = tet.blocks[0].nodes;
    // Interior vertices repeated: (a, b, v, v) and (a, v, b, v).
    std::vector<std::size_t> tet_degenerate;
    bool late = false, early = false;
    for (std::size_t e = 0; e < tet.blocks[0].size() && !(late && early); ++e) {
        std::int32_t* el = &c[4 * e];
        if (!late && inside(tet.points[static_cast<std::size_t>(el[2])])) el[3] = el[2], late = true, tet_degenerate.push_back(e);
        else if (!early && inside(tet.points[static_cast<std::size_t>(el[1])])) el[3] = el[1], early = true, tet_degenerate.push_back(e);
    }
    ASSERT_TRUE(late && early);
    // (a, v, v): a collapsed edge, on a surface and in the plane (cell (2, 2) of 6 x 6).
    Mesh sphere = test::jittered_icosphere(3, 0.3), square = test::jittered_square(6, 0.3, false);
    sphere.blocks[0].nodes[2] = sphere.blocks[0].nodes[1];
    const std::size_t cell = 2 * (6 * 2 + 2);
    square.blocks[0].nodes[3 * cell + 2] = square.blocks[0].nodes[3 * cell + 1];
    const std::pair<Mesh*, std::vector<std::size_t>> cases[] = {{&tet, tet_degenerate}, {&sphere, {0}}, {&square, {cell}}};
    for (const auto& [m, degenerate] : cases) {
        SCOPED_TRACE(m == &tet ? "tets" : m == &sphere ? "surface triangles" : "planar triangles");
        const Mesh input = *m;
        const ElementBlock& block = input.blocks[0];
        const std::size_t k = block.nodes.size() / block.size();
        std::vector<std::int32_t> held;
        for (std::size_t e : degenerate) held.insert(held.end(), block.nodes.begin() + static_cast<std::ptrdiff_t>(k * e),
                                                     block.nodes.begin() + static_cast<std::ptrdiff_t>(k * (e + 1)));
        std::sort(held.begin(), held.end());
        held.erase(std::unique(held.begin(), held.end()), held.end());

        const OptimizeReport r = optimize(*m, quick(2)).report;  // no InputError: the mesh is accepted

        for (std::int32_t v : held) EXPECT_EQ(m->points[static_cast<std::size_t>(v)], input.points[static_cast<std::size_t>(v)]) << v;
        EXPECT_GE(r.vertices.non_manifold, held.size());
        EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(),
                                [](const std::string& w) { return w.find("non-manifold facets") != std::string::npos; }));
        // The other elements are optimised: their mean rises, their minimum does not fall.
        const std::vector<double> q0 = element_qualities(input, Metric::MeanRatio), q1 = element_qualities(*m, Metric::MeanRatio);
        double min0 = 1e300, min1 = 1e300, sum0 = 0, sum1 = 0;
        for (std::size_t e = 0; e < q0.size(); ++e)
            if (std::find(degenerate.begin(), degenerate.end(), e) == degenerate.end())
                min0 = std::min(min0, q0[e]), min1 = std::min(min1, q1[e]), sum0 += q0[e], sum1 += q1[e];
        EXPECT_GT(r.vertex_updates, 0u);
        EXPECT_GT(sum1, sum0);
        EXPECT_GE(min1, min0);
        EXPECT_GE(min_quality(*m), min_quality(input));
    }
}

TEST(Optimizer, UntanglesAnInvertedTriangle) {
    Mesh m = test::jittered_square(6, 0.0, false);
    // Push one interior vertex across its neighbours: some triangles invert.
    m.points[static_cast<std::size_t>(3 * 7 + 3)][0] += 0.25;
    ASSERT_LE(min_quality(m), 0.0);
    OptimizeOptions o;
    const OptimizeReport r = optimize(m, o).report;
    EXPECT_GT(r.inverted_before, 0u);
    EXPECT_EQ(r.inverted_after, 0u);
    EXPECT_GT(min_quality(m), 0.5);
}

TEST(Optimizer, UserMetricIsUsed) {
    Mesh m = test::jittered_square(5, 0.3, false);
    std::atomic<long> calls{0};
    OptimizeOptions o = quick(1);
    o.user_metric = [&](ElementType type, std::span<const Vec3> p, const Vec3& n) {
        ++calls;
        return element_quality(Metric::ScaledJacobian, type, p, n);
    };
    optimize(m, o);
    EXPECT_GT(calls.load(), 1000);
}

TEST(Optimizer, NonManifoldEdgeIsHeldFixedWithWarning) {
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.6, 0.4, 0}};
    ElementBlock b;
    b.type = ElementType::Triangle;
    b.nodes = {0, 1, 2, 1, 0, 3, 0, 1, 4};  // edge 0-1 used three times
    m.blocks.push_back(b);
    OptimizeOptions o;
    OptimizeReport r;
    EXPECT_NO_THROW(r = optimize(m, o).report);
    EXPECT_FALSE(r.warnings.empty());
    EXPECT_EQ(m.points[0], (Vec3{0, 0, 0}));
    EXPECT_EQ(m.points[1], (Vec3{1, 0, 0}));
}

TEST(Optimizer, ConvergesBeforeTheCap) {
    Mesh m = test::jittered_square(6, 0.3, false);
    OptimizeOptions o;
    o.max_iterations = 200;
    const OptimizeReport r = optimize(m, o).report;
    EXPECT_LT(r.iterations, 200);
    EXPECT_NE(r.stop_reason, "iteration cap");
}

TEST(Optimizer, RejectsBadOptionsAndMeshes) {
    Mesh m = test::jittered_square(3, 0.0, false);
    OptimizeOptions o;
    o.grid = 2;
    EXPECT_THROW(optimize(m, o), OptionError);
    o = {};
    o.metric = Metric::RadiusRatio;
    Mesh q = test::jittered_square(3, 0.0, true);
    EXPECT_THROW(optimize(q, o), OptionError);
    Mesh t = test::jittered_tet_cube(2, 0.0);
    OptimizeOptions given;
    given.surface = std::make_shared<GivenSurface>(GivenSurface::sphere({0, 0, 0}, 1));
    EXPECT_THROW(optimize(t, given), OptionError);  // a given surface is for surface meshes
    Mesh empty;
    EXPECT_THROW(optimize(empty, OptimizeOptions{}), InputError);
    Mesh nan = test::jittered_square(3, 0.0, false);
    nan.points[5][0] = std::nan("");
    EXPECT_THROW(optimize(nan, OptimizeOptions{}), InputError);
}

}  // namespace
}  // namespace dmo
