#include "surface/surface_deviation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "mesh/vec.hpp"
#include "surface/surface_meshes.hpp"

namespace dmo {
namespace {

using test::Surface;

SurfaceDeviation deviation(const Surface& a, const Surface& b, DeviationOptions o = {}) {
    return two_sided_distance(a.points, a.triangles, b.points, b.triangles, o);
}

// Smallest distance from the origin to a face plane of a convex mesh around it.
double min_face_distance(const Surface& s) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < s.triangles.size(); f += 3) {
        const Vec3 &a = s.points[static_cast<std::size_t>(s.triangles[f])],
                   &b = s.points[static_cast<std::size_t>(s.triangles[f + 1])],
                   &c = s.points[static_cast<std::size_t>(s.triangles[f + 2])];
        d = std::min(d, dot(a, normalized(cross(b - a, c - a))));
    }
    return d;
}

TEST(Deviation, ShiftedPlaneIsAtItsOffset) {
    const Surface a = test::flat_grid(20, 1.0, 0.0), b = test::flat_grid(13, 1.0, 0.05);
    const SurfaceDeviation d = deviation(a, b);
    EXPECT_NEAR(d.max_distance, 0.05, 1e-15);
    EXPECT_NEAR(d.mean_distance, 0.05, 1e-14);  // sums of thousands of terms
    EXPECT_NEAR(d.rms_distance, 0.05, 1e-14);
    EXPECT_NEAR(d.mean_a_to_b, 0.05, 1e-14);
    EXPECT_NEAR(d.max_b_to_a, 0.05, 1e-15);
    EXPECT_EQ(d.samples, 2 * 20 * 20 * 4 + 21 * 21 + 2 * 13 * 13 * 4 + 14 * 14u);
    const SurfaceDeviation self = deviation(a, a);
    EXPECT_LE(self.max_distance, 1e-15);  // samples are rounded onto their triangle
}

TEST(Deviation, OneSidedDistancesSeeOverhangs) {
    // B is A plus a strip beyond x = 1: A -> B is 0, B -> A reaches the strip's far edge.
    const Surface a = test::flat_grid(10, 1.0, 0.0);
    Surface b = test::flat_grid(10, 1.0, 0.0);
    for (auto& p : b.points) p[0] *= 1.5;
    const SurfaceDeviation d = deviation(a, b);
    EXPECT_NEAR(d.max_a_to_b, 0.0, 1e-15);
    EXPECT_NEAR(d.max_b_to_a, 0.5, 1e-15);
    EXPECT_NEAR(d.max_distance, 0.5, 1e-15);
    // Mean over B of the distance to A: (1/1.5) * integral_1^1.5 (x - 1) dx = 0.25 / 3, sampled.
    EXPECT_NEAR(d.mean_b_to_a, 0.25 / 3.0, 2e-3);
}

TEST(Deviation, ScaledSpheresAreTheScaleApart) {
    const Surface a = test::icosphere(4, 1.0), b = test::icosphere(4, 1.1);
    const double dmin = min_face_distance(a);
    const SurfaceDeviation d = deviation(a, b);
    // Convex, scaled copies: every distance lies in [0.1 * dmin, 0.1].
    EXPECT_LE(d.max_distance, 0.1 + 1e-12);
    EXPECT_GE(d.max_distance, 0.1 * dmin);
    EXPECT_GE(d.mean_distance, 0.1 * dmin - 1e-12);
    EXPECT_LE(d.mean_distance, 0.1 + 1e-12);
}

TEST(Deviation, CoarseSphereAgainstFineSphereMeasuresTheSagitta) {
    const Surface coarse = test::icosphere(2), fine = test::icosphere(6);
    const double sag = 1.0 - min_face_distance(coarse);
    DeviationOptions o;
    o.samples_per_triangle = 64;
    const SurfaceDeviation d = deviation(coarse, fine, o);
    std::printf("[ deviation ] level 2 vs level 6 sphere: max %.5f (coarse sagitta %.5f), mean %.5f\n", d.max_distance, sag,
                d.mean_distance);
    const double fine_sag = 1.0 - min_face_distance(fine);
    EXPECT_NEAR(d.max_distance, sag, fine_sag + 0.02 * sag);
    EXPECT_LT(d.mean_distance, d.max_distance);
}

