#pragma once
// Algorithm 1 of the paper for one vertex, written once for every candidate
// space and evaluator (the policies of search_policies.hpp). Each grid level
// finds its best candidate by one of three strategies, overloads chosen by
// what the space and the evaluator provide: the evaluator generates an affine
// grid itself; a costly surface map is screened on a cheap one; or every
// candidate is mapped and evaluated.
#include <algorithm>
#include <array>
#include <utility>
#include <limits>
#include <vector>

#include "dmo/mesh.hpp"
#include "dmo/options.hpp"
#include "optimizer/screening_batch.hpp"
#include "optimizer/search_policies.hpp"

namespace dmo {

struct SearchParams {
    int n = option_default<int>("grid");                          ///< candidates per axis
    int depth = option_default<int>("depth");                     ///< grid shrinks n_greedy: depth + 1 levels (Algorithm 1's inclusive loop 0..n_greedy)
    double scale = option_default<double>("initial_scale");       ///< initial half-extent / one-ring extent
    int max_recenters = option_default<int>("max_recenters");     ///< border re-centrings allowed per update
};

/// Per-thread buffers reused across vertices (no allocation in the inner loop).
struct SearchScratch {
    std::vector<Vec3> positions;
    std::vector<double> qualities;
};

template <int D>
struct SearchResult {
    bool improved = false;
    double quality = 0;          ///< best quality found (the start quality when not improved)
    double start_quality = 0;
    std::array<double, D> param{};
    Vec3 position{};
};

/// Cached (n-1-2i)/(n-1), i = 0..n-1, per thread.
inline std::vector<double>& unit_offsets(int n) {
    thread_local std::vector<double> cache;
    thread_local int cached_n = -1;
    if (cached_n != n) {
        cache.resize(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) cache[static_cast<std::size_t>(i)] = static_cast<double>(n - 1 - 2 * i) / (n - 1);
        cached_n = n;
    }
    return cache;
}

/// Index of the largest value; strict '>' so ties go to the lowest index.
inline int argmax(const std::vector<double>& q, int count) {
    int best = 0;
    for (int idx = 1; idx < count; ++idx)
        if (q[static_cast<std::size_t>(idx)] > q[static_cast<std::size_t>(best)]) best = idx;
    return best;
}

/// The K largest values above -infinity (NaN never), best first (ties: lower
/// index), as (value, index) in `out`; returns how many. The order is that of
/// K successive argmax() calls.
template <int K>
int best_few(const std::vector<double>& q, int count, std::array<std::pair<double, int>, K>& out) {
    constexpr double kNone = -std::numeric_limits<double>::infinity();
    // One pass, inserting into the sorted best K (local arrays: no aliasing
    // with q, the K-th value stays in a register).
    std::array<double, K> value{};
    std::array<int, K> index{};
    int found = 0;
    double worst = kNone;  // the K-th value once K are found
    const double* data = q.data();
    for (int idx = 0; idx < count; ++idx) {
        const double v = data[idx];
        if (!(v > worst) && (found == K || !(v > kNone))) continue;
        int at = found < K ? found++ : K - 1;
        while (at > 0 && v > value[static_cast<std::size_t>(at - 1)]) {  // strict: an equal earlier index stays ahead
            value[static_cast<std::size_t>(at)] = value[static_cast<std::size_t>(at - 1)];
            index[static_cast<std::size_t>(at)] = index[static_cast<std::size_t>(at - 1)];
            --at;
        }
        value[static_cast<std::size_t>(at)] = v;
        index[static_cast<std::size_t>(at)] = idx;
        if (found == K) worst = value[K - 1];
    }
    for (int r = 0; r < found; ++r) out[static_cast<std::size_t>(r)] = {value[static_cast<std::size_t>(r)], index[static_cast<std::size_t>(r)]};
    return found;
}

/// Parameters of candidate `index` (last axis fastest).
template <class Axes, class Space>
typename Space::Param params_of(const Axes& axis, int index, int n, const Space&) {
    typename Space::Param xi{};
    for (int k = Space::dims - 1; k >= 0; --k, index /= n) xi[k] = axis[k][static_cast<std::size_t>(index % n)];
    return xi;
}

/// All n^D candidates of a level (last axis fastest), mapped by the space
/// (with `screen`, by its cheap approximate map).
template <class Space, class Axes>
void generate(const Space& space, const Axes& axis, int n, Vec3* out, bool screen = false) {
    constexpr int D = Space::dims;
    if constexpr (requires { space.map_grid(axis, n, out); }) {
        return space.map_grid(axis, n, out);  // the space maps the whole level at once
    }
    const auto map = [&](const typename Space::Param& xi) {
        if constexpr (requires { space.map_screen(xi); }) return screen ? space.map_screen(xi) : space.map(xi);
        else return space.map(xi);
    };
    if constexpr (D == 1) {
        for (int i = 0; i < n; ++i) out[i] = map({axis[0][static_cast<std::size_t>(i)]});
    } else if constexpr (D == 2) {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                *out++ = map({axis[0][static_cast<std::size_t>(i)], axis[1][static_cast<std::size_t>(j)]});
    } else {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int l = 0; l < n; ++l)
                    *out++ = map({axis[0][static_cast<std::size_t>(i)], axis[1][static_cast<std::size_t>(j)],
                                  axis[2][static_cast<std::size_t>(l)]});
    }
}

