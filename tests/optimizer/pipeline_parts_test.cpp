// The optimizer's parts on their own: the vertex search (Algorithm 1) with toy
// policies, the result guard, the colouring and the problem's set-up.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dmo/quality.hpp"
#include "mesh/topology.hpp"
#include "mesh/vec.hpp"
#include "optimizer/candidate_spaces.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/result_guard.hpp"
#include "optimizer/vertex_search.hpp"
#include "optimizer/coloring.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

// -|x - target|^2: the best position is `target`.
struct BowlEvaluator {
    Vec3 target{}, at{};
    int evaluations = 0;
    double value(const Vec3& x) { return ++evaluations, -norm2(x - target); }
    double current() { return value(at); }
    double exact(const Vec3& x) { return value(x); }
    static constexpr bool kExactBatch = true;
    void batch(const Vec3* xs, int count, double* out, double, bool) {
        for (int i = 0; i < count; ++i) out[i] = value(xs[i]);
    }
};
static_assert(VertexEvaluator<BowlEvaluator> && ExactBatchEvaluator<BowlEvaluator>);

// A volume space that only admits points with z <= 0.
struct HalfSpace : VolumeSpace {
    bool admissible(const Vec3& x) const { return x[2] <= 0; }
};
static_assert(ConstrainedSpace<HalfSpace> && !ConstrainedSpace<VolumeSpace> && AffineSpace<VolumeSpace>);

TEST(VertexSearch, FindsTheBowlsCentreWithinTheFinestGridStep) {
    VolumeSpace space;
    space.extents = {1, 1, 1};
    BowlEvaluator eval;
    eval.target = {0.3, -0.2, 0.1};
    SearchScratch scratch;
    const SearchParams p;  // 8 candidates per axis, 4 levels, half-extent 0.5
    const auto r = search_vertex(space, eval, p, scratch);
    ASSERT_TRUE(r.improved);
    EXPECT_GT(r.quality, r.start_quality);
    // The last level's step: 2 * 0.5 * (2/7)^3 / 7 per axis.
    const double step = 2 * 0.5 * std::pow(2.0 / 7.0, 3) / 7.0;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.position[k], eval.target[k], step) << k;
    EXPECT_DOUBLE_EQ(r.quality, -norm2(r.position - eval.target));  // exact value of the chosen position
}

TEST(VertexSearch, RecentresTowardsATargetOutsideTheFirstGrid) {
    VolumeSpace space;
    space.extents = {1, 1, 1};
    BowlEvaluator eval;
    eval.target = {1.2, 0, 0};  // beyond the first grid's half-extent 0.5
    SearchScratch scratch;
    SearchParams p;
    p.max_recenters = 0;
    const auto stuck = search_vertex(space, eval, p, scratch);
    // Without re-centring each level is centred on the last winner and shrinks by 2/7.
    const double reach = 0.5 * (1 + 2.0 / 7 + std::pow(2.0 / 7, 2) + std::pow(2.0 / 7, 3));
    EXPECT_NEAR(stuck.position[0], reach, 1e-12);
    p.max_recenters = 4;
    const auto moved = search_vertex(space, eval, p, scratch);
    EXPECT_GT(moved.position[0], 0.9);
    EXPECT_GT(moved.quality, stuck.quality);
}

TEST(VertexSearch, NeverChoosesAnInadmissibleCandidateNorAWorseOne) {
    HalfSpace space;
    space.extents = {1, 1, 1};
    BowlEvaluator eval;
    eval.target = {0, 0, 0.4};  // above the admissible half-space
    SearchScratch scratch;
    const auto r = search_vertex(space, eval, SearchParams{}, scratch);
    if (r.improved) {
        EXPECT_LE(r.position[2], 0.0);
    }
    EXPECT_GE(r.quality, r.start_quality);
    // A vertex already at the optimum stays.
    BowlEvaluator at_best;
    const auto none = search_vertex(VolumeSpace{}, at_best, SearchParams{}, scratch);
    EXPECT_FALSE(none.improved);
}

