// The quality summary (min, max, mean, nearest-rank percentiles, histogram,
// inverted count) against a plain sort of the values; every element's own quality.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dmo/metrics.hpp"
#include "dmo/quality.hpp"

namespace dmo {
namespace {

// Nearest-rank percentile p of the sorted values.
double nearest_rank(const std::vector<double>& sorted, int p) {
    const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

void expect_matches_sort(const std::vector<double>& q, int bins) {
    const QualityStats s = summarize(q, bins);
    std::vector<double> sorted = q;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(s.count, q.size());
    EXPECT_EQ(s.min, sorted.front());
    EXPECT_EQ(s.max, sorted.back());
    double sum = 0;
    for (double v : q) sum += v;
    EXPECT_NEAR(s.mean, sum / static_cast<double>(q.size()), 1e-12);
    ASSERT_EQ(s.percentiles.size(), 7u);
    const int ps[] = {1, 5, 25, 50, 75, 95, 99};
    for (std::size_t i = 0; i < 7; ++i) {
        EXPECT_EQ(s.percentiles[i].first, ps[i]);
        EXPECT_EQ(s.percentiles[i].second, nearest_rank(sorted, ps[i])) << "p" << ps[i] << " of " << q.size();
    }
    std::vector<std::size_t> hist(static_cast<std::size_t>(bins), 0);
    std::size_t inverted = 0;
    for (double v : q) {
        inverted += v <= 0;
        const auto b = static_cast<std::size_t>(std::floor(std::clamp(v, 0.0, 1.0) * bins));
        ++hist[std::min(b, hist.size() - 1)];
    }
    EXPECT_EQ(s.histogram, hist);
    EXPECT_EQ(s.inverted, inverted);
}

TEST(Summarize, MatchesASortOfTheValues) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.2, 1.0);
    for (std::size_t n : {1u, 2u, 3u, 7u, 99u, 100u, 101u, 1000u, 34055u}) {
        std::vector<double> q(n);
        for (double& v : q) v = u(rng);
        expect_matches_sort(q, 10);
    }
}

TEST(Summarize, RepeatedValuesAndBounds) {
    // Many ties, exact bin edges, values at and beyond [0, 1].
    std::vector<double> q;
    for (int i = 0; i < 500; ++i) q.push_back((i % 11) / 10.0);
    q.insert(q.end(), {-1.0, 0.0, 1.0, 1.5, 0.5, 0.5});
    std::reverse(q.begin(), q.end());
    expect_matches_sort(q, 10);
    expect_matches_sort(q, 3);
    expect_matches_sort(std::vector<double>(17, 0.25), 4);
    // Distinct values closer together than any bucket or bin.
    std::vector<double> close;
    std::mt19937 rng(3);
    for (int i = 0; i < 3000; ++i) close.push_back(0.5 + 1e-9 * static_cast<double>(rng() % 100000));
    expect_matches_sort(close, 10);
    close.push_back(std::nextafter(1.0, 0.0));
    close.push_back(-0.0);
    expect_matches_sort(close, 7);
}

TEST(Summarize, Empty) {
    const QualityStats s = summarize(std::vector<double>{}, 5);
    EXPECT_EQ(s.count, 0u);
    EXPECT_EQ(s.histogram.size(), 5u);
    EXPECT_TRUE(s.percentiles.empty());
}

}  // namespace
}  // namespace dmo

namespace dmo {
namespace {

// Every element's own quality: the optimised tets as given, a boundary
// triangle along its own normal (whatever its winding), lines and points NaN.
TEST(AllElementQualities, EachElementItsOwn) {
    Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    ElementBlock point{ElementType::Point, {3}, {}, {}, {}};
    ElementBlock line{ElementType::Line, {0, 1}, {}, {}, {}};
    ElementBlock tri{ElementType::Triangle, {0, 2, 1, 0, 1, 2}, {}, {}, {}};
    ElementBlock tet{ElementType::Tetrahedron, {0, 1, 2, 3}, {}, {}, {}};
    m.blocks = {point, line, tri, tet};
    const MeshFrame frame = detect_frame(m);
    const std::vector<double> q = all_element_qualities(m, frame, Metric::MeanRatio, std::vector<double>{0.75});
    ASSERT_EQ(q.size(), 5u);
    EXPECT_TRUE(std::isnan(q[0]));
    EXPECT_TRUE(std::isnan(q[1]));
    const double right_triangle = triangle_quality(Metric::MeanRatio, m.points[0], m.points[1], m.points[2], {0, 0, 1});
    EXPECT_DOUBLE_EQ(q[2], right_triangle);
    EXPECT_DOUBLE_EQ(q[3], right_triangle);
    EXPECT_EQ(q[4], 0.75);
}

}  // namespace
}  // namespace dmo
