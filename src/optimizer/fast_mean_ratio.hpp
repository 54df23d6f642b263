#pragma once
// Fast path for the default metric (mean ratio) on tetrahedra and planar
// triangles. Per vertex the incident elements are gathered once, relative to
// the vertex (better precision), in an algebraic form:
//   tet:      6V(y) = alpha - y.N (linear),   sum l^2 = 3|y|^2 - 2 y.S + K
//   triangle: 2A(y) = alpha - y.N (linear),   sum l^2 = 2|y|^2 - 2 y.S + K
// and candidates are compared by a strictly increasing function of the mean
// ratio with the same sign, so no roots are taken in the inner loop:
//   tet: q^3 ~ 6V|6V| / (sum l^2)^3,   triangle: q ~ 2A / sum l^2.
// Candidates of a level are screened in single precision as a structure-of-
// arrays batch (elements in the outer loop, candidates in the inner,
// vectorisable loop); the winner is verified in double before it is accepted,
// so the guarantees (strict improvement, no inversion) hold in double.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mesh/element_slot.hpp"
#include "mesh/topology.hpp"
#include "mesh/vec.hpp"
#include "optimizer/screening_batch.hpp"

namespace dmo {

template <ElementType Type>
class FastMeanRatioEvaluator : public ScreenedEvaluator<FastMeanRatioEvaluator<Type>> {
    static_assert(Type == ElementType::Tetrahedron || Type == ElementType::Triangle);
    using Base = ScreenedEvaluator<FastMeanRatioEvaluator<Type>>;
    using Base::batch_;
    using Base::inv_scale_;
    using Base::origin_;

    struct Element {  // double-precision form, used to verify the screened winner
        double alpha, nx, ny, nz, sx, sy, sz, k;
    };

public:
    static constexpr float kQuadratic = Type == ElementType::Tetrahedron ? 3.0f : 2.0f;  ///< sum l^2 = kQuadratic |y|^2 + ...

    /// `element_normals` is accepted for interface compatibility; the fast path
    /// serves tets and planar triangles, where one reference normal suffices.
    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        (void)element_normals;
        origin_ = points[v];
        elements_.clear();
        const int nodes = topology.nodes;
        for (std::int32_t e : topology.vertex_elements.row(v)) {
            const std::int32_t* el = &topology.elements[static_cast<std::size_t>(e) * nodes];
            const int slot = first_slot<Type == ElementType::Tetrahedron ? 4 : 3>(el, v);
            if constexpr (Type == ElementType::Tetrahedron) {
                // Even permutations bringing the vertex first keep the orientation.
                static constexpr int others[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
                const Vec3 a = points[el[others[slot][0]]] - origin_, b = points[el[others[slot][1]]] - origin_,
                           c = points[el[others[slot][2]]] - origin_;
                const Vec3 n = cross(b - a, c - a);  // 6V(y) = (a - y).n
                push(dot(a, n), n, a + b + c,
                     norm2(a) + norm2(b) + norm2(c) + norm2(b - a) + norm2(c - b) + norm2(a - c));
            } else {
                const Vec3 a = points[el[(slot + 1) % 3]] - origin_, b = points[el[(slot + 2) % 3]] - origin_;
                // 2A(y) = (a - y) x (b - y) . normal = (a x b).normal - y.((b - a) x normal)
                push(dot(cross(a, b), normal), cross(b - a, normal), a + b, norm2(a) + norm2(b) + norm2(b - a));
            }
        }
        build_screening_copy();
    }

    /// Comparable quality at the stored position (y = 0), in double.
    double current() const {
        double q = std::numeric_limits<double>::infinity();
        for (const Element& e : elements_) q = std::min(q, score(e.alpha, e.k));
        return q;
    }

    /// The metric value of a comparable score.
    double to_quality(double s) const { return to_mean_ratio(s); }

    /// Comparable quality at x, in double: verifies a screened candidate.
    double exact(const Vec3& x) const {
        double q;
        exact_many(&x, 1, &q);
        return q;
    }

    /// Running minima over the elements of candidates i0..i0+B-1 (worst
    /// elements first), stopping once all are below `floor`; false then.
    template <std::size_t B>
    bool minima(std::size_t i0, float floor, float* __restrict best) const {
        const float* __restrict yx = batch_.x.data() + i0;
        const float* __restrict yy = batch_.y.data() + i0;
        const float* __restrict yz = batch_.z.data() + i0;
        const float* __restrict y2 = batch_.r2.data() + i0;
        for (std::size_t i = 0; i < B; ++i) best[i] = std::numeric_limits<float>::infinity();
        const std::size_t m = elements_.size();
        for (std::size_t e = 0; e < m; ++e) {
            const float* g = &f_[8 * e];
            const float al = g[0], nx = g[1], ny = g[2], nz = g[3], sx = g[4], sy = g[5], sz = g[6], k = g[7];
#pragma omp simd
            for (std::size_t i = 0; i < B; ++i) {
                const float measure = al - (yx[i] * nx + yy[i] * ny + yz[i] * nz);
                const float sum_l2 = y2[i] - (yx[i] * sx + yy[i] * sy + yz[i] * sz) + k;
                const float value = score_f(measure, sum_l2);
                best[i] = value < best[i] ? value : best[i];  // branch-free select keeps the loop vectorisable
            }
            if (!any_alive<B>(best, floor)) return false;
        }
        return true;
    }

