#include "surface/patch_fit.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "mesh/vec.hpp"

namespace dmo {

Frame make_frame(const Vec3& origin, const Vec3& normal) {
    Frame f;
    f.origin = origin;
    f.normal = normal;
    int axis = 0;
    for (int c = 1; c < 3; ++c)
        if (std::abs(normal[c]) < std::abs(normal[axis])) axis = c;
    Vec3 e{0, 0, 0};
    e[axis] = 1;
    f.t1 = normalized(e - dot(e, normal) * normal);
    f.t2 = cross(normal, f.t1);
    return f;
}

namespace {

constexpr double kMaxScaledCoeff = 2.0;  // largest |a| h, |b| h, |c| h of a quadratic patch

// Scaled local coordinates (u, v, w) / h of a sample.
Vec3 local(const Frame& f, double inv_h, const Vec3& p) {
    const Vec3 d = p - f.origin;
    return {inv_h * dot(d, f.t1), inv_h * dot(d, f.t2), inv_h * dot(d, f.normal)};
}

// Smallest / largest eigenvalue of a symmetric positive semi-definite matrix.
template <int N>
double condition_of(const Eigen::Matrix<double, N, N>& m) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig;
    if constexpr (N == 3) {
        eig.computeDirect(m, Eigen::EigenvaluesOnly);  // closed form
    } else {
        eig.compute(m, Eigen::EigenvaluesOnly);
    }
    const double hi = eig.eigenvalues()(N - 1), lo = eig.eigenvalues()(0);
    return hi > 0 ? std::max(lo, 0.0) / hi : 0.0;
}

// Whether lambda_min / lambda_max of the symmetric positive semi-definite m is
// at least `limit`. Usually decided without the eigenvalues: lambda_max <=
// trace(m) and 1 / lambda_min <= trace(m^-1), so 1 / (trace(m) trace(m^-1))
// is a lower bound of the ratio (at most N^2 times too small); only when that
// bound falls below the limit are the eigenvalues computed.
template <int N>
bool well_conditioned(const Eigen::Matrix<double, N, N>& m, const Eigen::LDLT<Eigen::Matrix<double, N, N>>& ldlt,
                      double trace, double limit) {
    if (ldlt.info() == Eigen::Success && ldlt.isPositive()) {
        // m = P^T L D L^T P, so trace(m^-1) = sum_i |row i of L^-1|^2 / D_i
        // (L^-1 by forward substitution: a general solve of the identity is slow at this size).
        const auto& lu = ldlt.matrixLDLT();  // unit lower L below the diagonal, D on it
        double inverse_trace = 0;
        std::array<std::array<double, N>, N> y{};  // y[i] = row i of L^-1
        for (int i = 0; i < N; ++i) {
            y[i][i] = 1;
            for (int j = 0; j < i; ++j) {
                double sum = 0;
                for (int k = j; k < i; ++k) sum -= lu(i, k) * y[k][j];
                y[i][j] = sum;
            }
            double row2 = 0;
            for (int j = 0; j <= i; ++j) row2 += y[i][j] * y[i][j];
            inverse_trace += row2 / lu(i, i);
        }
        if (std::isfinite(inverse_trace) && inverse_trace > 0 && 1.0 / (trace * inverse_trace) >= limit) return true;
    }
    return condition_of<N>(m) >= limit;
}

}  // namespace

QuadraticFit fit_quadratic(const Frame& frame, double h, std::span<const FitSample> samples, double enough) {
    const double inv_h = 1.0 / h;
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (const FitSample& s : samples) {
        const Vec3 l = local(frame, inv_h, s.point);
        const Eigen::Vector3d row(l[0] * l[0], l[0] * l[1], l[1] * l[1]);
        m.noalias() += s.weight * row * row.transpose();
        r.noalias() += s.weight * l[2] * row;
    }
    QuadraticFit fit;
    const double top = m.trace();
    if (!(top > 0)) return fit;
    // lambda_max <= trace(m) and 1 / lambda_min <= trace(m^-1) (the adjugate's
    // diagonal over the determinant): a lower bound of the condition, often enough.
    const double det = m.determinant();
    const double adjugate_trace = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1) + m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0) +
                                  m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    const double bound = det > 0 && adjugate_trace > 0 ? det / (top * adjugate_trace) : 0.0;
    fit.condition = std::isfinite(bound) && bound >= enough ? bound : condition_of<3>(m);
    m += 1e-10 * top * Eigen::Matrix3d::Identity();
    Eigen::Vector3d x = m.ldlt().solve(r);
    if (!x.allFinite()) x.setZero();
    // A bend of more than kMaxScaledCoeff * h over one edge length is not resolved by the
    // mesh (folded input): shrink the patch towards the plane instead of extrapolating it.
    const double largest = x.cwiseAbs().maxCoeff();
    if (largest > kMaxScaledCoeff) x *= kMaxScaledCoeff / largest;
    // W = A U^2 + ... with U = u/h, W = w/h  =>  a = A / h.
    for (int i = 0; i < 3; ++i) fit.coeffs[static_cast<std::size_t>(i)] = x(i) * inv_h;
    return fit;
}

Vec3 jet_normal(const Frame& frame, double h, std::span<const FitSample> samples) {
    if (samples.size() < 6) return frame.normal;
    const double inv_h = 1.0 / h;
    Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> r = Eigen::Matrix<double, 5, 1>::Zero();
    for (const FitSample& s : samples) {
        const Vec3 l = local(frame, inv_h, s.point);
        Eigen::Matrix<double, 5, 1> row;
        row << l[0], l[1], l[0] * l[0], l[0] * l[1], l[1] * l[1];
        m.noalias() += s.weight * row * row.transpose();
        r.noalias() += s.weight * l[2] * row;
    }
    const double trace = m.trace();
    if (!(trace > 0)) return frame.normal;
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt = m.ldlt();
    if (!well_conditioned(m, ldlt, trace, 1e-6)) return frame.normal;
    const Eigen::Matrix<double, 5, 1> x = ldlt.solve(r);
    const double d = x(0), e = x(1);  // dw/du, dw/dv (scale-free)
    if (!std::isfinite(d) || !std::isfinite(e) || d * d + e * e > 1.0) return frame.normal;
    return normalized(frame.normal - d * frame.t1 - e * frame.t2);
}

}  // namespace dmo
