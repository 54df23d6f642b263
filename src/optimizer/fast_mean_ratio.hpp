#pragma once
// Fast path for the default metric (mean ratio) on tetrahedra and planar
// triangles. Per vertex the incident elements are gathered once, relative to
// the vertex (better precision), in an algebraic form:
//   tet:      6V(y) = alpha - y.N (linear),   sum l^2 = 3|y|^2 - 2 y.S + K
//   triangle: 2A(y) = alpha - y.N (linear),   sum l^2 = 2|y|^2 - 2 y.S + K
// and candidates are compared by a strictly increasing function of the mean
// ratio with the same sign, so no roots are taken in the inner loop:
//   tet: q^3 ~ 6V|6V| / (sum l^2)^3,   triangle: q ~ 2A / sum l^2.
// Candidates of a level are evaluated as a structure-of-arrays batch with the
// elements in the outer loop and the candidates in the inner, vectorisable loop.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mesh/topology.hpp"
#include "mesh/vec.hpp"

namespace dmo {

template <ElementType Type>
class FastMeanRatioEvaluator {
    static_assert(Type == ElementType::Tetrahedron || Type == ElementType::Triangle);
    static constexpr double kQuadratic = Type == ElementType::Tetrahedron ? 3.0 : 2.0;

public:
    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal) {
        origin_ = points[v];
        alpha_.clear(), nx_.clear(), ny_.clear(), nz_.clear(), sx_.clear(), sy_.clear(), sz_.clear(), k_.clear();
        const int nodes = topology.nodes;
        for (std::int32_t e : topology.vertex_elements.row(v)) {
            const std::int32_t* el = &topology.elements[static_cast<std::size_t>(e) * nodes];
            int slot = 0;
            while (el[slot] != v) ++slot;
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
    }

    /// Comparable quality at the stored position (y = 0).
    double current() const {
        double q = std::numeric_limits<double>::infinity();
        for (std::size_t e = 0; e < alpha_.size(); ++e) q = std::min(q, score(alpha_[e], k_[e]));
        return q;
    }

    void batch(const Vec3* xs, int count, double* out) {
        const auto n = static_cast<std::size_t>(count);
        yx_.resize(n), yy_.resize(n), yz_.resize(n), y2_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            yx_[i] = xs[i][0] - origin_[0];
            yy_[i] = xs[i][1] - origin_[1];
            yz_[i] = xs[i][2] - origin_[2];
            y2_[i] = kQuadratic * (yx_[i] * yx_[i] + yy_[i] * yy_[i] + yz_[i] * yz_[i]);
            out[i] = std::numeric_limits<double>::infinity();
        }
        const double* __restrict yx = yx_.data();
        const double* __restrict yy = yy_.data();
        const double* __restrict yz = yz_.data();
        const double* __restrict y2 = y2_.data();
        double* __restrict q = out;
        for (std::size_t e = 0; e < alpha_.size(); ++e) {
            const double al = alpha_[e], nx = nx_[e], ny = ny_[e], nz = nz_[e];
            const double sx = 2 * sx_[e], sy = 2 * sy_[e], sz = 2 * sz_[e], k = k_[e];
#pragma omp simd
            for (std::size_t i = 0; i < n; ++i) {
                const double measure = al - (yx[i] * nx + yy[i] * ny + yz[i] * nz);
                const double sum_l2 = y2[i] - (yx[i] * sx + yy[i] * sy + yz[i] * sz) + k;
                const double value = score(measure, sum_l2);
                q[i] = value < q[i] ? value : q[i];  // branch-free select keeps the loop vectorisable
            }
        }
    }

    /// Mean ratio from a comparable score (for reporting and tests).
    static double to_mean_ratio(double score_value);

private:
    static double score(double measure, double sum_l2) {
        if constexpr (Type == ElementType::Tetrahedron) {
            return measure * std::fabs(measure) / (sum_l2 * sum_l2 * sum_l2);
        } else {
            return measure / sum_l2;
        }
    }
    void push(double alpha, const Vec3& n, const Vec3& s, double k) {
        alpha_.push_back(alpha);
        nx_.push_back(n[0]), ny_.push_back(n[1]), nz_.push_back(n[2]);
        sx_.push_back(s[0]), sy_.push_back(s[1]), sz_.push_back(s[2]);
        k_.push_back(k);
    }

    Vec3 origin_{};
    std::vector<double> alpha_, nx_, ny_, nz_, sx_, sy_, sz_, k_;
    std::vector<double> yx_, yy_, yz_, y2_;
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
