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
// Both measure each term by its score s (q^3 for volume terms, q for 2D ones)
// against a floor in the same form; PolishScore holds what they share.
#include <algorithm>
#include <limits>
#include <vector>

#include "optimizer/evaluators.hpp"
#include "optimizer/fast_mean_ratio.hpp"

namespace dmo {

/// The polish score and the evaluator interface around it; `Derived` fills
/// per-term scores and floors (`scores(x, out)`, after `set_floors`).
template <class Derived>
class PolishScore {
public:
    /// The protected level (the mesh's 1st percentile at the start of the polish).
    void set_level(double level) { level_ = level; }

    /// -sum(1 / s) over the terms at x; -infinity when a term falls below its floor or is not positive.
    double at(const Vec3& x, double = -std::numeric_limits<double>::infinity()) const {
        values_.resize(floor_.size());
        static_cast<const Derived&>(*this).scores(x, values_.data());
        double sum = 0;
        for (std::size_t i = 0; i < floor_.size(); ++i) {
            if (!(values_[i] >= floor_[i]) || !(values_[i] > 0)) return -std::numeric_limits<double>::infinity();
            sum += 1.0 / values_[i];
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

protected:
    /// Floors at the stored position: each term's score, capped at the level's (cubed for volume terms).
    void set_floors(const Vec3& x, std::size_t terms, const auto& is_volume) {
        current_ = x;
        floor_.resize(terms);
        static_cast<const Derived&>(*this).scores(x, floor_.data());
        for (std::size_t i = 0; i < terms; ++i) floor_[i] = std::min(floor_[i], is_volume(i) ? level_ * level_ * level_ : level_);
    }

private:
    Vec3 current_{};
    double level_ = -std::numeric_limits<double>::infinity();
    std::vector<double> floor_;            ///< per term: min(its score at gather, the level's)
    mutable std::vector<double> values_;   ///< per-call buffer (each thread has its own evaluator)
};

/// Any metric: the incident elements' qualities through the metric's functions.
class PolishEvaluator : public PolishScore<PolishEvaluator> {
public:
    PolishEvaluator(Metric metric, const UserMetric* user) : metric_(metric), user_(user) {}

    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        elements_.gather(topology, points, v, normal, element_normals);
        set_floors(points[v], elements_.size(), [&](std::size_t e) { return volume(e); });
    }

    void scores(const Vec3& x, double* out) const {
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            const double q = elements_.quality(e, x, metric_, user_);
            out[e] = volume(e) ? q * q * q : q;
        }
    }

private:
    bool volume(std::size_t e) const { return topological_dimension(elements_.type(e)) == 3; }
    Metric metric_;
    const UserMetric* user_;
    IncidentElements elements_;
};

/// The default metric from MeanRatioTerms: no copies of the elements, no roots.
template <int Dim, bool Corners>
class FastPolishEvaluator : public PolishScore<FastPolishEvaluator<Dim, Corners>> {
public:
    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        terms_.gather(topology, points, v, normal, element_normals);
        this->set_floors(points[v], terms_.term_count(), [](std::size_t) { return Dim == 3; });
    }

    void scores(const Vec3& x, double* out) const { terms_.term_qualities(x, out); }

private:
    MeanRatioTerms<Dim, Corners> terms_;
};

}  // namespace dmo
