// The local fits of the surface estimate: the quadratic patch and the jet
// normal recover exact surfaces, and the condition the quadratic fit reports is
// the exact eigenvalue ratio, or a true lower bound of it that reaches the
// caller's threshold (`enough`), without changing the coefficients.
#include "surface/patch_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mesh/vec.hpp"

namespace dmo {
namespace {

// Samples w = a u^2 + b uv + c v^2 (+ d u + e v) around the origin of `f`, at distances about h.
std::vector<FitSample> samples_of(const Frame& f, double h, double a, double b, double c, double d, double e, int count,
                                  unsigned seed, double spread = 1.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(0.0, 2 * 3.141592653589793), radius(0.5, 1.2);
    std::vector<FitSample> out;
    for (int i = 0; i < count; ++i) {
        const double t = angle(rng), r = radius(rng) * h;
        const double u = r * std::cos(t), v = spread * r * std::sin(t);
        const double w = a * u * u + b * u * v + c * v * v + d * u + e * v;
        out.push_back({f.origin + u * f.t1 + v * f.t2 + w * f.normal, 1.0});
    }
    return out;
}

Frame tilted_frame() { return make_frame({0.3, -1.2, 2.0}, normalized(Vec3{0.2, -0.4, 1.0})); }

TEST(PatchFit, QuadraticFitRecoversAQuadratic) {
    const Frame f = tilted_frame();
    const double h = 0.1;
    const auto s = samples_of(f, h, 1.5, -0.7, 0.4, 0, 0, 8, 3);
    const QuadraticFit fit = fit_quadratic(f, h, s);
    EXPECT_NEAR(fit.coeffs[0], 1.5, 1e-6);
    EXPECT_NEAR(fit.coeffs[1], -0.7, 1e-6);
    EXPECT_NEAR(fit.coeffs[2], 0.4, 1e-6);
    EXPECT_GT(fit.condition, 0.0);
    EXPECT_LE(fit.condition, 1.0);
}

TEST(PatchFit, ConditionIsExactOrALowerBoundThatReachesEnough) {
    const Frame f = tilted_frame();
    const double h = 0.1;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        // Round fans, and flattened ones (poorly conditioned: the v^2 column nearly vanishes).
        const double spread = seed % 2 ? 1.0 : 0.05;
        const auto s = samples_of(f, h, 0.8, 0.3, -1.1, 0, 0, 6 + static_cast<int>(seed % 5), seed, spread);
        const QuadraticFit exact = fit_quadratic(f, h, s);  // enough = infinity: always the eigenvalues
        for (double enough : {0.0, 1e-6, 1e-3, 0.05, 0.3}) {
            const QuadraticFit quick = fit_quadratic(f, h, s, enough);
            EXPECT_EQ(quick.coeffs, exact.coeffs) << "the coefficients never depend on enough";
            if (quick.condition != exact.condition) {
                // A bound instead of the eigenvalues: below the exact ratio, and at least enough.
                EXPECT_LE(quick.condition, exact.condition * (1 + 1e-12)) << "seed " << seed << " enough " << enough;
                EXPECT_GE(quick.condition, enough);
            }
            // Whatever it reports, the caller's threshold test comes out as with the exact ratio.
            EXPECT_EQ(quick.condition < enough, exact.condition < enough) << "seed " << seed << " enough " << enough;
        }
    }
    // Collinear samples: no curvature across the line, a zero (or tiny) ratio reported exactly.
    std::vector<FitSample> line;
    for (int i = 1; i <= 6; ++i) line.push_back({f.origin + (0.02 * i) * f.t1 + (0.001 * i * i) * f.normal, 1.0});
    const QuadraticFit flat = fit_quadratic(f, h, line, 1e-3);
    EXPECT_LT(flat.condition, 1e-3);
    EXPECT_EQ(flat.condition, fit_quadratic(f, h, line).condition);
}

TEST(PatchFit, JetNormalRecoversATiltedPlaneAndRefusesIllPosedFits) {
    const Frame f = tilted_frame();
    const double h = 0.1, d = 0.3, e = -0.2;
    const Vec3 want = normalized(f.normal - d * f.t1 - e * f.t2);
    const Vec3 got = jet_normal(f, h, samples_of(f, h, 0.5, 0.1, -0.3, d, e, 12, 7));
    EXPECT_NEAR(norm(got - want), 0.0, 1e-9);
    // Fewer than six samples, or a tilt beyond 45 degrees: the frame's own normal.
    EXPECT_EQ(jet_normal(f, h, samples_of(f, h, 0.5, 0.1, -0.3, d, e, 5, 7)), f.normal);
    EXPECT_EQ(jet_normal(f, h, samples_of(f, h, 0, 0, 0, 1.5, 0.2, 12, 8)), f.normal);
    // All samples on one ray: no 2-jet, the frame's normal.
    std::vector<FitSample> ray;
    for (int i = 1; i <= 8; ++i) ray.push_back({f.origin + (0.01 * i) * f.t1, 1.0});
    EXPECT_EQ(jet_normal(f, h, ray), f.normal);
}

}  // namespace
}  // namespace dmo