/// Per-axis coordinates of a level's candidates (only the first n are used:
/// not zeroed, which would cost a memset per level).
template <int D>
using LevelAxes = std::array<std::array<double, 64>, D>;

/// A level's winner: its index in the grid (-1: none at or above the current
/// quality), its value, and whether that value is already full precision.
struct LevelBest {
    int index = -1;
    double value = -std::numeric_limits<double>::infinity();
    bool exact = false;
};

/// Affine space and a grid evaluator: the evaluator generates the grid itself
/// and returns only the winner at or above the current quality; only that
/// candidate is mapped in double.
template <AffineSpace Space, GridEvaluator<Space::dims> Evaluator>
    requires(!ConstrainedSpace<Space>)
LevelBest best_of_level(const Space& space, Evaluator& eval, const LevelAxes<Space::dims>& axis, int n, double current,
                        SearchScratch& scratch) {
    constexpr int D = Space::dims;
    GridOffsets<D> offsets;
    for (int k = 0; k < D; ++k) {
        const Vec3 a = space.axis(k);
        for (int i = 0; i < n; ++i)
            offsets[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = axis[k][static_cast<std::size_t>(i)] * a;
    }
    const ScreenedWinner w = eval.template grid_best<D>(space.origin, offsets, n, current);
    LevelBest best;
    best.index = w.index;
    if (best.index >= 0) {
        scratch.positions[static_cast<std::size_t>(best.index)] = space.map(params_of(axis, best.index, n, space));
        best.value = static_cast<double>(w.value);
    }
    return best;
}

/// The screened candidates' exact positions (all at once where the space shares work across them).
template <ScreenedSpace Space, std::size_t K>
void map_exactly(const Space& space, const LevelAxes<Space::dims>& axis, int n,
                 const std::array<std::pair<double, int>, K>& top, int found, SearchScratch& scratch) {
    if constexpr (requires(const typename Space::Param* xi, Vec3* out) { space.map_many(xi, 1, out); }) {
        std::array<typename Space::Param, K> params;
        std::array<Vec3, K> mapped;
        for (int r = 0; r < found; ++r) params[static_cast<std::size_t>(r)] = params_of(axis, top[static_cast<std::size_t>(r)].second, n, space);
        space.map_many(params.data(), found, mapped.data());
        for (int r = 0; r < found; ++r)
            scratch.positions[static_cast<std::size_t>(top[static_cast<std::size_t>(r)].second)] = mapped[static_cast<std::size_t>(r)];
    } else {
        for (int r = 0; r < found; ++r) {
            const int i = top[static_cast<std::size_t>(r)].second;
            scratch.positions[static_cast<std::size_t>(i)] = space.map(params_of(axis, i, n, space));
        }
    }
}

/// Replaces the screened values of the top candidates by full-precision ones.
template <VertexEvaluator Evaluator, std::size_t K>
void evaluate_exactly(Evaluator& eval, std::array<std::pair<double, int>, K>& top, int found, const SearchScratch& scratch) {
    if constexpr (requires(const Vec3* xs, double* out) { eval.exact_many(xs, 1, out); }) {
        std::array<Vec3, K> xs;
        std::array<double, K> exact;
        for (int r = 0; r < found; ++r) xs[static_cast<std::size_t>(r)] = scratch.positions[static_cast<std::size_t>(top[static_cast<std::size_t>(r)].second)];
        eval.exact_many(xs.data(), found, exact.data());
        for (int r = 0; r < found; ++r) top[static_cast<std::size_t>(r)].first = exact[static_cast<std::size_t>(r)];
    } else {
        for (int r = 0; r < found; ++r)
            top[static_cast<std::size_t>(r)].first = eval.exact(scratch.positions[static_cast<std::size_t>(top[static_cast<std::size_t>(r)].second)]);
    }
}

/// A space whose exact map is costly (the blended surface estimate): all
/// candidates are screened on a cheap approximation of it, then the best few
/// are mapped exactly and judged in full precision.
template <ScreenedSpace Space, VertexEvaluator Evaluator>
LevelBest best_of_level(const Space& space, Evaluator& eval, const LevelAxes<Space::dims>& axis, int n, double current,
                        SearchScratch& scratch) {
    const int count = static_cast<int>(scratch.positions.size());
    if constexpr (requires { space.map_screen_grid(axis, n, scratch.positions.data()); })
        space.map_screen_grid(axis, n, scratch.positions.data());
    else
        generate(space, axis, n, scratch.positions.data(), true);
    eval.batch(scratch.positions.data(), count, scratch.qualities.data(), -std::numeric_limits<double>::infinity(), false);
    constexpr int kRefine = 8;
    std::array<std::pair<double, int>, kRefine> top{};
    const int found = best_few<kRefine>(scratch.qualities, count, top);  // ties: lower index
    map_exactly(space, axis, n, top, found, scratch);
    evaluate_exactly(eval, top, found, scratch);
    // Best exact value first (ties: lower index), then the first admissible one.
    std::sort(top.begin(), top.begin() + found,
              [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    LevelBest best;
    for (int r = 0; r < found && top[static_cast<std::size_t>(r)].first > current; ++r) {
        const int i = top[static_cast<std::size_t>(r)].second;
        if constexpr (ConstrainedSpace<Space>) {
            if (!space.admissible(scratch.positions[static_cast<std::size_t>(i)])) continue;
        }
        return {i, top[static_cast<std::size_t>(r)].first, true};
    }
    return best;
}

/// Every candidate mapped and evaluated. Only candidates that beat the current
/// quality matter; without an admissible() check only the winner does.
template <CandidateSpace Space, VertexEvaluator Evaluator>
LevelBest best_of_level(const Space& space, Evaluator& eval, const LevelAxes<Space::dims>& axis, int n, double current,
                        SearchScratch& scratch) {
    const int count = static_cast<int>(scratch.positions.size());
    generate(space, axis, n, scratch.positions.data());
    eval.batch(scratch.positions.data(), count, scratch.qualities.data(), current, !ConstrainedSpace<Space>);
    int best = argmax(scratch.qualities, count);
    if constexpr (ConstrainedSpace<Space>) {
        // Asked lazily: only the winner, then the next best.
        while (scratch.qualities[static_cast<std::size_t>(best)] > current &&
               !space.admissible(scratch.positions[static_cast<std::size_t>(best)])) {
            scratch.qualities[static_cast<std::size_t>(best)] = -std::numeric_limits<double>::infinity();
            best = argmax(scratch.qualities, count);
        }
    }
    return {best, scratch.qualities[static_cast<std::size_t>(best)], ExactBatchEvaluator<Evaluator>};
}

/// Algorithm 1: the best of an n^D grid around the vertex, levels shrinking by
/// 2/(n-1); a winner on the grid's border re-centres it without shrinking.
template <CandidateSpace Space, VertexEvaluator Evaluator>
SearchResult<Space::dims> search_vertex(const Space& space, Evaluator& eval, const SearchParams& p,
                                        SearchScratch& scratch) {
    constexpr int D = Space::dims;
    int count = 1;
    for (int k = 0; k < D; ++k) count *= p.n;
    scratch.positions.resize(static_cast<std::size_t>(count));
    scratch.qualities.resize(static_cast<std::size_t>(count));

    SearchResult<D> result;
    result.start_quality = result.quality = eval.current();
    result.param = space.start();
    std::array<double, D> center = result.param, half = space.extent();
    for (int k = 0; k < D; ++k) half[k] *= p.scale;
    // Offsets (n-1-2i)/(n-1) of candidate i on an axis: symmetric around the centre.
    const std::vector<double>& unit = unit_offsets(p.n);
    int level = 0, recenters = 0;
    while (level <= p.depth) {
        LevelAxes<D> axis;
        for (int k = 0; k < D; ++k)
            for (int i = 0; i < p.n; ++i)
                axis[k][static_cast<std::size_t>(i)] = center[k] + half[k] * unit[static_cast<std::size_t>(i)];
        const LevelBest best = best_of_level(space, eval, axis, p.n, result.quality, scratch);
        // The winner is accepted only if it strictly improves in full precision.
        const double verified = best.index < 0 || !(best.value > -std::numeric_limits<double>::infinity()) ? result.quality
                                : best.exact ? best.value
                                             : eval.exact(scratch.positions[static_cast<std::size_t>(best.index)]);
        if (verified > result.quality) {
            result.improved = true;
            result.quality = verified;
            result.position = scratch.positions[static_cast<std::size_t>(best.index)];
            bool border = false;
            for (int k = D - 1, rest = best.index; k >= 0; --k, rest /= p.n) {
                const int i = rest % p.n;
                center[k] += half[k] * unit[static_cast<std::size_t>(i)];
                border = border || i == 0 || i == p.n - 1;
            }
            result.param = center;
            if (border && recenters < p.max_recenters) {  // Algorithm 1, lines 21-22: move, do not shrink
                ++recenters;
                continue;
            }
        }
        for (int k = 0; k < D; ++k) half[k] *= 2.0 / (p.n - 1);
        ++level;
    }
    return result;
}

}  // namespace dmo
