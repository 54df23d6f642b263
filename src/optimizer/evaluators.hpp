#pragma once
// Vertex-quality evaluators: the quality of a vertex at a candidate position
// is the minimum quality of its incident elements with the vertex moved there.
#include <algorithm>
#include <limits>
#include <span>
#include <vector>

#include "dmo/metrics.hpp"
#include "mesh/topology.hpp"

namespace dmo {

/// Works with any built-in metric or user callable: copies each incident
/// element, substitutes the candidate, and calls the metric on it. Elements
/// are visited worst first (at the vertex's stored position), and a candidate
/// stops as soon as one of them is below the value it must beat: most
/// candidates are rejected by their first element.
class GeneralEvaluator {
public:
    GeneralEvaluator(ElementType type, Metric metric, const UserMetric* user) : type_(type), metric_(metric), user_(user) {
        nodes_ = nodes_per_element(type);
    }

    /// Gathers the incident elements of `v` from `topology` at the current `points`.
    /// 2D elements are measured along `normal`, or, when `element_normals` is
    /// given (surface meshes), along each element's own input normal.
    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        current_ = points[v];
        pts_.clear();
        slot_.clear();
        normals_.clear();
        for (std::int32_t e : topology.vertex_elements.row(v)) {
            normals_.push_back(element_normals ? (*element_normals)[static_cast<std::size_t>(e)] : normal);
            const std::int32_t* nodes = &topology.elements[static_cast<std::size_t>(e) * nodes_];
            for (int j = 0; j < nodes_; ++j) {
                pts_.push_back(points[nodes[j]]);
                if (nodes[j] == v) slot_.push_back(j);
            }
        }
        order_.resize(slot_.size());
        std::vector<double>& start = start_;
        start.resize(slot_.size());
        for (std::size_t e = 0; e < slot_.size(); ++e) order_[e] = e, start[e] = element_at(e, current_);
        std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return start[a] < start[b]; });
    }

    /// The vertex quality at x; stops at the first element at or below `beat`
    /// (then the value returned is at or below it too).
    double at(const Vec3& x, double beat = -std::numeric_limits<double>::infinity()) const {
        double q = std::numeric_limits<double>::infinity();
        for (std::size_t e : order_) {
            q = std::min(q, element_at(e, x));
            if (q <= beat) break;  // NaN compares false: evaluated on
        }
        return q;
    }

    double current() const { return at(current_); }
    /// The metric value of a comparable score.
    double to_quality(double s) const { return s; }
    double exact(const Vec3& x) { return at(x); }
    /// A candidate below `floor`, or (with `only_best`) not above an earlier
    /// one, is reported with a value at or below that bound; the others, the
    /// winner among them, exactly, so a winner need not be evaluated again.
    static constexpr bool kExactBatch = true;
    void batch(const Vec3* xs, int count, double* out, double floor = -std::numeric_limits<double>::infinity(),
               bool only_best = false) const {
        double beat = floor;
        for (int i = 0; i < count; ++i) {
            out[i] = at(xs[i], beat);
            if (only_best && out[i] > beat) beat = out[i];
        }
    }

private:
    double element_at(std::size_t e, const Vec3& x) const {
        Vec3 p[4];
        std::copy_n(&pts_[e * static_cast<std::size_t>(nodes_)], nodes_, p);
        p[slot_[e]] = x;
        const std::span<const Vec3> view(p, static_cast<std::size_t>(nodes_));
        const Vec3& n = normals_[e];
        return user_ && *user_ ? (*user_)(type_, view, n) : element_quality(metric_, type_, view, n);
    }

    ElementType type_;
    Metric metric_;
    const UserMetric* user_;
    int nodes_ = 3;
    std::vector<Vec3> normals_;  ///< per gathered element
    Vec3 current_{};
    std::vector<Vec3> pts_;
    std::vector<int> slot_;
    std::vector<std::size_t> order_;  ///< elements, worst at the stored position first
    std::vector<double> start_;
};

}  // namespace dmo