TEST(Deviation, ClosestPointOnTriangleMatchesDenseSearch) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 300; ++trial) {
        const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
        const Vec3 c = trial % 10 == 0 ? 0.5 * (a + b) : Vec3{u(rng), u(rng), u(rng)};  // some degenerate
        const Vec3 p{2 * u(rng), 2 * u(rng), 2 * u(rng)};
        const Vec3 q = closest_point_on_triangle(p, a, b, c);
        double dense = std::numeric_limits<double>::infinity();
        const int n = 300;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const Vec3 x = a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a);
                dense = std::min(dense, norm(p - x));
            }
        EXPECT_LE(norm(p - q), dense + 1e-12);
        EXPECT_GE(norm(p - q), dense - 2e-2);
    }
}

TEST(Deviation, TriangleDistanceMatchesBruteForce) {
    const Surface s = test::icosphere(3);
    const TriangleDistance bvh(s.points, s.triangles);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 500; ++i) {
        const Vec3 x{u(rng), u(rng), u(rng)};
        double brute = std::numeric_limits<double>::infinity();
        for (std::size_t f = 0; f < s.triangles.size(); f += 3)
            brute = std::min(brute, norm2(x - closest_point_on_triangle(x, s.points[static_cast<std::size_t>(s.triangles[f])],
                                                                        s.points[static_cast<std::size_t>(s.triangles[f + 1])],
                                                                        s.points[static_cast<std::size_t>(s.triangles[f + 2])])));
        const auto hit = bvh.closest(x, i % 7);
        EXPECT_EQ(hit.dist2, brute);
        EXPECT_EQ(norm2(hit.point - x), hit.dist2);
    }
}

// Points on a face of a moved copy: the face's candidates must hold the nearest
// triangle (a thin shell folds the surface back over itself, so near triangles
// are not always neighbours of the face).
TEST(Deviation, TwinFaceCandidatesFindTheNearestTriangle) {
    Surface s = test::icosphere(3);
    const std::size_t base = s.points.size(), faces = s.triangles.size();
    for (std::size_t v = 0; v < base; ++v) s.points.push_back(0.98 * s.points[v]);  // an inner shell, 2 % inside
    for (std::size_t f = 0; f < faces; f += 3)
        for (int k : {0, 2, 1}) s.triangles.push_back(s.triangles[f + static_cast<std::size_t>(k)] + static_cast<std::int32_t>(base));
    Surface moved = s;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.01, 0.01), bary(0.0, 1.0);
    for (auto& p : moved.points) p = p + Vec3{jitter(rng), jitter(rng), jitter(rng)};
    const TriangleDistance bvh(s.points, s.triangles);
    std::vector<std::int32_t> near;
    std::size_t beyond_neighbours = 0;
    for (std::size_t f = 0; f < moved.triangles.size(); f += 3) {
        const Vec3 &a = moved.points[static_cast<std::size_t>(moved.triangles[f])], &b = moved.points[static_cast<std::size_t>(moved.triangles[f + 1])],
                   &c = moved.points[static_cast<std::size_t>(moved.triangles[f + 2])];
        ASSERT_TRUE(bvh.candidates(static_cast<std::int32_t>(f / 3), a, b, c, near));
        beyond_neighbours += near.size() > 13;
        for (int i = 0; i < 4; ++i) {
            double u = bary(rng), w = bary(rng);
            if (u + w > 1) u = 1 - u, w = 1 - w;
            const Vec3 x = a + u * (b - a) + w * (c - a);
            EXPECT_EQ(bvh.closest_of(x, near).dist2, bvh.closest(x).dist2);
        }
    }
    EXPECT_GT(beyond_neighbours, 0u);  // the shells are close enough to meet in some candidate sets
    EXPECT_FALSE(bvh.candidates(-1, {}, {}, {}, near));
}

