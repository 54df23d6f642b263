#pragma once
// Fast path for the default metric (mean ratio) on volume meshes and planar
// 2D meshes. Per vertex the incident elements are gathered once, relative to
// the vertex (better precision), in an algebraic form, one term per simplex
// and per corner of other kinds that the vertex is part of:
//   tet:      6V(y) = alpha - y.N (linear),   sum l^2 = 3|y|^2 - 2 y.S + K
//   triangle: 2A(y) = alpha - y.N (linear),   sum l^2 = 2|y|^2 - 2 y.S + K
//   corner:   det A(y) = alpha - y.N,         |A W^-1|_F^2 = c|y|^2 - 2 y.S + K
// (A: the corner's edge vectors, W: the ideal element's; a column holds y
// once or not at all, so det A is linear in y), and candidates are compared
// by a strictly increasing function of the mean ratio with the same sign, so
// no roots are taken in the inner loop:
//   volume: q^3 = m det|det| / F^3,   2D: q = m det / F
// (tets: m = 432 with det = 6V; hexahedron, prism, pyramid corners: m = 27 /
// det(W)^2; triangles m = 2 sqrt 3 with det = 2A; quad corners m = 2).
// A corner the vertex is not part of does not change with it and is left
// out: the vertex maximises the minimum of the terms it can change, and the
// minimum over all elements still never falls.
// Candidates of a level are screened in single precision as a structure-of-
// arrays batch (elements in the outer loop, candidates in the inner,
// vectorisable loop); the winner is verified in double before it is accepted,
// so the guarantees (strict improvement, no inversion) hold in double.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mesh/element_shapes.hpp"
#include "mesh/element_slot.hpp"
#include "mesh/topology.hpp"
#include "mesh/vec.hpp"
#include "metrics/ideal_corners.hpp"
#include "optimizer/screening_batch.hpp"

namespace dmo {

/// Dim 3: tetrahedra (Corners = false) or every volume kind; Dim 2: planar
/// triangles (Corners = false) or triangles and quads.
template <int Dim, bool Corners>
class MeanRatioTerms : public ScreenedEvaluator<MeanRatioTerms<Dim, Corners>> {
    static_assert(Dim == 2 || Dim == 3);
    using Base = ScreenedEvaluator<MeanRatioTerms<Dim, Corners>>;
    using Base::batch_;
    using Base::inv_scale_;
    using Base::origin_;

    struct Term {  // double-precision form, used to verify the screened winner
        double alpha, nx, ny, nz, sx, sy, sz, k;
        double c = Dim == 3 ? 3.0 : 2.0;  ///< the |y|^2 coefficient of F
        double m = 1.0;                   ///< the score's factor
    };
    static constexpr std::size_t kFloats = Corners ? 10 : 8;  ///< per term in the screening copy

public:
    /// The |y|^2 coefficient the screening batch folds in (per term for Corners).
    static constexpr float kQuadratic = Corners ? 1.0f : Dim == 3 ? 3.0f : 2.0f;

    /// 2D elements are measured along `normal`, or, when `element_normals` is
    /// given (surfaces of triangles and quads), along each element's own input
    /// normal; volume elements need neither.
    void gather(const Topology& topology, const std::vector<Vec3>& points, std::int32_t v, const Vec3& normal,
                const std::vector<Vec3>* element_normals = nullptr) {
        origin_ = points[v];
        terms_.clear();
        for (std::int32_t e : topology.vertex_elements.row(v)) {
            const auto ei = static_cast<std::size_t>(e);
            const std::int32_t* el = topology.elements.data() + topology.first_node(ei);
            const ElementType type = topology.type_of(ei);
            const Vec3& n = element_normals ? (*element_normals)[ei] : normal;
            if constexpr (Corners) {
                if (!shape::is_simplex(type)) {
                    push_corners(type, el, topology.node_count(ei), v, points, n);
                    continue;
                }
            }
            push_simplex(el, v, points, n);
            if constexpr (Corners) terms_.back().m = Dim == 3 ? 432.0 : 2.0 * 1.7320508075688772;
        }
        build_screening_copy();
    }

