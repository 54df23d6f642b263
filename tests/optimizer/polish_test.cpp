// The polish sweeps after the max-min sweeps: the mean rises, no element
// below the protected level (the 1st percentile when the polish starts) gets
// worse and none falls below it, so the minimum and the lowest percentiles
// stay; nothing inverts; the result does not depend on the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

double mean_of(const std::vector<double>& q) { return std::accumulate(q.begin(), q.end(), 0.0) / static_cast<double>(q.size()); }

double first_percentile(std::vector<double> q) {
    const auto rank = static_cast<std::ptrdiff_t>(0.01 * static_cast<double>(q.size()));
    std::nth_element(q.begin(), q.begin() + rank, q.end());
    return q[static_cast<std::size_t>(rank)];
}

void expect_polish_properties(const Mesh& input, BoundaryMode mode) {
    OptimizeOptions o;
    o.boundary = mode;
    o.threads = 1;
    o.polish_sweeps = 0;
    Mesh plain = input, polished = input, polished2 = input;
    const OptimizeResult before = optimize(plain, o);
    o.polish_sweeps = 2;
    const OptimizeResult after = optimize(polished, o);
    const std::vector<double>& q0 = before.quality_after;
    const std::vector<double>& q1 = after.quality_after;
    ASSERT_EQ(q0.size(), q1.size());
    const double level = first_percentile(q0);
    for (std::size_t e = 0; e < q0.size(); ++e) EXPECT_GE(q1[e], std::min(q0[e], level)) << "element " << e;
    EXPECT_GE(*std::min_element(q1.begin(), q1.end()), *std::min_element(q0.begin(), q0.end()));
    EXPECT_GT(mean_of(q1), mean_of(q0) + 0.005);
    EXPECT_EQ(after.report.inverted_after, 0u);
    // The polish sweeps are in the history, after the max-min ones.
    EXPECT_EQ(after.report.history.size(), before.report.history.size() + 2);
    o.threads = 2;
    optimize(polished2, o);
    EXPECT_EQ(polished.points, polished2.points);
}

TEST(Polish, TetsRaiseTheMeanAndKeepTheLowEnd) {
    expect_polish_properties(test::jittered_tet_cube(6, 0.35, 2), BoundaryMode::Fixed);
    expect_polish_properties(test::jittered_tet_cube(6, 0.35, 3), BoundaryMode::Slide);
}

TEST(Polish, PlanarAndSurfaceMeshesToo) {
    expect_polish_properties(test::jittered_square(14, 0.35, false, 2), BoundaryMode::Slide);
    expect_polish_properties(test::jittered_icosphere(3, 0.3, 2), BoundaryMode::Slide);
}

TEST(Polish, NoneWithoutSweeps) {
    const Mesh input = test::jittered_tet_cube(4, 0.35);
    OptimizeOptions o;
    o.max_iterations = 0;
    Mesh m = input;
    optimize(m, o);
    EXPECT_EQ(m.points, input.points);
}

}  // namespace
}  // namespace dmo
