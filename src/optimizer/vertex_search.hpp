#pragma once
// Algorithm 1 of the paper for one vertex, written once for every candidate
// space and evaluator (both compile-time policies).
//
// The evaluator provides
//   double current() ;                                      quality at the vertex's stored position
//   void batch(const Vec3* xs, int count, double* out,     vertex quality at each candidate (may be screened
//              double floor, bool only_best) ;             at lower precision); a candidate below `floor`, or
//                                                           with `only_best` below an earlier candidate, may
//                                                           be reported with any value below that bound
//   double exact(const Vec3& x) ;                          vertex quality at x at full precision
// and may declare `static constexpr bool kExactBatch = true` when batch()
// values are already exact() values (then a winner is not evaluated again);
// and a space may provide `bool admissible(const Vec3&) const`: a screened
// winner that is not admissible is dropped for the next best.
#include <algorithm>
#include <array>
#include <utility>
#include <limits>
#include <vector>

#include "dmo/mesh.hpp"
#include "dmo/options.hpp"
#include "optimizer/screening_batch.hpp"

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

template <class Space, class Evaluator>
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
    std::vector<double>& unit = unit_offsets(p.n);
    int level = 0, recenters = 0;
    while (level <= p.depth) {
        // Per-axis coordinates first, then all combinations (last axis fastest):
        // no divisions per candidate, and the innermost loop is a plain sweep.
        std::array<std::array<double, 64>, D> axis;  // only the first n are used: not zeroed (a memset per level)
        for (int k = 0; k < D; ++k)
            for (int i = 0; i < p.n; ++i)
                axis[k][static_cast<std::size_t>(i)] = center[k] + half[k] * unit[static_cast<std::size_t>(i)];
        constexpr bool constrained = requires(const Space& s, const Vec3& x) { s.admissible(x); };
        int best = -1;
        double screened = -std::numeric_limits<double>::infinity();
        bool screened_exactly = false;  // `screened` is already the full-precision value
        if constexpr (!constrained && requires(const Space& s, Evaluator& e, const GridOffsets<D>& o) {
                          s.axis(0);
                          e.template grid_best<D>(s.origin, o, 1, 0.0);
                      }) {
            // Affine space and a fast evaluator: the evaluator generates the
            // grid itself and returns only the winner at or above the current
            // quality; only that candidate is mapped in double.
            GridOffsets<D> offsets;
            for (int k = 0; k < D; ++k) {
                const Vec3 a = space.axis(k);
                for (int i = 0; i < p.n; ++i)
                    offsets[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = axis[k][static_cast<std::size_t>(i)] * a;
            }
            const ScreenedWinner w = eval.template grid_best<D>(space.origin, offsets, p.n, result.quality);
            best = w.index;
            if (best >= 0) {
                scratch.positions[static_cast<std::size_t>(best)] = space.map(params_of(axis, best, p.n, space));
                screened = static_cast<double>(w.value);
            }
        } else if constexpr (requires(const Space& s, const typename Space::Param& xi) { s.map_screen(xi); }) {
            // Spaces whose exact map is costly (the blended surface estimate)
            // screen all candidates on a cheap approximation of it, then map the
            // best few exactly and judge those in full precision.
            if constexpr (requires { space.map_screen_grid(axis, p.n, scratch.positions.data()); })
                space.map_screen_grid(axis, p.n, scratch.positions.data());
            else
                generate(space, axis, p.n, scratch.positions.data(), true);
            eval.batch(scratch.positions.data(), count, scratch.qualities.data(), -std::numeric_limits<double>::infinity(), false);
            constexpr int kRefine = 8;
            std::array<std::pair<double, int>, kRefine> top{};
            // The kRefine best screened candidates (ties: lower index) in one pass.
            const int found = best_few<kRefine>(scratch.qualities, count, top);
            if constexpr (requires(const typename Space::Param* xi, Vec3* out) { space.map_many(xi, 1, out); }) {
                // All exact maps of the level at once (they share the blend set).
                std::array<typename Space::Param, kRefine> params;
                std::array<Vec3, kRefine> mapped;
                for (int r = 0; r < found; ++r) params[static_cast<std::size_t>(r)] = params_of(axis, top[static_cast<std::size_t>(r)].second, p.n, space);
                space.map_many(params.data(), found, mapped.data());
                for (int r = 0; r < found; ++r)
                    scratch.positions[static_cast<std::size_t>(top[static_cast<std::size_t>(r)].second)] = mapped[static_cast<std::size_t>(r)];
            } else {
                for (int r = 0; r < found; ++r) {
                    const int i = top[static_cast<std::size_t>(r)].second;
                    scratch.positions[static_cast<std::size_t>(i)] = space.map(params_of(axis, i, p.n, space));
                }
            }
            if constexpr (requires(const Vec3* xs, double* out) { eval.exact_many(xs, 1, out); }) {
                std::array<Vec3, kRefine> xs;
                std::array<double, kRefine> exact;
                for (int r = 0; r < found; ++r) xs[static_cast<std::size_t>(r)] = scratch.positions[static_cast<std::size_t>(top[static_cast<std::size_t>(r)].second)];
                eval.exact_many(xs.data(), found, exact.data());
                for (int r = 0; r < found; ++r) top[static_cast<std::size_t>(r)].first = exact[static_cast<std::size_t>(r)];
            } else {
                for (int r = 0; r < found; ++r)
                    top[static_cast<std::size_t>(r)].first = eval.exact(scratch.positions[static_cast<std::size_t>(top[static_cast<std::size_t>(r)].second)]);
            }
            // Best exact value first (ties: lower index), then the first admissible one.
            std::sort(top.begin(), top.begin() + found,
                      [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
            for (int r = 0; r < found && top[static_cast<std::size_t>(r)].first > result.quality; ++r) {
                const int i = top[static_cast<std::size_t>(r)].second;
                if constexpr (constrained) {
                    if (!space.admissible(scratch.positions[static_cast<std::size_t>(i)])) continue;
                }
                best = i;
                screened = top[static_cast<std::size_t>(r)].first;
                screened_exactly = true;
                break;
            }
        } else {
            generate(space, axis, p.n, scratch.positions.data());
            // Only candidates that beat the current quality matter; without an
            // admissible() check only the winner does (no next best is needed).
            eval.batch(scratch.positions.data(), count, scratch.qualities.data(), result.quality, !constrained);
            best = argmax(scratch.qualities, count);
            if constexpr (constrained) {
                // Spaces that constrain where a vertex may go (e.g. near the input
                // surface) are asked lazily: only the winner, then the next best.
                while (scratch.qualities[static_cast<std::size_t>(best)] > result.quality &&
                       !space.admissible(scratch.positions[static_cast<std::size_t>(best)])) {
                    scratch.qualities[static_cast<std::size_t>(best)] = -std::numeric_limits<double>::infinity();
                    best = argmax(scratch.qualities, count);
                }
            }
            screened = scratch.qualities[static_cast<std::size_t>(best)];
            if constexpr (requires { Evaluator::kExactBatch; }) screened_exactly = Evaluator::kExactBatch;
        }
        // The screened winner is accepted only if it strictly improves in full precision.
        const double verified = best < 0 || !(screened > -std::numeric_limits<double>::infinity()) ? result.quality
                                : screened_exactly ? screened
                                                   : eval.exact(scratch.positions[static_cast<std::size_t>(best)]);
        if (verified > result.quality) {
            result.improved = true;
            result.quality = verified;
            result.position = scratch.positions[static_cast<std::size_t>(best)];
            bool border = false;
            int rest = best;
            for (int k = D - 1; k >= 0; --k) {
                const int i = rest % p.n;
                rest /= p.n;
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
