// best_few<K> must pick exactly what K successive argmax() calls pick (ties
// to the lower index, -infinity never), whatever the ties and sizes.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "optimizer/vertex_search.hpp"

namespace dmo {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// The reference: repeated argmax over a copy, removed candidates set to -inf.
template <int K>
std::vector<std::pair<double, int>> successive_argmax(std::vector<double> q) {
    std::vector<std::pair<double, int>> out;
    for (int r = 0; r < K; ++r) {
        const int best = argmax(q, static_cast<int>(q.size()));
        if (!(q[static_cast<std::size_t>(best)] > kNone)) break;
        out.emplace_back(q[static_cast<std::size_t>(best)], best);
        q[static_cast<std::size_t>(best)] = kNone;
    }
    return out;
}

template <int K>
void expect_same(const std::vector<double>& q) {
    std::array<std::pair<double, int>, K> top{};
    const int found = best_few<K>(q, static_cast<int>(q.size()), top);
    const auto want = successive_argmax<K>(q);
    ASSERT_EQ(found, static_cast<int>(want.size())) << "count " << q.size();
    for (int r = 0; r < found; ++r) {
        EXPECT_EQ(top[static_cast<std::size_t>(r)].second, want[static_cast<std::size_t>(r)].second) << "rank " << r << " of " << q.size();
        EXPECT_EQ(top[static_cast<std::size_t>(r)].first, want[static_cast<std::size_t>(r)].first);
    }
}

TEST(BestFew, MatchesSuccessiveArgmaxWithTiesAndExclusions) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 3000; ++trial) {
        const int count = trial % 5 == 0 ? 4096 : 1 + static_cast<int>(rng() % 130);
        // Few distinct levels make ties common; some trials are nearly all equal
        // (more survivors than the counting path ranks).
        const int levels = trial % 7 == 0 ? 1 : 2 + static_cast<int>(rng() % 40);
        std::vector<double> q(static_cast<std::size_t>(count));
        for (double& v : q) {
            const auto pick = rng() % 100;
            v = pick < 10 ? kNone : static_cast<double>(rng() % static_cast<std::mt19937::result_type>(levels)) / levels;
        }
        expect_same<8>(q);
        expect_same<3>(q);
    }
}

// A NaN score (a degenerate candidate) is never picked, wherever it stands.
TEST(BestFew, NanIsNeverPicked) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int count : {3, 8, 16, 17, 64, 128, 200}) {
        std::vector<double> q(static_cast<std::size_t>(count)), clean(q.size());
        for (int i = 0; i < count; ++i) {
            const bool bad = i % 3 == 0;  // index 0 too: argmax would stick to it
            q[static_cast<std::size_t>(i)] = bad ? nan : static_cast<double>((i * 7) % 11);
            clean[static_cast<std::size_t>(i)] = bad ? kNone : q[static_cast<std::size_t>(i)];
        }
        std::array<std::pair<double, int>, 8> top{};
        const int found = best_few<8>(q, count, top);
        const auto want = successive_argmax<8>(clean);
        ASSERT_EQ(found, static_cast<int>(want.size())) << "count " << count;
        for (int r = 0; r < found; ++r) EXPECT_EQ(top[static_cast<std::size_t>(r)], want[static_cast<std::size_t>(r)]) << "count " << count;
    }
}

TEST(BestFew, FewerValuesThanKAndAllExcluded) {
    expect_same<8>({0.5, kNone, 0.25});
    expect_same<8>(std::vector<double>(64, kNone));
    expect_same<8>({1.0});
    std::vector<double> rising(64);
    for (int i = 0; i < 64; ++i) rising[static_cast<std::size_t>(i)] = i;  // best at the end: the bound must not cut them
    expect_same<8>(rising);
}

}  // namespace
}  // namespace dmo
