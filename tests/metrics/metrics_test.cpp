// Analytic metric properties: ideal = 1, inverted < 0, degenerate = 0,
// invariance under translation, rotation and uniform scaling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dmo/metrics.hpp"
#include "mesh/vec.hpp"

namespace dmo {
namespace {

const Metric kAll[] = {Metric::MeanRatio, Metric::MinAngle, Metric::RadiusRatio, Metric::Condition, Metric::ScaledJacobian};
const Vec3 kZ{0, 0, 1};

struct Tet {
    Vec3 a, b, c, d;
};
Tet regular_tet() {
    return {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}, {0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0)}};
}

Vec3 rotate(const Vec3& p) {  // a fixed rotation about a skew axis (Rodrigues)
    const Vec3 k = normalized(Vec3{1, 2, 3});
    const double t = 0.7, c = std::cos(t), s = std::sin(t);
    return c * p + s * cross(k, p) + (1 - c) * dot(k, p) * k;
}
Vec3 transform(const Vec3& p) { return rotate(3.7 * p) + Vec3{10, -4, 2.5}; }

TEST(Metrics, IdealElementsScoreOne) {
    const Vec3 tri[3] = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2, 0}};
    const Tet t = regular_tet();
    for (Metric m : kAll) {
        SCOPED_TRACE(metric_name(m));
        EXPECT_NEAR(triangle_quality(m, tri[0], tri[1], tri[2], kZ), 1.0, 1e-12);
        EXPECT_NEAR(tet_quality(m, t.a, t.b, t.c, t.d), 1.0, 1e-12);
        if (metric_supports(m, ElementType::Quad)) {
            EXPECT_NEAR(quad_quality(m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, kZ), 1.0, 1e-12);
        }
    }
}

TEST(Metrics, InvertedElementsScoreNegative) {
    const Tet t = regular_tet();
    for (Metric m : kAll) {
        SCOPED_TRACE(metric_name(m));
        EXPECT_LT(triangle_quality(m, {0, 0, 0}, {0.5, 0.8, 0}, {1, 0, 0}, kZ), 0.0);
        EXPECT_LT(tet_quality(m, t.a, t.c, t.b, t.d), 0.0);
        if (metric_supports(m, ElementType::Quad)) {
            EXPECT_LT(quad_quality(m, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, kZ), 0.0);
            // A non-convex (arrow) quad is invalid too.
            EXPECT_LT(quad_quality(m, {0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}, kZ), 0.0);
        }
    }
}

TEST(Metrics, ContinuousThroughZero) {
    // Move the apex of a tet through its base plane: quality passes through 0 continuously.
    for (Metric m : kAll) {
        SCOPED_TRACE(metric_name(m));
        double previous = tet_quality(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.02});
        for (double z = 0.02; z >= -0.02; z -= 0.001) {
            const double q = tet_quality(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, z});
            EXPECT_LT(std::abs(q - previous), 0.06) << "z = " << z;
            previous = q;
        }
        EXPECT_NEAR(tet_quality(m, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0.0}), 0.0, 1e-12);
        EXPECT_NEAR(triangle_quality(m, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, kZ), 0.0, 1e-12);
    }
}

TEST(Metrics, InvariantUnderSimilarityTransforms) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 50; ++trial) {
        Vec3 p[4];
        for (auto& v : p) v = {u(rng), u(rng), u(rng)};
        Vec3 q[4];
        for (int i = 0; i < 4; ++i) q[i] = transform(p[i]);
        const Vec3 n = normalized(cross(p[1] - p[0], p[2] - p[0]));
        Vec3 flat[4] = {p[0], p[1], p[2], p[0] + p[2] - p[1]};  // planar parallelogram-ish quad
        Vec3 tflat[4];
        for (int i = 0; i < 4; ++i) tflat[i] = transform(flat[i]);
        const Vec3 tn = normalized(cross(q[1] - q[0], q[2] - q[0]));
        for (Metric m : kAll) {
            SCOPED_TRACE(metric_name(m));
            EXPECT_NEAR(tet_quality(m, p[0], p[1], p[2], p[3]), tet_quality(m, q[0], q[1], q[2], q[3]), 1e-9);
            EXPECT_NEAR(triangle_quality(m, p[0], p[1], p[2], n), triangle_quality(m, q[0], q[1], q[2], tn), 1e-9);
            if (metric_supports(m, ElementType::Quad)) {
                EXPECT_NEAR(quad_quality(m, flat[0], flat[1], flat[3], flat[2], n),
                            quad_quality(m, tflat[0], tflat[1], tflat[3], tflat[2], tn), 1e-9);
            }
        }
    }
}

TEST(Metrics, ValuesStayWithinMinusOneAndOne) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 2000; ++trial) {
        Vec3 p[4];
        for (auto& v : p) v = {u(rng), u(rng), u(rng)};
        for (Metric m : kAll) {
            const double q = tet_quality(m, p[0], p[1], p[2], p[3]);
            EXPECT_LE(q, 1.0 + 1e-9) << metric_name(m);
            EXPECT_GE(q, -1.0 - 1e-9) << metric_name(m);
        }
    }
}

TEST(Metrics, KnownValues) {
    // Right isosceles triangle: mean ratio 4*sqrt(3)*0.5/(1+1+2) = sqrt(3)/2.
    EXPECT_NEAR(triangle_quality(Metric::MeanRatio, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, kZ), std::sqrt(3.0) / 2, 1e-14);
    // Its smallest angle is 45 degrees: 3 * (pi/4) / pi = 0.75.
    EXPECT_NEAR(triangle_quality(Metric::MinAngle, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, kZ), 0.75, 1e-14);
    // A 2 x 1 rectangle: mean ratio (shape) 2*2/(4+1) = 0.8; scaled Jacobian 1.
    EXPECT_NEAR(quad_quality(Metric::MeanRatio, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, kZ), 0.8, 1e-14);
    EXPECT_NEAR(quad_quality(Metric::ScaledJacobian, {0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, kZ), 1.0, 1e-14);
    // Corner tet (0, e1, e2, e3): 6V = 1, sum l^2 = 3 + 6 = 9 -> 12 * (1/2)^(2/3) / 9.
    EXPECT_NEAR(tet_quality(Metric::MeanRatio, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 12.0 * std::cbrt(0.25) / 9.0, 1e-14);
}

TEST(Metrics, NamesRoundTrip) {
    for (Metric m : kAll) EXPECT_EQ(parse_metric(metric_name(m)), m);
    EXPECT_THROW(parse_metric("bogus"), std::exception);
    EXPECT_FALSE(metric_supports(Metric::RadiusRatio, ElementType::Quad));
}

}  // namespace
}  // namespace dmo