// The twin-face search (same triangles on both sides) gives what the general
// search gives for the same surfaces with B's triangles listed in another order.
TEST(Deviation, TwinFacesGiveTheGeneralResult) {
    const Surface a = test::icosphere(3);
    Surface b = a;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> jitter(-0.02, 0.02);
    for (auto& p : b.points) p = p + Vec3{jitter(rng), jitter(rng), jitter(rng)};
    std::vector<std::int32_t> reversed;  // the same faces, last first: not twins
    for (std::size_t f = b.triangles.size(); f >= 3; f -= 3) reversed.insert(reversed.end(), b.triangles.begin() + static_cast<std::ptrdiff_t>(f) - 3, b.triangles.begin() + static_cast<std::ptrdiff_t>(f));
    const SurfaceDeviation twin = deviation(a, b);
    const SurfaceDeviation general = two_sided_distance(a.points, a.triangles, b.points, reversed);
    EXPECT_EQ(twin.max_a_to_b, general.max_a_to_b);
    EXPECT_EQ(twin.max_b_to_a, general.max_b_to_a);
    EXPECT_NEAR(twin.mean_distance, general.mean_distance, 1e-15);  // summed in another order
    EXPECT_EQ(twin.samples, general.samples);
    EXPECT_GT(twin.max_distance, 0.01);
}

TEST(Deviation, VolumeAndArea) {
    const Surface cube = test::cube_surface(3);
    EXPECT_NEAR(enclosed_volume(cube.points, cube.triangles), 1.0, 1e-14);
    EXPECT_NEAR(surface_area(cube.points, cube.triangles), 6.0, 1e-13);
    Surface moved = cube;
    for (auto& p : moved.points) p = p + Vec3{1e6, -3e5, 7e4};
    EXPECT_NEAR(enclosed_volume(moved.points, moved.triangles), 1.0, 1e-9);
    Surface inside = cube;
    for (std::size_t f = 0; f < inside.triangles.size(); f += 3) std::swap(inside.triangles[f + 1], inside.triangles[f + 2]);
    EXPECT_NEAR(enclosed_volume(inside.points, inside.triangles), -1.0, 1e-14);
    const Surface sphere = test::icosphere(5);
    const double v = enclosed_volume(sphere.points, sphere.triangles), exact = 4.0 * std::numbers::pi / 3.0;
    EXPECT_LT(v, exact);
    EXPECT_GT(v, exact * (1 - 3e-3));
    EXPECT_NEAR(surface_area(sphere.points, sphere.triangles), 4 * std::numbers::pi, 4 * std::numbers::pi * 2e-3);
}

TEST(Deviation, EmptySidesAndDegenerateTriangles) {
    const Surface a = test::flat_grid(2, 1.0, 0.0);
    const SurfaceDeviation none = two_sided_distance({}, {}, {}, {});
    EXPECT_EQ(none.max_distance, 0.0);
    const SurfaceDeviation one = two_sided_distance(a.points, a.triangles, {}, {});
    EXPECT_TRUE(std::isinf(one.max_distance));
    Surface d = a;
    d.triangles.insert(d.triangles.end(), {0, 0, 1, 0, 1, 2});  // repeated index skipped; collinear kept
    const SurfaceDeviation same = deviation(a, d);
    EXPECT_NEAR(same.max_distance, 0.0, 1e-15);
}

TEST(Deviation, DeterministicForAnyThreadCountAndFast) {
    Surface a = test::icosphere(6);  // 81 920 triangles
    Surface b = a;
    test::jitter_on_sphere(b, 0.3, 0.01);
    for (auto& p : b.points) p = 1.001 * p;
    DeviationOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const auto t0 = std::chrono::steady_clock::now();
    const SurfaceDeviation d1 = deviation(a, b, one);
    const auto t1 = std::chrono::steady_clock::now();
    const SurfaceDeviation d2 = deviation(a, b, two);
    const auto t2 = std::chrono::steady_clock::now();
    std::printf("[ deviation ] 2 x %zu triangles, %zu queries: %.3f s on 1 thread, %.3f s on 2; max %.3e mean %.3e\n",
                a.triangles.size() / 3, d1.samples, std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count(), d1.max_distance, d1.mean_distance);
    EXPECT_EQ(d1.max_distance, d2.max_distance);
    EXPECT_EQ(d1.mean_distance, d2.mean_distance);
    EXPECT_EQ(d1.rms_distance, d2.rms_distance);
    EXPECT_GT(d1.max_distance, 1e-3);
    EXPECT_LT(std::chrono::duration<double>(t1 - t0).count(), 20.0);  // loose: shared CI machines
}

}  // namespace
}  // namespace dmo
