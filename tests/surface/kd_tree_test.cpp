// KdTree::nearest against brute force: exact nearest member that the filter
// keeps, strictly below the bound, the lowest index among equal distances
// (points on a coarse lattice make ties common), over member subsets.
#include "surface/kd_tree.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace dmo {
namespace {

KdTree::Hit brute(const std::vector<Vec3>& points, const std::vector<std::int32_t>& members, const Vec3& x,
                  std::int32_t skip_mod, double bound2) {
    KdTree::Hit best;
    best.dist2 = bound2;
    for (std::int32_t i : members) {
        if (skip_mod > 0 && i % skip_mod == 0) continue;
        const Vec3& p = points[static_cast<std::size_t>(i)];
        const double d0 = p[0] - x[0], d1 = p[1] - x[1], d2z = p[2] - x[2];
        const double d2 = d0 * d0 + d1 * d1 + d2z * d2z;  // the tree's arithmetic: equal distances compare equal
        if (d2 < best.dist2 || (d2 == best.dist2 && best.index >= 0 && i < best.index)) best = {i, d2};
    }
    return best;
}

TEST(KdTree, NearestMatchesBruteForceWithFiltersBoundsAndTies) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> lattice(0, 12);  // coarse: many points at equal distances
    std::uniform_real_distribution<double> u(-1.0, 13.0);
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 600);
        std::vector<Vec3> points(static_cast<std::size_t>(n));
        for (Vec3& p : points) p = {double(lattice(rng)), double(lattice(rng)), trial % 4 == 0 ? 0.0 : double(lattice(rng))};
        std::vector<std::int32_t> members;
        for (std::int32_t i = 0; i < n; ++i)
            if (trial % 3 == 0 || rng() % 3 != 0) members.push_back(i);
        if (members.empty()) members.push_back(0);
        const KdTree tree(points, members);
        ASSERT_EQ(tree.size(), members.size());
        for (int q = 0; q < 200; ++q) {
            const Vec3 x = q % 5 == 0 ? points[static_cast<std::size_t>(members[static_cast<std::size_t>(q) % members.size()])]
                                      : Vec3{u(rng), u(rng), u(rng)};
            const std::int32_t skip = q % 3 == 0 ? 0 : 2 + q % 4;  // filter out every skip-th index
            const double bound2 = q % 7 == 0 ? 4.0 : std::numeric_limits<double>::infinity();
            const auto keep = [skip](std::int32_t i) { return skip == 0 || i % skip != 0; };
            const KdTree::Hit got = tree.nearest(x, keep, bound2);
            const KdTree::Hit want = brute(points, members, x, skip, bound2);
            ASSERT_EQ(got.index, want.index) << "trial " << trial << " query " << q;
            EXPECT_EQ(got.dist2, want.dist2);
        }
    }
}

TEST(KdTree, EmptyTreeFindsNothing) {
    const std::vector<Vec3> points{{0, 0, 0}};
    const KdTree tree(points, {});
    EXPECT_TRUE(tree.empty());
    EXPECT_EQ(tree.nearest({0, 0, 0}).index, -1);
}

}  // namespace
}  // namespace dmo
