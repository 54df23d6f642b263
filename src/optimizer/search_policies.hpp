#pragma once
// The policy interfaces of the vertex search (Algorithm 1), as concepts: a
// candidate space says where a vertex may be, an evaluator what a position is
// worth. search_vertex() picks its per-level strategy from what they provide.
#include <array>
#include <concepts>

#include "dmo/mesh.hpp"
#include "optimizer/screening_batch.hpp"

namespace dmo {

/// Where a vertex may be: a D-dimensional parameter mapped to a position.
/// `extent()` is the one-ring extent per axis (the grid half-extent is a
/// fraction of it); every mapped candidate already lies where the vertex may
/// go (nothing is projected after the move).
template <class S>
concept CandidateSpace = requires(const S& s, const typename S::Param& xi) {
    { S::dims } -> std::convertible_to<int>;
    { s.start() } -> std::same_as<typename S::Param>;
    { s.extent() } -> std::same_as<typename S::Param>;
    { s.map(xi) } -> std::same_as<Vec3>;
};

/// map(xi) = origin + sum_k xi[k] * axis(k): a fast evaluator may generate the grid itself.
template <class S>
concept AffineSpace = CandidateSpace<S> && requires(const S& s) {
    { s.origin } -> std::convertible_to<Vec3>;
    { s.axis(0) } -> std::same_as<Vec3>;
};

/// A space that also bounds where a vertex may go (e.g. near the input
/// surface): a winner that is not admissible is dropped for the next best.
template <class S>
concept ConstrainedSpace = CandidateSpace<S> && requires(const S& s, const Vec3& x) {
    { s.admissible(x) } -> std::same_as<bool>;
};

/// A space whose exact map is costly: candidates are screened on a cheap
/// approximation (`map_screen`), and only the best few are mapped exactly.
template <class S>
concept ScreenedSpace = CandidateSpace<S> && requires(const S& s, const typename S::Param& xi) {
    { s.map_screen(xi) } -> std::same_as<Vec3>;
};

/// The quality of a vertex at candidate positions (the minimum over its
/// elements). `batch` may report a candidate below `floor`, or with
/// `only_best` one not above an earlier candidate, with any value below that
/// bound, and may screen at lower precision; `exact` is full precision.
template <class E>
concept VertexEvaluator = requires(E& e, const Vec3& x, const Vec3* xs, double* out) {
    { e.current() } -> std::convertible_to<double>;
    { e.exact(x) } -> std::convertible_to<double>;
    e.batch(xs, 1, out, 0.0, false);
};

/// An evaluator whose batch values are already exact (a winner is not evaluated again).
template <class E>
concept ExactBatchEvaluator = VertexEvaluator<E> && requires { requires E::kExactBatch; };

/// An evaluator that generates an affine grid itself and returns only the
/// winner at or above `floor` (single-precision screening, then exact).
template <class E, int D>
concept GridEvaluator = VertexEvaluator<E> && requires(E& e, const Vec3& origin, const GridOffsets<D>& offsets) {
    { e.template grid_best<D>(origin, offsets, 1, 0.0) } -> std::same_as<ScreenedWinner>;
};

}  // namespace dmo