TEST(ResultGuard, BoxAndViolations) {
    const std::vector<Vec3> points = {{0, 0, 0}, {1, 2, 2}};
    const ResultBox box = result_box(points);  // diagonal 3: margin 0.03
    EXPECT_TRUE(box.contains({1.02, 2.02, -0.02}));
    EXPECT_FALSE(box.contains({1.04, 1, 1}));
    EXPECT_FALSE(box.contains({std::nan(""), 1, 1}));
    const std::vector<std::vector<MoveRecord>> none(2), one = {{MoveRecord{1, {1, 2, 2}, 0, 0}}, {}};
    EXPECT_EQ(guard_violation(points, none, box, 3, 3, 0.5, 0.5), "");
    EXPECT_EQ(guard_violation(points, one, box, 3, 3, 0.5, 0.5), "");
    EXPECT_NE(guard_violation(points, none, box, 4, 3, 0.5, 0.5), "");  // more inverted
    EXPECT_NE(guard_violation(points, none, box, 3, 3, 0.49, 0.5), "");  // lower minimum
    EXPECT_EQ(guard_violation(points, none, box, 3, 3, 0.5 - 1e-14, 0.5), "");  // rounding
    const std::vector<Vec3> out = {{0, 0, 0}, {5, 2, 2}};
    EXPECT_NE(guard_violation(out, one, box, 3, 3, 0.5, 0.5), "");  // a moved vertex left the box
}

TEST(Coloring, NeighboursNeverShareAColourAndGuardedTwoRingsNeither) {
    const Mesh m = test::jittered_tet_cube(4, 0.2);
    const Topology t = build_topology(ElementType::Tetrahedron, m.elements_of(ElementType::Tetrahedron), m.points.size());
    std::vector<std::uint8_t> movable(m.points.size(), 1), two_ring(m.points.size(), 0);
    movable[0] = 0;
    for (std::size_t v = 0; v < two_ring.size(); v += 3) two_ring[v] = 1;
    for (const bool guarded : {false, true}) {
        const auto colors = color_vertices(t.vertex_neighbors, movable, guarded ? two_ring : std::vector<std::uint8_t>{});
        std::vector<int> color(m.points.size(), -1);
        std::size_t listed = 0;
        for (std::size_t c = 0; c < colors.size(); ++c)
            for (std::int32_t v : colors[c]) color[static_cast<std::size_t>(v)] = static_cast<int>(c), ++listed;
        EXPECT_EQ(listed, m.points.size() - 1);  // every movable vertex once
        EXPECT_EQ(color[0], -1);
        for (std::size_t v = 0; v < m.points.size(); ++v) {
            if (color[v] < 0) continue;
            for (std::int32_t w : t.vertex_neighbors.row(v)) {
                EXPECT_NE(color[v], color[static_cast<std::size_t>(w)]) << v << " " << w;
                if (!guarded || !two_ring[v]) continue;
                for (std::int32_t x : t.vertex_neighbors.row(static_cast<std::size_t>(w)))
                    if (static_cast<std::size_t>(x) != v) {
                        EXPECT_NE(color[v], color[static_cast<std::size_t>(x)]) << v << " " << x;
                    }
            }
        }
    }
}

TEST(Problem, RolesSizesAndColoursOfATetCube) {
    Mesh m = test::jittered_tet_cube(3, 0.2);
    const std::size_t n = m.points.size();
    std::vector<std::int32_t> identity(n);
    for (std::size_t i = 0; i < n; ++i) identity[i] = static_cast<std::int32_t>(i);
    OptimizeOptions o;
    o.boundary = BoundaryMode::Fixed;
    std::vector<std::pair<std::string, double>> phases;
    PhaseClock clock(phases);
    const Problem p = build_problem(m, o, identity, clock);
    EXPECT_EQ(p.frame.type, ElementType::Tetrahedron);
    std::size_t movable = 0;
    for (std::size_t v = 0; v < n; ++v) {
        movable += p.movable[v];
        EXPECT_EQ(p.movable[v] != 0, !p.topology.on_boundary[v]) << v;  // fixed boundary: only the interior moves
        if (p.movable[v]) {
            EXPECT_GT(p.local_length[v], 0.0);
        }
        EXPECT_GE(p.input_reach[v] + 1e-15, p.local_length[v] * (p.movable[v] ? 1.0 : 0.0));
    }
    EXPECT_EQ(movable, 8u);  // the 2 x 2 x 2 interior vertices of the 4 x 4 x 4 grid
    EXPECT_FALSE(p.surface_triangles.empty());
    EXPECT_EQ(p.surface_triangles.size() % 3, 0u);
    EXPECT_FALSE(p.model);  // fixed boundary: no estimated surface
    EXPECT_GE(phases.size(), 3u);
}

}  // namespace
}  // namespace dmo
