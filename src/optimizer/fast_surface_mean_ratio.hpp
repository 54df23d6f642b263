#pragma once
// Fast path for the default metric on surface triangles. For the moving
// vertex at y (relative to its stored position) and the fixed a, b:
//   C(y) = (a - y) x (b - y) = a x b - y x (b - a)      (linear in y)
//   sum l^2 = 2|y|^2 - 2 y.(a + b) + |a|^2 + |b|^2 + |b - a|^2
// The signed mean ratio is q = 2 sqrt(3) sign(C.n) |C| / sum l^2 with n the
// element's input normal, so q|q| ~ sign(C.n) |C|^2 / (sum l^2)^2: no roots.
// Candidates are screened in single precision in register blocks and the
// winner is verified in double, as in the tet/planar fast path.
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

class FastSurfaceMeanRatioEvaluator : public ScreenedEvaluator<FastSurfaceMeanRatioEvaluator> {
    struct Element {  // double precision, relative to the vertex
        Vec3 c0, d, n;  ///< a x b, b - a, input normal
        Vec3 s;         ///< a + b
        double k;       ///< |a|^2 + |b|^2 + |b - a|^2
    };

public:
    static constexpr float kQuadratic = 2.0f;  ///< sum l^2 = 2 |y|^2 + ...

    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        origin_ = points[v];
        elements_.clear();
        for (std::int32_t e : topology.vertex_elements.row(v)) {
            const std::int32_t* el = &topology.elements[3 * static_cast<std::size_t>(e)];
            const int slot = first_slot<3>(el, v);
            const Vec3 a = points[el[(slot + 1) % 3]] - origin_, b = points[el[(slot + 2) % 3]] - origin_;
            const Vec3 n = element_normals ? (*element_normals)[static_cast<std::size_t>(e)] : normal;
            elements_.push_back({cross(a, b), b - a, n, a + b, norm2(a) + norm2(b) + norm2(b - a)});
        }
        build_screening_copy();
    }

    double current() const { return exact(origin_); }

    /// The metric value of a comparable score.
    double to_quality(double s) const { return to_mean_ratio(s); }
    double exact(const Vec3& x) const {
        const Vec3 y = x - origin_;
        double q = std::numeric_limits<double>::infinity();
        for (const Element& e : elements_) q = std::min(q, score(e, y));
        return q;
    }

    /// exact() of xs[0..m) into out[0..m) (m <= 16), vectorised across the points.
    void exact_many(const Vec3* xs, int m, double* out) const {
        double yx[16], yy[16], yz[16];
        for (int i = 0; i < m; ++i) {
            yx[i] = xs[i][0] - origin_[0], yy[i] = xs[i][1] - origin_[1], yz[i] = xs[i][2] - origin_[2];
            out[i] = std::numeric_limits<double>::infinity();
        }
        for (const Element& e : elements_) {
#pragma omp simd
            for (int i = 0; i < m; ++i) {
                const double value = score(e, Vec3{yx[i], yy[i], yz[i]});
                out[i] = value < out[i] ? value : out[i];
            }
        }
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
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            const float* g = &f_[13 * e];
            const float c0x = g[0], c0y = g[1], c0z = g[2], dx = g[3], dy = g[4], dz = g[5];
            const float nx = g[6], ny = g[7], nz = g[8], sx = g[9], sy = g[10], sz = g[11], k = g[12];
#pragma omp simd
            for (std::size_t i = 0; i < B; ++i) {
                const float cx = c0x - (yy[i] * dz - yz[i] * dy);
                const float cy = c0y - (yz[i] * dx - yx[i] * dz);
                const float cz = c0z - (yx[i] * dy - yy[i] * dx);
                const float sum_l2 = y2[i] - (yx[i] * sx + yy[i] * sy + yz[i] * sz) + k;
                const float c2 = cx * cx + cy * cy + cz * cz;
                const float signed_c2 = (cx * nx + cy * ny + cz * nz) >= 0.0f ? c2 : -c2;
                const float value = signed_c2 / (sum_l2 * sum_l2);
                best[i] = value < best[i] ? value : best[i];  // branch-free select keeps the loop vectorisable
            }
            if (!any_alive<B>(best, floor)) return false;
        }
        return true;
    }

    /// Mean ratio from a comparable score: q|q| = 12 * score.
    static double to_mean_ratio(double s) { return s >= 0 ? std::sqrt(12.0 * s) : -std::sqrt(-12.0 * s); }

private:
    static double score(const Element& e, const Vec3& y) {
        const Vec3 c = e.c0 - cross(y, e.d);
        const double sum_l2 = 2.0 * norm2(y) - 2.0 * dot(y, e.s) + e.k;
        const double c2 = norm2(c);
        const double signed_c2 = dot(c, e.n) >= 0 ? c2 : -c2;
        return signed_c2 / (sum_l2 * sum_l2);
    }

    // Scaled to the one-ring size so single precision sees O(1) values.
    void build_screening_copy() {
        inv_scale_ = inverse_ring_scale(elements_);
        const double s2 = inv_scale_ * inv_scale_;
        f_.resize(13 * elements_.size());
        // Worst first, so that pruned candidates stop early.
        worst_first(elements_, [](const Element& e) { return score(e, Vec3{}); }, order_);
        for (std::size_t i = 0; i < elements_.size(); ++i) {
            const Element& e = elements_[worst_first_index(order_[i])];
            float* f = &f_[13 * i];
            for (int c = 0; c < 3; ++c) {
                f[c] = static_cast<float>(e.c0[c] * s2);
                f[3 + c] = static_cast<float>(e.d[c] * inv_scale_);
                f[6 + c] = static_cast<float>(e.n[c]);
                f[9 + c] = static_cast<float>(2.0 * e.s[c] * inv_scale_);
            }
            f[12] = static_cast<float>(e.k * s2);
        }
    }

    std::vector<Element> elements_;
    std::vector<float> f_;
    std::vector<std::uint64_t> order_;
};

}  // namespace dmo
