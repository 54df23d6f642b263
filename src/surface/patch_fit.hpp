#pragma once
// Least-squares fits in a local Monge frame (section 2.1): the quadratic patch
// w = a u^2 + b uv + c v^2 (through the origin, tangent to the frame) and the
// 2-jet w = d u + e v + a u^2 + b uv + c v^2 used to refine the frame normal.
// Coordinates are divided by the local edge length h, so conditioning and
// thresholds are scale-free.
#include <array>
#include <limits>
#include <span>

#include "dmo/mesh.hpp"
#include "surface/surface_model.hpp"

namespace dmo {

struct FitSample {
    Vec3 point{};
    double weight = 1;
};

/// Frame at `origin` with unit `normal`; t1 is the projection of the world axis
/// least aligned with the normal (lowest axis on ties), t2 = normal x t1.
Frame make_frame(const Vec3& origin, const Vec3& normal);

struct QuadraticFit {
    std::array<double, 3> coeffs{};  ///< a, b, c (world units: w = a u^2 + b uv + c v^2)
    double condition = 0;            ///< smallest / largest eigenvalue of the scaled normal matrix (0: none),
                                     ///< or a lower bound of it that reaches fit_quadratic's `enough`
};

/// Weighted least squares for a, b, c; a tiny ridge (1e-10 of the largest
/// eigenvalue) keeps unconstrained directions at zero curvature, so too few or
/// collinear samples degrade towards a plane instead of failing. Coefficients
/// are capped at 2 / h in magnitude (folded input), keeping patches bounded.
/// The condition is exact unless a cheap lower bound of it is already at
/// least `enough` (callers that only compare it with a threshold skip the
/// eigenvalues); the coefficients do not depend on `enough`.
QuadraticFit fit_quadratic(const Frame& frame, double h, std::span<const FitSample> samples,
                           double enough = std::numeric_limits<double>::infinity());

/// Unit normal of the weighted 2-jet at the origin, or frame.normal when the fit
/// is not well posed (fewer than 6 samples, condition below 1e-6, or a tilt of
/// more than 45 degrees, which means the samples do not form a graph over the frame).
Vec3 jet_normal(const Frame& frame, double h, std::span<const FitSample> samples);

}  // namespace dmo