    /// Mean ratio from a comparable score (for reporting and tests).
    static double to_mean_ratio(double score_value);

    /// exact() of xs[0..m) into out[0..m) (m <= 16), vectorised across the points.
    void exact_many(const Vec3* xs, int m, double* out) const {
        double yx[16], yy[16], yz[16], y2[16];
        for (int i = 0; i < m; ++i) {
            yx[i] = xs[i][0] - origin_[0], yy[i] = xs[i][1] - origin_[1], yz[i] = xs[i][2] - origin_[2];
            y2[i] = static_cast<double>(kQuadratic) * (yx[i] * yx[i] + yy[i] * yy[i] + yz[i] * yz[i]);
            out[i] = std::numeric_limits<double>::infinity();
        }
        for (const Element& e : elements_) {
#pragma omp simd
            for (int i = 0; i < m; ++i) {
                const double measure = e.alpha - (yx[i] * e.nx + yy[i] * e.ny + yz[i] * e.nz);
                const double sum_l2 = y2[i] - 2.0 * (yx[i] * e.sx + yy[i] * e.sy + yz[i] * e.sz) + e.k;
                const double value = score(measure, sum_l2);
                out[i] = value < out[i] ? value : out[i];
            }
        }
    }

private:
    static double score(double measure, double sum_l2) {
        if constexpr (Type == ElementType::Tetrahedron) {
            return measure * std::fabs(measure) / (sum_l2 * sum_l2 * sum_l2);
        } else {
            return measure / sum_l2;
        }
    }
    static float score_f(float measure, float sum_l2) {
        if constexpr (Type == ElementType::Tetrahedron) {
            return measure * std::fabs(measure) / (sum_l2 * sum_l2 * sum_l2);
        } else {
            return measure / sum_l2;
        }
    }
    void push(double alpha, const Vec3& n, const Vec3& s, double k) {
        elements_.push_back({alpha, n[0], n[1], n[2], s[0], s[1], s[2], k});
    }
    // Single-precision copy scaled by the one-ring size, so that values are
    // O(1) whatever the mesh units (no float underflow of (sum l^2)^3).
    void build_screening_copy() {
        inv_scale_ = inverse_ring_scale(elements_);
        const double scale = 1.0 / inv_scale_;
        const double s2 = inv_scale_ * inv_scale_;
        const double measure_scale = Type == ElementType::Tetrahedron ? s2 * inv_scale_ : s2;
        f_.resize(8 * elements_.size());
        // Worst first (the minimum does not depend on the order).
        worst_first(elements_, [](const Element& e) { return score(e.alpha, e.k); }, order_);
        for (std::size_t i = 0; i < elements_.size(); ++i) {
            const Element& e = elements_[worst_first_index(order_[i])];
            float* f = &f_[8 * i];
            f[0] = static_cast<float>(e.alpha * measure_scale);
            f[1] = static_cast<float>(e.nx * measure_scale * scale);
            f[2] = static_cast<float>(e.ny * measure_scale * scale);
            f[3] = static_cast<float>(e.nz * measure_scale * scale);
            f[4] = static_cast<float>(2.0 * e.sx * inv_scale_);
            f[5] = static_cast<float>(2.0 * e.sy * inv_scale_);
            f[6] = static_cast<float>(2.0 * e.sz * inv_scale_);
            f[7] = static_cast<float>(e.k * s2);
        }
    }

    std::vector<Element> elements_;
    std::vector<float> f_;
    std::vector<std::uint64_t> order_;
};

template <>
inline double FastMeanRatioEvaluator<ElementType::Tetrahedron>::to_mean_ratio(double s) {
    return std::cbrt(432.0 * s);  // q^3 = 432 * 6V|6V| / (sum l^2)^3
}
template <>
inline double FastMeanRatioEvaluator<ElementType::Triangle>::to_mean_ratio(double s) {
    return 2.0 * 1.7320508075688772 * s;  // q = 4 sqrt(3) A / sum l^2 = 2 sqrt(3) (2A) / sum l^2
}

}  // namespace dmo