    /// Comparable quality at the stored position (y = 0), in double.
    double current() const {
        double q = std::numeric_limits<double>::infinity();
        for (const Term& t : terms_) q = std::min(q, t.m * score(t.alpha, t.k));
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

    /// Running minima over the terms of candidates i0..i0+B-1 (worst terms
    /// first), stopping once all are below `floor`; false then.
    template <std::size_t B>
    bool minima(std::size_t i0, float floor, float* __restrict best) const {
        const float* __restrict yx = batch_.x.data() + i0;
        const float* __restrict yy = batch_.y.data() + i0;
        const float* __restrict yz = batch_.z.data() + i0;
        const float* __restrict y2 = batch_.r2.data() + i0;
        for (std::size_t i = 0; i < B; ++i) best[i] = std::numeric_limits<float>::infinity();
        const std::size_t count = terms_.size();
        for (std::size_t e = 0; e < count; ++e) {
            const float* g = &f_[kFloats * e];
            const float al = g[0], nx = g[1], ny = g[2], nz = g[3], sx = g[4], sy = g[5], sz = g[6], k = g[7];
            if constexpr (Corners) {
                const float c = g[8], m = g[9];
#pragma omp simd
                for (std::size_t i = 0; i < B; ++i) {
                    const float measure = al - (yx[i] * nx + yy[i] * ny + yz[i] * nz);
                    const float f = c * y2[i] - (yx[i] * sx + yy[i] * sy + yz[i] * sz) + k;
                    const float value = m * score_f(measure, f);
                    best[i] = value < best[i] ? value : best[i];
                }
            } else {
#pragma omp simd
                for (std::size_t i = 0; i < B; ++i) {
                    const float measure = al - (yx[i] * nx + yy[i] * ny + yz[i] * nz);
                    const float sum_l2 = y2[i] - (yx[i] * sx + yy[i] * sy + yz[i] * sz) + k;
                    const float value = score_f(measure, sum_l2);
                    best[i] = value < best[i] ? value : best[i];  // branch-free select keeps the loop vectorisable
                }
            }
            if (!any_alive<B>(best, floor)) return false;
        }
        return true;
    }

    /// Mean ratio from a comparable score (for reporting and tests).
    static double to_mean_ratio(double s) {
        if constexpr (Corners) return Dim == 3 ? std::cbrt(s) : s;
        else if constexpr (Dim == 3) return std::cbrt(432.0 * s);  // q^3 = 432 * 6V|6V| / (sum l^2)^3
        else return 2.0 * 1.7320508075688772 * s;  // q = 4 sqrt(3) A / sum l^2 = 2 sqrt(3) (2A) / sum l^2
    }

    std::size_t term_count() const { return terms_.size(); }
    /// The comparable score (q^3 for volumes, q for 2D) of every term (element,
    /// or corner the vertex is part of) with the vertex at x, into
    /// out[0..term_count()): what the polish sums over.
    void term_qualities(const Vec3& x, double* out) const {
        const double yx = x[0] - origin_[0], yy = x[1] - origin_[1], yz = x[2] - origin_[2];
        const double y2 = static_cast<double>(kQuadratic) * (yx * yx + yy * yy + yz * yz);
        for (std::size_t i = 0; i < terms_.size(); ++i) {
            const Term& e = terms_[i];
            // Simplices without Corners keep their factor out of the term (screening compares them alone).
            const double c = Corners ? e.c : 1.0, factor = Corners ? e.m : Dim == 3 ? 432.0 : 2.0 * 1.7320508075688772;
            const double measure = e.alpha - (yx * e.nx + yy * e.ny + yz * e.nz);
            const double sum_l2 = c * y2 - 2.0 * (yx * e.sx + yy * e.sy + yz * e.sz) + e.k;
            out[i] = factor * score(measure, sum_l2);
        }
    }

    /// exact() of xs[0..m) into out[0..m) (m <= 16), vectorised across the points.
    void exact_many(const Vec3* xs, int m, double* out) const {
        double yx[16], yy[16], yz[16], y2[16];
        for (int i = 0; i < m; ++i) {
            yx[i] = xs[i][0] - origin_[0], yy[i] = xs[i][1] - origin_[1], yz[i] = xs[i][2] - origin_[2];
            y2[i] = static_cast<double>(kQuadratic) * (yx[i] * yx[i] + yy[i] * yy[i] + yz[i] * yz[i]);
            out[i] = std::numeric_limits<double>::infinity();
        }
        for (const Term& e : terms_) {
            const double c = Corners ? e.c : 1.0, factor = Corners ? e.m : 1.0;
#pragma omp simd
            for (int i = 0; i < m; ++i) {
                const double measure = e.alpha - (yx[i] * e.nx + yy[i] * e.ny + yz[i] * e.nz);
                const double sum_l2 = c * y2[i] - 2.0 * (yx[i] * e.sx + yy[i] * e.sy + yz[i] * e.sz) + e.k;
                const double value = factor * score(measure, sum_l2);
                out[i] = value < out[i] ? value : out[i];
            }
        }
    }

private:
    static double score(double measure, double sum_l2) {
        if constexpr (Dim == 3) return measure * std::fabs(measure) / (sum_l2 * sum_l2 * sum_l2);
        else return measure / sum_l2;
    }
    static float score_f(float measure, float sum_l2) {
        if constexpr (Dim == 3) return measure * std::fabs(measure) / (sum_l2 * sum_l2 * sum_l2);
        else return measure / sum_l2;
    }

    // A tetrahedron (Dim 3) or triangle (Dim 2) as one term.
    void push_simplex(const std::int32_t* el, std::int32_t v, const std::vector<Vec3>& points, const Vec3& normal) {
        if constexpr (Dim == 3) {
            const int slot = first_slot<4>(el, v);
            // Even permutations bringing the vertex first keep the orientation.
            static constexpr int others[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
            const Vec3 a = points[el[others[slot][0]]] - origin_, b = points[el[others[slot][1]]] - origin_,
                       c = points[el[others[slot][2]]] - origin_;
            const Vec3 n = cross(b - a, c - a);  // 6V(y) = (a - y).n
            push(dot(a, n), n, a + b + c, norm2(a) + norm2(b) + norm2(c) + norm2(b - a) + norm2(c - b) + norm2(a - c));
        } else {
            const int slot = first_slot<3>(el, v);
            const Vec3 a = points[el[(slot + 1) % 3]] - origin_, b = points[el[(slot + 2) % 3]] - origin_;
            // 2A(y) = (a - y) x (b - y) . normal = (a x b).normal - y.((b - a) x normal)
            push(dot(cross(a, b), normal), cross(b - a, normal), a + b, norm2(a) + norm2(b) + norm2(b - a));
        }
    }

    // The corners of a non-simplex element that vertex v is part of: its own
    // (every edge vector holds -y) and those whose edge ends at it (one holds +y).
    void push_corners(ElementType type, const std::int32_t* el, int k, std::int32_t v, const std::vector<Vec3>& points,
                      const Vec3& normal) {
        Vec3 x[8];
        int slot = -1;
        for (int j = 0; j < k; ++j) {
            x[j] = points[el[j]] - origin_;
            if (el[j] == v && slot < 0) slot = j;
        }
        const std::array<double, 9>& w = ideal_corner_inverse(type);
        const double det_w = ideal_corner_det(type);
        for (const shape::Corner& corner : shape::corners(type)) {
            Vec3 a[3];
            double s[3];
            bool moves = false;
            for (int i = 0; i < Dim; ++i) {
                const int end = corner.edges[static_cast<std::size_t>(i)];
                a[i] = x[end] - x[corner.node];
                s[i] = (end == slot ? 1.0 : 0.0) - (corner.node == slot ? 1.0 : 0.0);
                moves = moves || s[i] != 0;
            }
            if (!moves) continue;
            // det A(y) = alpha - y.N
            double alpha;
            Vec3 n_lin{0, 0, 0};
            if constexpr (Dim == 3) {
                alpha = det3(a[0], a[1], a[2]);
                for (int i = 0; i < 3; ++i) n_lin = n_lin - s[i] * cross(a[(i + 1) % 3], a[(i + 2) % 3]);
            } else {
                alpha = dot(cross(a[0], a[1]), normal);
                n_lin = -1.0 * (s[0] * cross(a[1], normal) + s[1] * cross(normal, a[0]));
            }
            // |A W^-1|^2: column j of A W^-1 is b_j + sigma_j y.
            Term t{};
            t.alpha = alpha, t.nx = n_lin[0], t.ny = n_lin[1], t.nz = n_lin[2];
            t.c = 0, t.k = 0;
            Vec3 sum{0, 0, 0};
            for (int j = 0; j < Dim; ++j) {
                Vec3 b{0, 0, 0};
                double sigma = 0;
                for (int i = 0; i < Dim; ++i) {
                    const double wij = w[static_cast<std::size_t>(3 * i + j)];
                    b = b + wij * a[i];
                    sigma += wij * s[i];
                }
                t.c += sigma * sigma;
                t.k += norm2(b);
                sum = sum - sigma * b;
            }
            t.sx = sum[0], t.sy = sum[1], t.sz = sum[2];
            t.m = Dim == 3 ? 27.0 / (det_w * det_w) : 2.0 / det_w;
            terms_.push_back(t);
        }
    }

    void push(double alpha, const Vec3& n, const Vec3& s, double k) {
        Term t{alpha, n[0], n[1], n[2], s[0], s[1], s[2], k};
        terms_.push_back(t);
    }
    // Single-precision copy scaled by the one-ring size, so that values are
    // O(1) whatever the mesh units (no float underflow of (sum l^2)^3).
    void build_screening_copy() {
        inv_scale_ = inverse_ring_scale(terms_);
        const double scale = 1.0 / inv_scale_;
        const double s2 = inv_scale_ * inv_scale_;
        const double measure_scale = Dim == 3 ? s2 * inv_scale_ : s2;
        f_.resize(kFloats * terms_.size());
        // Worst first (the minimum does not depend on the order).
        worst_first(terms_, [](const Term& e) { return e.m * score(e.alpha, e.k); }, order_);
        for (std::size_t i = 0; i < terms_.size(); ++i) {
            const Term& e = terms_[worst_first_index(order_[i])];
            float* f = &f_[kFloats * i];
            f[0] = static_cast<float>(e.alpha * measure_scale);
            f[1] = static_cast<float>(e.nx * measure_scale * scale);
            f[2] = static_cast<float>(e.ny * measure_scale * scale);
            f[3] = static_cast<float>(e.nz * measure_scale * scale);
            f[4] = static_cast<float>(2.0 * e.sx * inv_scale_);
            f[5] = static_cast<float>(2.0 * e.sy * inv_scale_);
            f[6] = static_cast<float>(2.0 * e.sz * inv_scale_);
            f[7] = static_cast<float>(e.k * s2);
            if constexpr (Corners) f[8] = static_cast<float>(e.c), f[9] = static_cast<float>(e.m);
        }
    }

    std::vector<Term> terms_;
    std::vector<float> f_;
    std::vector<std::uint64_t> order_;
};

/// Tetrahedra or planar triangles: one term per element.
template <ElementType Type>
using FastMeanRatioEvaluator = MeanRatioTerms<Type == ElementType::Tetrahedron ? 3 : 2, false>;
/// Any volume kinds (Dim 3) or triangles and quads, planar or on a surface (Dim 2), mixed.
template <int Dim>
using CornerMeanRatioEvaluator = MeanRatioTerms<Dim, true>;

}  // namespace dmo
