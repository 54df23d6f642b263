#pragma once
// The polish phase's evaluator: after the max-min sweeps, each vertex moves
// to raise the whole distribution of its elements, not only their minimum.
// A candidate scores -sum(1 / q_e^d) over the incident elements (d = 3 for
// volume elements, 1 for 2D ones: for the mean ratio, q^3 and q are the fast
// path's root-free forms; it rewards raising every element and penalises the
// poor ones most), and is refused
// when an incident element would fall below min(its current quality, the
// protected level): elements below that level never get worse and no element
// falls below it, so the minimum and every percentile below the level stay.
// PolishEvaluator works with any metric; FastPolishEvaluator reads the mean
// ratio from the fast path's algebraic terms (one per simplex or corner).
#include <algorithm>
#include <limits>
#include <vector>

#include "optimizer/evaluators.hpp"
#include "optimizer/fast_mean_ratio.hpp"

namespace dmo {

class PolishEvaluator {
public:
    PolishEvaluator(Metric metric, const UserMetric* user) : metric_(metric), user_(user) {}
    /// The protected level (the mesh's 1st percentile at the start of the polish).
    void set_level(double level) { level_ = level; }

    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        current_ = points[v];
        elements_.gather(topology, points, v, normal, element_normals);
        order_.resize(elements_.size());
        start_.resize(elements_.size());
        floor_.resize(elements_.size());
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            order_[e] = e;
            start_[e] = elements_.quality(e, current_, metric_, user_);
            floor_[e] = std::min(start_[e], level_);
        }
        // Worst first: a candidate that pushes one of them below the floor is refused early.
        std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return start_[a] < start_[b]; });
    }

    /// The score at x (-infinity when an element falls below the floor or is not positive).
    double at(const Vec3& x, double = -std::numeric_limits<double>::infinity()) const {
        double sum = 0;
        for (std::size_t e : order_) {
            const double q = elements_.quality(e, x, metric_, user_);
            if (!(q >= floor_[e]) || !(q > 0)) return -std::numeric_limits<double>::infinity();
            sum += topological_dimension(elements_.type(e)) == 3 ? 1.0 / (q * q * q) : 1.0 / q;
        }
        return -sum;
    }

    double current() const { return at(current_); }
    double to_quality(double s) const { return s; }
    double exact(const Vec3& x) { return at(x); }
    static constexpr bool kExactBatch = true;
    static constexpr bool kDescent = true;  ///< a smooth score: searched by descent (polish_search.hpp)
    void batch(const Vec3* xs, int count, double* out, double = -std::numeric_limits<double>::infinity(), bool = false) const {
        for (int i = 0; i < count; ++i) out[i] = at(xs[i]);
    }

private:
    Metric metric_;
    const UserMetric* user_;
    IncidentElements elements_;
    Vec3 current_{};
    double level_ = -std::numeric_limits<double>::infinity();
    std::vector<double> floor_;  ///< per incident element: min(its quality at gather, level_)
    std::vector<std::size_t> order_;
    std::vector<double> start_;
};

/// The same score for the default metric from MeanRatioTerms (no copies of
/// the elements, no roots but one cube root per volume term).
template <int Dim, bool Corners>
class FastPolishEvaluator {
public:
    void set_level(double level) { level_ = level; }

    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        current_ = points[v];
        terms_.gather(topology, points, v, normal, element_normals);
        floor_.resize(terms_.term_count());
        q_.resize(terms_.term_count());
        terms_.term_qualities(current_, floor_.data());
        const double level = Dim == 3 ? level_ * level_ * level_ : level_;  // as a score
        for (double& f : floor_) f = std::min(f, level);
    }

    double at(const Vec3& x, double = -std::numeric_limits<double>::infinity()) const {
        terms_.term_qualities(x, q_.data());
        double sum = 0;
        for (std::size_t i = 0; i < q_.size(); ++i) {
            if (!(q_[i] >= floor_[i]) || !(q_[i] > 0)) return -std::numeric_limits<double>::infinity();
            sum += 1.0 / q_[i];
        }
        return -sum;
    }

    double current() const { return at(current_); }
    double to_quality(double s) const { return s; }
    double exact(const Vec3& x) { return at(x); }
    static constexpr bool kExactBatch = true;
    static constexpr bool kDescent = true;
    void batch(const Vec3* xs, int count, double* out, double = -std::numeric_limits<double>::infinity(), bool = false) const {
        for (int i = 0; i < count; ++i) out[i] = at(xs[i]);
    }

private:
    MeanRatioTerms<Dim, Corners> terms_;
    Vec3 current_{};
    double level_ = -std::numeric_limits<double>::infinity();
    std::vector<double> floor_;
    mutable std::vector<double> q_;  ///< per-call buffer (each thread has its own evaluator)
};

}  // namespace dmo
