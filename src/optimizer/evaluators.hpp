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
/// element, substitutes the candidate, and calls the metric on it.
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
    }

    double at(const Vec3& x) {
        double q = std::numeric_limits<double>::infinity();
        const std::size_t count = slot_.size();
        for (std::size_t e = 0; e < count; ++e) {
            Vec3 p[4];
            std::copy_n(&pts_[e * nodes_], nodes_, p);
            p[slot_[e]] = x;
            const std::span<const Vec3> view(p, static_cast<std::size_t>(nodes_));
            const Vec3& n = normals_[e];
            q = std::min(q, user_ && *user_ ? (*user_)(type_, view, n) : element_quality(metric_, type_, view, n));
        }
        return q;
    }

    double current() { return at(current_); }
    /// The metric value of a comparable score.
    double to_quality(double s) const { return s; }
    double exact(const Vec3& x) { return at(x); }
    /// Exact values for every candidate (the floor is not used: the general
    /// path is the reference), so a winner need not be evaluated again.
    static constexpr bool kExactBatch = true;
    void batch(const Vec3* xs, int count, double* out, double /*floor*/ = 0, bool /*only_best*/ = false) {
        for (int i = 0; i < count; ++i) out[i] = at(xs[i]);
    }

private:
    ElementType type_;
    Metric metric_;
    const UserMetric* user_;
    int nodes_ = 3;
    std::vector<Vec3> normals_;  ///< per gathered element
    Vec3 current_{};
    std::vector<Vec3> pts_;
    std::vector<int> slot_;
};

}  // namespace dmo
