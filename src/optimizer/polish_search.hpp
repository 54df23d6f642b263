#pragma once
// The polish phase's search (polish_evaluator.hpp): its score is smooth, so
// a few steps of descent in the space's parameters (forward differences,
// then backtracking along the scaled gradient) replace the candidate grid at
// a fraction of its cost. A step is taken only if it strictly improves the
// score (and, on constrained spaces, stays admissible).
#include <cmath>
#include <limits>

#include "optimizer/search_policies.hpp"
#include "optimizer/vertex_search.hpp"

namespace dmo {

/// An evaluator whose score is smooth where it is finite: searched by descent.
template <class E>
concept DescentEvaluator = VertexEvaluator<E> && requires { requires E::kDescent; };

template <CandidateSpace Space, DescentEvaluator Evaluator>
SearchResult<Space::dims> search_vertex(const Space& space, Evaluator& eval, const SearchParams&, SearchScratch&) {
    constexpr int D = Space::dims;
    constexpr double kNone = -std::numeric_limits<double>::infinity();
    constexpr int kSteps = 3;              // descent steps per update
    constexpr double kFirstStep = 0.2;     // of the one-ring extent, halved up to five times
    constexpr double kDifference = 1e-4;   // of the extent: the difference step
    SearchResult<D> r;
    r.start_quality = r.quality = eval.current();
    if (!(r.quality > kNone)) return r;
    r.param = space.start();
    const typename Space::Param extent = space.extent();
    const auto score = [&](const typename Space::Param& xi, Vec3& x) {
        x = space.map(xi);
        if constexpr (ConstrainedSpace<Space>)
            if (!space.admissible(x)) return kNone;
        return eval.at(x);
    };
    Vec3 x{};
    for (int step = 0; step < kSteps; ++step) {
        typename Space::Param d{};
        double length2 = 0;
        for (int k = 0; k < D; ++k) {
            const double h = kDifference * extent[k];
            if (!(h > 0)) continue;
            // Forward differences (the score here is known); backward where the step forward is refused.
            typename Space::Param probe = r.param;
            probe[k] += h;
            double slope = 0;
            if (const double sp = score(probe, x); sp > kNone) {
                slope = (sp - r.quality) / h;
            } else {
                probe[k] -= 2 * h;
                if (const double sm = score(probe, x); sm > kNone) slope = (r.quality - sm) / h;
            }
            d[k] = slope * extent[k];  // in units of the extent
            length2 += d[k] * d[k];
        }
        if (!(length2 > 0)) break;
        const double inv = 1.0 / std::sqrt(length2);
        bool moved = false;
        for (double t = kFirstStep; t > kFirstStep / 40; t *= 0.5) {
            typename Space::Param xi = r.param;
            for (int k = 0; k < D; ++k) xi[k] += t * extent[k] * d[k] * inv;
            const double s = score(xi, x);
            if (s > r.quality) {
                r.improved = true;
                r.quality = s;
                r.param = xi;
                r.position = x;
                moved = true;
                break;
            }
        }
        if (!moved) break;
    }
    return r;
}

}  // namespace dmo
