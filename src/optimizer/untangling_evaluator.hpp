#pragma once
// The untangling objective, for vertices with an inverted incident element.
//
// The signed quality metrics tend to 0 from below as an inverted element is
// stretched into a needle, so maximising the minimum quality of a tangled
// vertex rewards sending it far away. Instead, a tangled vertex is scored
// lexicographically (one double, larger is better):
//   1. fewer inverted incident elements (quality <= 0),
//   2. then the larger smallest signed volume (tets) or area (2D elements,
//      along their reference normal), divided by the ideal element's of the
//      vertex's *input* edge length and squashed into (0, 1): bounded, and
//      maximal when the worst element is valid and large (Freitag and
//      Plassmann's max-min volume untangling),
// among candidates that keep every element at or above the mesh's current
// minimum quality: the minimum never decreases and the number of inverted
// elements never rises. (A floor at the vertex's own quality instead blocks
// most untangling moves in dense tangles: fixing one element then makes
// another inverted one a little worse.)
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "dmo/metrics.hpp"
#include "mesh/topology.hpp"
#include "mesh/vec.hpp"

namespace dmo {

/// Signed volume (tets) or area along `n` (triangles; quads: the smallest
/// corner triangle), divided by the ideal element's of edge length `h`.
inline double relative_signed_size(ElementType type, const Vec3* p, const Vec3& n, double h) {
    if (type == ElementType::Tetrahedron) {
        const double v = dot(cross(p[1] - p[0], p[2] - p[0]), p[3] - p[0]) / 6.0;
        return v / (h * h * h / (6.0 * std::sqrt(2.0)));
    }
    const double ideal = h * h * (type == ElementType::Quad ? 0.5 : std::sqrt(3.0) / 4.0);
    if (type == ElementType::Triangle) return 0.5 * dot(cross(p[1] - p[0], p[2] - p[0]), n) / ideal;
    double lo = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
        lo = std::min(lo, 0.5 * dot(cross(p[(i + 1) % 4] - p[i], p[(i + 3) % 4] - p[i]), n));
    return lo / ideal;
}

/// `Region`: where a vertex may go (contains(x)); candidates outside score -infinity.
template <class Region>
class UntanglingEvaluator {
public:
    UntanglingEvaluator(ElementType type, Metric metric, const UserMetric* user, const std::vector<double>* input_length,
                        const Region* region)
        : type_(type), metric_(metric), user_(user), input_length_(input_length), region_(region), nodes_(nodes_per_element(type)) {}

    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        current_ = points[v];
        h_ = (*input_length_)[static_cast<std::size_t>(v)];
        pts_.clear();
        slot_.clear();
        normals_.clear();
        for (std::int32_t e : topology.vertex_elements.row(v)) {
            normals_.push_back(element_normals ? (*element_normals)[static_cast<std::size_t>(e)] : normal);
            const std::int32_t* nodes = &topology.elements[static_cast<std::size_t>(e) * static_cast<std::size_t>(nodes_)];
            for (int j = 0; j < nodes_; ++j) {
                pts_.push_back(points[nodes[j]]);
                if (nodes[j] == v) slot_.push_back(j);
            }
        }
    }

    /// Inverted elements of the gathered vertex at its stored position.
    int inverted_here() const {
        double q = 0;
        return inverted_count(current_, q);
    }

    /// The mesh's minimum quality: no candidate may make an element worse than it.
    void set_floor(double floor) { floor_ = floor; }

    double current() { return exact(current_); }
    double exact(const Vec3& x) {
        if (!region_->contains(x)) return -std::numeric_limits<double>::infinity();
        double q = 0;
        const double s = score(x, &q);
        return q < floor_ ? -std::numeric_limits<double>::infinity() : s;
    }
    /// Scores are not metric values: min_improvement and the focus band do not apply to them.
    double to_quality(double s) const { return s; }
    static constexpr bool kExactBatch = true;
    void batch(const Vec3* xs, int count, double* out, double /*floor*/ = 0, bool /*only_best*/ = false) {
        for (int i = 0; i < count; ++i) out[i] = exact(xs[i]);
    }

private:
    // The lexicographic score at x, and the vertex quality there.
    double score(const Vec3& x, double* quality) const {
        double size = 0;
        const int inverted = inverted_count(x, *quality, &size);
        if (std::isnan(size)) return -std::numeric_limits<double>::infinity();
        const double squashed = std::isinf(size) ? (size > 0 ? 1.0 : -1.0) : size / (1.0 + std::abs(size));
        return -static_cast<double>(inverted) + 0.5 + 0.49 * squashed;
    }

    // Inverted elements with the vertex at x; their minimum quality, and (with `size`) their smallest relative size.
    int inverted_count(const Vec3& x, double& quality, double* size = nullptr) const {
        double q = std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
        int inverted = 0;
        for (std::size_t e = 0; e < slot_.size(); ++e) {
            Vec3 p[4];
            std::copy_n(&pts_[e * static_cast<std::size_t>(nodes_)], nodes_, p);
            p[slot_[e]] = x;
            const std::span<const Vec3> view(p, static_cast<std::size_t>(nodes_));
            const double qe = user_ && *user_ ? (*user_)(type_, view, normals_[e]) : element_quality(metric_, type_, view, normals_[e]);
            q = std::min(q, qe);
            inverted += !(qe > 0);
            if (size) lo = std::min(lo, relative_signed_size(type_, p, normals_[e], h_));
        }
        quality = std::isnan(q) ? -std::numeric_limits<double>::infinity() : q;
        if (size) *size = lo;
        return inverted;
    }

    ElementType type_;
    Metric metric_;
    const UserMetric* user_;
    const std::vector<double>* input_length_;
    const Region* region_;
    int nodes_;
    double h_ = 1, floor_ = -std::numeric_limits<double>::infinity();
    Vec3 current_{};
    std::vector<Vec3> pts_, normals_;
    std::vector<int> slot_;
};

}  // namespace dmo
