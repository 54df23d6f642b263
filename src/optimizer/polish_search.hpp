#pragma once
// The polish phase's search (polish_evaluator.hpp): its score is smooth, so
// a few steps of descent in the space's parameters (forward differences,
// then backtracking along the scaled gradient) replace the candidate grid at
// a fraction of its cost. A step is taken only if it strictly improves the
// score (and, on constrained spaces, stays admissible).
#include <array>
#include <cmath>
#include <limits>

#include "optimizer/search_policies.hpp"
#include "optimizer/vertex_search.hpp"

namespace dmo {

/// An evaluator whose score is smooth where it is finite: searched by descent.
template <class E>
concept DescentEvaluator = VertexEvaluator<E> && requires { requires E::kDescent; };

/// map() of params[0..m) into out (m <= 16): in one call where the space maps many points at once.
template <CandidateSpace Space>
void map_all(const Space& space, const typename Space::Param* params, int m, Vec3* out) {
    if constexpr (requires { space.map_many(params, m, out); }) space.map_many(params, m, out);
    else
        for (int i = 0; i < m; ++i) out[i] = space.map(params[i]);
}

template <CandidateSpace Space, DescentEvaluator Evaluator>
SearchResult<Space::dims> search_vertex(const Space& space, Evaluator& eval, const SearchParams&, SearchScratch&) {
    constexpr int D = Space::dims;
    constexpr double kNone = -std::numeric_limits<double>::infinity();
    constexpr int kSteps = 3;              // descent steps per update
    constexpr int kTries = 5;              // step lengths tried per step: kFirstStep, halved each time
    constexpr double kFirstStep = 0.2;     // of the one-ring extent
    constexpr double kDifference = 1e-4;   // of the extent: the difference step
    using Param = typename Space::Param;
    SearchResult<D> r;
    r.start_quality = r.quality = eval.current();
    if (!(r.quality > kNone)) return r;
    r.param = space.start();
    const Param extent = space.extent();
    const auto score = [&](const Vec3& x) {
        if constexpr (ConstrainedSpace<Space>)
            if (!space.admissible(x)) return kNone;
        return eval.at(x);
    };
    // The probes of a step are mapped together (one projector call on given surfaces).
    std::array<Param, 2 * D> probe{};
    std::array<Vec3, 2 * D> probe_x{};
    std::array<Param, kTries> tries{};
    std::array<Vec3, kTries> tries_x{};
    for (int step = 0; step < kSteps; ++step) {
        // Forward differences (the score here is known); backward where the step forward is refused.
        std::array<double, D> h{};
        for (int k = 0; k < D; ++k) {
            h[k] = kDifference * extent[k];
            probe[k] = probe[D + k] = r.param;
            probe[k][k] += h[k];
            probe[D + k][k] -= h[k];
        }
        map_all(space, probe.data(), 2 * D, probe_x.data());
        Param d{};
        double length2 = 0;
        for (int k = 0; k < D; ++k) {
            if (!(h[k] > 0)) continue;
            double slope = 0;
            if (const double sp = score(probe_x[k]); sp > kNone) slope = (sp - r.quality) / h[k];
            else if (const double sm = score(probe_x[D + k]); sm > kNone) slope = (r.quality - sm) / h[k];
            d[k] = slope * extent[k];  // in units of the extent
            length2 += d[k] * d[k];
        }
        if (!(length2 > 0)) break;
        const double inv = 1.0 / std::sqrt(length2);
        double t = kFirstStep;
        for (int i = 0; i < kTries; ++i, t *= 0.5) {
            tries[i] = r.param;
            for (int k = 0; k < D; ++k) tries[i][k] += t * extent[k] * d[k] * inv;
        }
        map_all(space, tries.data(), kTries, tries_x.data());
        // The longest step that improves (backtracking, evaluated in order).
        bool moved = false;
        for (int i = 0; i < kTries && !moved; ++i) {
            const double s = score(tries_x[i]);
            if (s > r.quality) {
                r.improved = moved = true;
                r.quality = s;
                r.param = tries[i];
                r.position = tries_x[i];
            }
        }
        if (!moved) break;
    }
    return r;
}

}  // namespace dmo
