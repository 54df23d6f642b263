#include "surface/surface_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "dmo/error.hpp"
#include "mesh/vec.hpp"
#include "surface/surface_meshes.hpp"

namespace dmo {
namespace {

using test::Surface;

SurfaceModel model_of(const Surface& s, const SurfaceModelOptions& o = {}) { return SurfaceModel(s.points, s.triangles, o); }

bool finite(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

double mean_edge(const SurfaceModel& m) {
    double sum = 0;
    for (std::size_t k = 0; k < m.vertex_count(); ++k) sum += m.edge_scale(static_cast<std::int32_t>(k));
    return sum / static_cast<double>(m.vertex_count());
}

void expect_finite_everywhere(const SurfaceModel& m);

// Largest | |s(k, u, v)| - 1 | over all vertices and 8 directions at radius `fraction` * reach(k).
double sphere_error(const SurfaceModel& m, double fraction) {
    double worst = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k)
        for (int d = 0; d < 8; ++d) {
            const double phi = std::numbers::pi * d / 4 + 0.1, r = fraction * m.reach(k);
            const Vec3 p = m.surface_point(k, r * std::cos(phi), r * std::sin(phi));
            worst = std::max(worst, std::abs(norm(p) - 1.0));
        }
    return worst;
}

// ---------------------------------------------------------------------------
// Smooth estimation on the sphere

TEST(SurfaceModel, SphereInterpolatesVerticesAndFramesAreOrthonormal) {
    const SurfaceModel m = model_of(test::icosphere(3));
    EXPECT_EQ(m.counts().smooth, m.vertex_count());
    EXPECT_EQ(m.counts().feature_edges, 0u);
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        const Frame& f = m.frame(k);
        const Vec3 p = m.surface_point(k, 0, 0);
        EXPECT_LE(norm(p - f.origin), 1e-15 * norm(f.origin));
        EXPECT_EQ(m.surface_normal(k, 0, 0), f.normal);
        EXPECT_NEAR(norm(f.normal), 1, 1e-14);
        EXPECT_NEAR(norm(f.t1), 1, 1e-14);
        EXPECT_NEAR(dot(f.normal, f.t1), 0, 1e-14);
        EXPECT_LE(norm(f.t2 - cross(f.normal, f.t1)), 1e-15);
        EXPECT_GT(dot(f.normal, f.origin), 0.99);  // outward, close to radial
        const auto uv = m.parameters(k, f.origin);
        EXPECT_EQ(uv[0], 0.0);
        EXPECT_EQ(uv[1], 0.0);
    }
}

TEST(SurfaceModel, SphereErrorDropsCubically) {
    double previous = 0, previous_h = 0;
    for (int level = 2; level <= 5; ++level) {
        const SurfaceModel m = model_of(test::icosphere(level));
        const double h = mean_edge(m);
        const double e_half = sphere_error(m, 0.5), e_full = sphere_error(m, 1.0);
        std::printf("[ sphere ] level %d h %.4f  max error at 0.5 reach %.3e (%.3e h^3)  at 1.0 reach %.3e\n", level, h, e_half,
                    e_half / (h * h * h), e_full);
        EXPECT_LT(e_half, 0.05 * h * h * h);
        EXPECT_LT(e_full, 0.2 * h * h * h);
        if (level > 2) {
            const double order = std::log(previous / e_half) / std::log(previous_h / h);
            std::printf("[ sphere ]   observed order %.2f\n", order);
            EXPECT_GT(order, 2.7);
        }
        previous = e_half;
        previous_h = h;
    }
}

TEST(SurfaceModel, SphereNormalsFollowTheSurface) {
    const SurfaceModel m = model_of(test::icosphere(4));
    const double h = mean_edge(m);
    double worst = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k)
        for (int d = 0; d < 6; ++d) {
            const double phi = std::numbers::pi * d / 3, r = 0.5 * m.reach(k);
            const Vec3 p = m.surface_point(k, r * std::cos(phi), r * std::sin(phi));
            const Vec3 n = m.surface_normal(k, r * std::cos(phi), r * std::sin(phi));
            worst = std::max(worst, norm(n - normalized(p)));
        }
    std::printf("[ sphere ] level 4 normal error %.3e (%.3f h^2)\n", worst, worst / (h * h));
    EXPECT_LT(worst, 0.1 * h * h);
}

TEST(SurfaceModel, NeighbouringPatchesAgree) {
    const SurfaceModel m = model_of(test::icosphere(4));
    const double h = mean_edge(m);
    // gap: a point of k's estimate, re-evaluated from j, moves by the surfaces' disagreement.
    // offset: the same world point q maps to slightly different surface points from k and j
    // (vertical projection along different normals), a parametrisation difference ~ h^3.
    double gap = 0, offset = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k)
        for (std::int32_t j = 0; j < static_cast<std::int32_t>(m.vertex_count()); ++j) {
            if (j == k || norm(m.frame(j).origin - m.frame(k).origin) > 1.2 * h) continue;
            for (double s : {0.25, 0.5}) {
                const Vec3 q = (1 - s) * m.frame(k).origin + s * m.frame(j).origin;  // chord point, off the surface
                const auto uk = m.parameters(k, q), uj = m.parameters(j, q);
                const Vec3 pk = m.surface_point(k, uk[0], uk[1]);
                offset = std::max(offset, norm(pk - m.surface_point(j, uj[0], uj[1])));
                const auto back = m.parameters(j, pk);
                gap = std::max(gap, norm(pk - m.surface_point(j, back[0], back[1])));
            }
        }
    std::printf("[ sphere ] level 4 neighbouring estimates: surface gap %.3e (%.2e h), parametrisation offset %.3e (%.2e h)\n",
                gap, gap / h, offset, offset / h);
    EXPECT_LT(gap, 5e-5 * h);
    EXPECT_LT(offset, 2e-3 * h);
}

TEST(SurfaceModel, EstimateIsContinuousInParameters) {
    const SurfaceModel m = model_of(test::icosphere(3));
    const double h = mean_edge(m);
    // Small parameter steps give small, proportional moves (no jumps anywhere on the disc).
    for (std::int32_t k = 0; k < 12; ++k)
        for (int i = 0; i <= 200; ++i) {
            const double r = m.reach(k) * i / 200.0, du = 1e-7 * h;
            const Vec3 a = m.surface_point(k, r, 0.3 * r), b = m.surface_point(k, r + du, 0.3 * r);
            EXPECT_LT(norm(b - a), 1.5 * du);
        }
}

TEST(SurfaceModel, JitteredSphereStaysAccurateAndRefinedNormalsHelp) {
    Surface s = test::icosphere(4);
    test::jitter_on_sphere(s, 0.25, 0.075);  // h of level 4
    SurfaceModelOptions plain;
    plain.refine_normals = false;
    const SurfaceModel refined = model_of(s), angle = model_of(s, plain);
    const double h = mean_edge(refined);
    double n_ref = 0, n_ang = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(refined.vertex_count()); ++k) {
        const Vec3 truth = normalized(refined.frame(k).origin);
        n_ref = std::max(n_ref, norm(refined.frame(k).normal - truth));
        n_ang = std::max(n_ang, norm(angle.frame(k).normal - truth));
    }
    const double e_ref = sphere_error(refined, 0.5), e_ang = sphere_error(angle, 0.5);
    std::printf(
        "[ jittered sphere ] h %.4f  normal error: jet %.3e angle-weighted %.3e;  surface error at 0.5 reach: jet %.3e "
        "angle-weighted %.3e\n",
        h, n_ref, n_ang, e_ref, e_ang);
    EXPECT_LT(n_ref, n_ang);
    EXPECT_LT(e_ref, e_ang);
    EXPECT_LT(e_ref, 0.1 * h * h * h);
}

TEST(SurfaceModel, FoldedInputStaysBounded) {
    // Jitter of 0.6 edge lengths folds triangles: the result is rough but finite and near the surface.
    Surface s = test::icosphere(4);
    test::jitter_on_sphere(s, 0.6, 0.075);
    const SurfaceModel m = model_of(s);
    const double h = mean_edge(m);
    const double e = sphere_error(m, 0.5);
    std::printf("[ folded sphere ] kinds %zu/%zu/%zu, surface error at 0.5 reach %.3e (%.2f h)\n", m.counts().smooth,
                m.counts().feature, m.counts().corner, e, e / h);
    EXPECT_LT(e, 2 * h);
    expect_finite_everywhere(m);
}

// ---------------------------------------------------------------------------
// Features

TEST(FeatureDetection, CubeKinds) {
    const int n = 8;
    const SurfaceModel m = model_of(test::cube_surface(n));
    std::size_t corners = 0, features = 0, smooth = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        const Vec3 p = m.frame(k).origin;
        int on_side = 0;
        for (double c : p) on_side += c == 0.0 || c == 1.0;
        const SurfaceVertexKind expected = on_side == 3   ? SurfaceVertexKind::Corner
                                           : on_side == 2 ? SurfaceVertexKind::Feature
                                                          : SurfaceVertexKind::Smooth;
        EXPECT_EQ(m.kind(k), expected) << "vertex " << k;
        corners += on_side == 3;
        features += on_side == 2;
        smooth += on_side == 1;
    }
    EXPECT_EQ(corners, 8u);
    EXPECT_EQ(features, 12u * (n - 1));
    EXPECT_EQ(smooth, 6u * (n - 1) * (n - 1));
    EXPECT_EQ(m.counts().feature_edges, 12u * n);
    EXPECT_EQ(m.counts().feature_lines, 12u);
    EXPECT_EQ(m.counts().boundary_edges, 0u);
    EXPECT_EQ(m.counts().reoriented_faces, 0u);
}

TEST(FeatureDetection, PaperRuleFreezesFacesOfFeatureVertices) {
    SurfaceModelOptions o;
    o.freeze_feature_faces = true;
    const Surface s = test::cube_surface(8);
    const SurfaceModel m = model_of(s, o), base = model_of(s);
    std::size_t frozen_faces = 0;
    for (std::size_t f = 0; f < s.triangles.size(); f += 3) {
        bool all = true;
        for (int i = 0; i < 3; ++i)
            all = all && base.kind(s.triangles[f + static_cast<std::size_t>(i)]) != SurfaceVertexKind::Smooth;
        if (!all) continue;
        ++frozen_faces;
        for (int i = 0; i < 3; ++i) EXPECT_EQ(m.kind(s.triangles[f + static_cast<std::size_t>(i)]), SurfaceVertexKind::Corner);
    }
    EXPECT_GT(frozen_faces, 0u);  // the corner faces of this triangulation
    EXPECT_GT(m.counts().corner, 8u);
    EXPECT_LT(m.counts().corner, 8u + 24u);
    // On a 2 x 2 cube the rule freezes every feature vertex; the default keeps them sliding.
    SurfaceModel coarse_rule = model_of(test::cube_surface(2), o), coarse = model_of(test::cube_surface(2));
    EXPECT_EQ(coarse_rule.counts().feature, 0u);
    EXPECT_EQ(coarse.counts().feature, 12u);
}

TEST(FeatureDetection, FeatureAngleThreshold) {
    // Cylinder with 8 segments: side edges turn by 45 degrees.
    const Surface s = test::open_cylinder(8, 4);
    SurfaceModelOptions low, high;
    low.feature_angle = 30;
    high.feature_angle = 50;
    high.corner_angle = 50;
    const SurfaceModel a = model_of(s, low), b = model_of(s, high);
    EXPECT_EQ(b.counts().smooth, 8u * 3);
    EXPECT_EQ(b.counts().feature, 16u);  // both rims (turn 45 < 50)
    EXPECT_EQ(a.counts().smooth, 0u);    // vertical edges become creases
    EXPECT_EQ(a.counts().boundary_edges, 16u);
}

TEST(FeatureDetection, OpenCylinderBoundaryAndFeatureLines) {
    const int segments = 32;
    const Surface s = test::open_cylinder(segments, 8);
    const SurfaceModel m = model_of(s);
    EXPECT_EQ(m.counts().boundary_edges, 2u * segments);
    EXPECT_EQ(m.counts().feature_lines, 2u);
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        const Vec3 p = m.frame(k).origin;
        const bool rim = p[2] == 0.0 || p[2] == 1.0;
        EXPECT_EQ(m.kind(k), rim ? SurfaceVertexKind::Feature : SurfaceVertexKind::Smooth);
        if (!rim) continue;
        // Both feature neighbours lie on the same rim.
        for (int i = 0; i < 2; ++i) EXPECT_EQ(m.frame(m.feature_neighbor(k, i)).origin[2], p[2]);
    }
}

TEST(FeatureDetection, CylinderRimOrientationIsConsistent) {
    const SurfaceModel m = model_of(test::open_cylinder(16, 3));
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        if (m.kind(k) != SurfaceVertexKind::Feature) continue;
        const std::int32_t f = m.feature_neighbor(k, 0), b = m.feature_neighbor(k, 1);
        EXPECT_EQ(m.feature_neighbor(f, 1), k);
        EXPECT_EQ(m.feature_neighbor(b, 0), k);
    }
}

TEST(SurfaceModel, CubeSmoothVerticesStayOnTheirFace) {
    const SurfaceModel m = model_of(test::cube_surface(8));
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        if (m.kind(k) != SurfaceVertexKind::Smooth) continue;
        const Vec3 p = m.frame(k).origin;
        int axis = 0;
        for (int a = 0; a < 3; ++a)
            if (p[a] == 0.0 || p[a] == 1.0) axis = a;
        for (int d = 0; d < 8; ++d) {
            const double phi = std::numbers::pi * d / 4, r = 1.5 * m.reach(k);
            const Vec3 s = m.surface_point(k, r * std::cos(phi), r * std::sin(phi));
            EXPECT_NEAR(s[axis], p[axis], 1e-14);
            const Vec3 nrm = m.surface_normal(k, r * std::cos(phi), r * std::sin(phi));
            EXPECT_NEAR(std::abs(nrm[axis]), 1.0, 1e-14);
        }
    }
}

TEST(SurfaceModel, SectorPatchesDoNotBlendAcrossCreases) {
    // Cylinder with caps would be ideal; a cube's feature vertices have one planar patch per side.
    const SurfaceModel m = model_of(test::cube_surface(6));
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        if (m.kind(k) == SurfaceVertexKind::Smooth) continue;
        // Directions into each adjacent side give points on that side's plane.
        const Frame& f = m.frame(k);
        for (int d = 0; d < 16; ++d) {
            const double phi = std::numbers::pi * d / 8 + 0.05, r = 0.5 * m.reach(k);
            const Vec3 s = m.surface_point(k, r * std::cos(phi), r * std::sin(phi));
            ASSERT_TRUE(finite(s));
            int on_plane = 0;
            for (int a = 0; a < 3; ++a)
                if (f.origin[a] == 0.0 || f.origin[a] == 1.0) on_plane += std::abs(s[a] - f.origin[a]) < 1e-13;
            EXPECT_GE(on_plane, 1) << "vertex " << k << " direction " << d;
        }
    }
}

TEST(SurfaceModel, CylinderSurfaceNearRimStaysOnCylinder) {
    const int segments = 32;
    const SurfaceModel m = model_of(test::open_cylinder(segments, 16));
    const double h = 2 * std::sin(std::numbers::pi / segments);
    double worst = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k)
        for (int d = 0; d < 8; ++d) {
            const double phi = std::numbers::pi * d / 4 + 0.2, r = 0.5 * m.reach(k);
            const Vec3 s = m.surface_point(k, r * std::cos(phi), r * std::sin(phi));
            if (s[2] < 0 || s[2] > 1) continue;  // beyond the rim: extrapolation
            worst = std::max(worst, std::abs(std::hypot(s[0], s[1]) - 1.0));
        }
    std::printf("[ cylinder ] surface error %.3e (%.3f h^3)\n", worst, worst / (h * h * h));
    EXPECT_LT(worst, 0.05 * h * h * h);
}

TEST(SurfaceModel, CappedCylinderKeepsCapsFlatAndSidesRound) {
    const int segments = 32;
    const test::Surface s = test::capped_cylinder(segments, 12, 5);
    const SurfaceModel m = model_of(s);
    EXPECT_EQ(m.counts().boundary_edges, 0u);
    EXPECT_EQ(m.counts().feature_lines, 2u);
    EXPECT_EQ(m.counts().feature, 2u * segments);
    EXPECT_EQ(m.counts().corner, 0u);
    const double h = 2 * std::sin(std::numbers::pi / segments);
    double side = 0, cap = 0;
    std::size_t near_rim = 0;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        if (m.kind(k) != SurfaceVertexKind::Smooth) continue;
        const Vec3 o = m.frame(k).origin;
        const bool on_cap = o[2] == 0.0 || o[2] == 1.0;
        const bool next_to_rim = on_cap ? std::hypot(o[0], o[1]) > 0.7 : (o[2] < 0.1 || o[2] > 0.9);
        near_rim += next_to_rim;
        for (int d = 0; d < 12; ++d) {
            const double phi = std::numbers::pi * d / 6 + 0.1, r = 0.75 * m.reach(k);
            const Vec3 p = m.surface_point(k, r * std::cos(phi), r * std::sin(phi));
            if (on_cap) {
                cap = std::max(cap, std::abs(p[2] - o[2]));
            } else if (p[2] >= 0 && p[2] <= 1) {
                side = std::max(side, std::abs(std::hypot(p[0], p[1]) - 1.0));
            }
        }
    }
    std::printf("[ capped cylinder ] cap planes kept to %.1e; side error %.3e (%.4f h^3)\n", cap, side, side / (h * h * h));
    EXPECT_GT(near_rim, 0u);
    EXPECT_LT(cap, 1e-14);
    EXPECT_LT(side, 0.05 * h * h * h);
}

// ---------------------------------------------------------------------------
// Nearest original vertex

std::int32_t brute_nearest(const SurfaceModel& m, const Vec3& x, std::int32_t hint, bool same_kind) {
    std::int32_t best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::int32_t j = 0; j < static_cast<std::int32_t>(m.vertex_count()); ++j) {
        if (same_kind && m.kind(j) != m.kind(hint)) continue;
        const double d = norm2(x - m.frame(j).origin);
        if (d < best_d) best_d = d, best = j;
    }
    return best;
}

TEST(SurfaceModel, NearestOriginalMatchesBruteForceOnSphere) {
    const SurfaceModel m = model_of(test::icosphere(4));
    const double h = mean_edge(m);
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0, 1);
    std::uniform_int_distribution<std::int32_t> pick(0, static_cast<std::int32_t>(m.vertex_count()) - 1);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 dir = normalized({g(rng), g(rng), g(rng)});
        const double off = (i % 3 == 0 ? 0.5 : 0.1) * h * g(rng);
        const Vec3 x = (1 + off) * dir;
        const std::int32_t hint = i % 2 ? pick(rng) : brute_nearest(m, -1.0 * x, 0, false);  // random or antipodal
        const std::int32_t got = m.nearest_original(x, hint, true);
        const std::int32_t want = brute_nearest(m, x, hint, false);
        EXPECT_EQ(norm2(x - m.frame(got).origin), norm2(x - m.frame(want).origin)) << "sample " << i;
    }
}

TEST(SurfaceModel, NearestOriginalRespectsClassesOnCube) {
    const SurfaceModel m = model_of(test::cube_surface(8));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    std::uniform_int_distribution<std::int32_t> pick(0, static_cast<std::int32_t>(m.vertex_count()) - 1);
    for (int i = 0; i < 2000; ++i) {
        const Vec3 x{u(rng), u(rng), u(rng)};
        const std::int32_t hint = pick(rng);
        const std::int32_t any = m.nearest_original(x, hint, false);
        EXPECT_EQ(norm2(x - m.frame(any).origin), norm2(x - m.frame(brute_nearest(m, x, hint, false)).origin));
        const std::int32_t same = m.nearest_original(x, hint, true);
        EXPECT_EQ(m.kind(same), m.kind(hint));
        // Same class: same side for smooth, same edge line for features.
        if (m.kind(hint) == SurfaceVertexKind::Smooth) {
            const Vec3 a = m.frame(hint).origin, b = m.frame(same).origin;
            bool shared_side = false;
            for (int c = 0; c < 3; ++c) shared_side = shared_side || ((a[c] == 0.0 || a[c] == 1.0) && a[c] == b[c]);
            EXPECT_TRUE(shared_side);
        }
        if (m.kind(hint) == SurfaceVertexKind::Corner) {
            EXPECT_EQ(norm2(x - m.frame(same).origin), norm2(x - m.frame(brute_nearest(m, x, hint, true)).origin));
        }
    }
}

TEST(SurfaceModel, NearestOriginalOnThinPlate) {
    // Two parallel sheets 0.01 apart: greedy walks from the wrong sheet must not stall.
    Surface a = test::flat_grid(20, 1.0, 0.0), b = test::flat_grid(20, 1.0, 0.01);
    Surface s = a;
    const auto offset = static_cast<std::int32_t>(a.points.size());
    s.points.insert(s.points.end(), b.points.begin(), b.points.end());
    for (std::size_t i = 0; i < b.triangles.size(); i += 3)
        s.triangles.insert(s.triangles.end(),
                           {b.triangles[i] + offset, b.triangles[i + 1] + offset, b.triangles[i + 2] + offset});
    const SurfaceModel m = model_of(s);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0), z(-0.002, 0.012);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 x{u(rng), u(rng), z(rng)};
        const std::int32_t hint = static_cast<std::int32_t>(rng() % m.vertex_count());
        const std::int32_t got = m.nearest_original(x, hint, false);
        EXPECT_EQ(norm2(x - m.frame(got).origin), norm2(x - m.frame(brute_nearest(m, x, hint, false)).origin));
    }
}

// ---------------------------------------------------------------------------
// Robustness

void expect_finite_everywhere(const SurfaceModel& m) {
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        const Frame& f = m.frame(k);
        ASSERT_TRUE(finite(f.normal) && finite(f.t1) && finite(f.t2)) << "vertex " << k;
        EXPECT_GT(m.edge_scale(k), 0);
        for (int d = 0; d < 8; ++d) {
            const double phi = std::numbers::pi * d / 4, r = m.reach(k) + m.edge_scale(k);
            EXPECT_TRUE(finite(m.surface_point(k, r * std::cos(phi), r * std::sin(phi)))) << "vertex " << k;
            EXPECT_TRUE(finite(m.surface_normal(k, r * std::cos(phi), r * std::sin(phi)))) << "vertex " << k;
        }
        EXPECT_EQ(m.surface_point(k, 0, 0), f.origin);
    }
}

TEST(SurfaceModel, LowValenceAndTinySurfacesGiveNoNaN) {
    SurfaceModelOptions loose;
    loose.feature_angle = 89;  // tetrahedron (70.5 degree dihedral... normals 109.5 apart) stays sharp
    const Surface tet{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}};
    const Surface octa{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                       {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5}};
    const Surface one{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}};
    const Surface fin{{{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 1, 1e-9}}, {0, 1, 2, 1, 0, 3}};
    const Surface degenerate{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}, {0, 0, 0}},
                             {0, 1, 2, 1, 3, 2, 1, 1, 2, 3, 4, 2, 0, 5, 1}};
    for (const Surface* s : {&tet, &octa, &one, &fin, &degenerate}) {
        for (const SurfaceModelOptions& o : {SurfaceModelOptions{}, loose}) {
            const SurfaceModel m = model_of(*s, o);
            expect_finite_everywhere(m);
        }
    }
    const SurfaceModel octa_smooth = model_of(octa, [] {
        SurfaceModelOptions o;
        o.feature_angle = 80;  // octahedron normals are 70.5 degrees apart
        return o;
    }());
    EXPECT_EQ(octa_smooth.counts().smooth, 6u);
    EXPECT_EQ(SurfaceModel(one.points, one.triangles).counts().corner, 3u);  // two boundary edges in one face
}

TEST(SurfaceModel, IsolatedVerticesAndEmptyInput) {
    Surface s = test::icosphere(1);
    s.points.push_back({5, 5, 5});
    const SurfaceModel m = model_of(s);
    const auto lonely = static_cast<std::int32_t>(s.points.size() - 1);
    EXPECT_EQ(m.kind(lonely), SurfaceVertexKind::Corner);
    expect_finite_everywhere(m);
    // The isolated vertex is nearest to (4, 4, 4) but not on the surface: the
    // nearest vertex of a triangle answers; asked from itself, it answers itself.
    std::int32_t on_surface = 0;
    for (std::int32_t v = 0; v < lonely; ++v)
        if (norm(s.points[static_cast<std::size_t>(v)] - Vec3{4, 4, 4}) < norm(s.points[static_cast<std::size_t>(on_surface)] - Vec3{4, 4, 4}))
            on_surface = v;
    EXPECT_EQ(m.nearest_original({4, 4, 4}, 0, false), on_surface);
    EXPECT_EQ(m.nearest_original({4, 4, 4}, -1), on_surface);
    EXPECT_EQ(m.nearest_original({4, 4, 4}, lonely), lonely);
    const SurfaceModel empty({}, {});
    EXPECT_EQ(empty.nearest_original({0, 0, 0}, 0), -1);
    EXPECT_THROW(SurfaceModel(s.points, {0, 1}), InputError);
    EXPECT_THROW(SurfaceModel(s.points, {0, 1, 999}), InputError);
    EXPECT_THROW(SurfaceModel(s.points, s.triangles, {}, {0}), InputError);
    EXPECT_THROW(SurfaceModel(s.points, s.triangles, {}, {}, {-1}), InputError);
}

TEST(FeatureDetection, InconsistentOrientationIsRepaired) {
    Surface s = test::icosphere(3);
    for (std::size_t f = 0; f < s.triangles.size() / 3; f += 7) std::swap(s.triangles[3 * f + 1], s.triangles[3 * f + 2]);
    const SurfaceModel m = model_of(s);
    EXPECT_EQ(m.counts().feature_edges, 0u);
    EXPECT_EQ(m.counts().seam_edges, 0u);
    EXPECT_EQ(m.counts().reoriented_faces, (s.triangles.size() / 3 + 6) / 7);
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k)
        EXPECT_GT(dot(m.frame(k).normal, m.frame(k).origin), 0.99);
    for (std::int32_t f = 0; f < static_cast<std::int32_t>(s.triangles.size() / 3); ++f) {
        const Vec3& a = s.points[static_cast<std::size_t>(s.triangles[3 * static_cast<std::size_t>(f)])];
        EXPECT_EQ(dot(m.face_normal(f), a) > 0, !m.face_reoriented(f));
    }
    // Flipped everywhere: the majority decides, so all normals point inwards and nothing is "reoriented".
    Surface inside = test::icosphere(2);
    for (std::size_t f = 0; f < inside.triangles.size(); f += 3) std::swap(inside.triangles[f + 1], inside.triangles[f + 2]);
    const SurfaceModel mi = model_of(inside);
    EXPECT_EQ(mi.counts().reoriented_faces, 0u);
    EXPECT_LT(dot(mi.frame(0).normal, mi.frame(0).origin), 0);
}

TEST(FeatureDetection, MoebiusStripHasASeam) {
    const int n = 40;
    Surface s;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2; ++j) {
            const double phi = 2 * std::numbers::pi * i / n, w = 0.3 * (2 * j - 1);
            const Vec3 radial{std::cos(phi), std::sin(phi), 0};
            const Vec3 across = std::cos(phi / 2) * radial + Vec3{0, 0, std::sin(phi / 2)};
            s.points.push_back(Vec3{std::cos(phi), std::sin(phi), 0} + w * across);
        }
    for (int i = 0; i < n; ++i) {
        const std::int32_t a0 = 2 * i, a1 = 2 * i + 1;
        // The last column meets the first with the sides swapped.
        const std::int32_t b0 = i + 1 < n ? 2 * (i + 1) : 1, b1 = i + 1 < n ? 2 * (i + 1) + 1 : 0;
        s.triangles.insert(s.triangles.end(), {a0, b0, b1, a0, b1, a1});
    }
    const SurfaceModel m = model_of(s);
    EXPECT_EQ(m.counts().seam_edges, 1u);
    EXPECT_EQ(m.counts().boundary_edges, 2u * n);
    expect_finite_everywhere(m);
}

TEST(FeatureDetection, NonManifoldAndUserTags) {
    // Three triangles on the edge (0, 1).
    const Surface s{{{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}, {0, 1, 2, 1, 0, 3, 0, 1, 4}};
    const SurfaceModel m = model_of(s);
    EXPECT_EQ(m.counts().non_manifold_edges, 1u);
    EXPECT_EQ(m.counts().boundary_edges, 6u);
    // Vertices 0 and 1 have 1 non-manifold + 3 boundary edges: corners.
    EXPECT_EQ(m.kind(0), SurfaceVertexKind::Corner);
    EXPECT_EQ(m.kind(1), SurfaceVertexKind::Corner);

    // User ridge across a flat grid: a sliding line; a user corner on it splits it.
    const Surface g = test::flat_grid(6, 1.0, 0.0);
    std::vector<std::int32_t> ridge;
    for (std::int32_t i = 0; i < 6; ++i) ridge.insert(ridge.end(), {3 * 7 + i, 3 * 7 + i + 1});
    ridge.insert(ridge.end(), {0, 48});  // not an edge: ignored
    const SurfaceModel r(g.points, g.triangles, {}, ridge, {3 * 7 + 3});
    EXPECT_EQ(r.counts().user_edges_ignored, 1u);
    EXPECT_EQ(r.kind(3 * 7 + 1), SurfaceVertexKind::Feature);
    EXPECT_EQ(r.kind(3 * 7 + 3), SurfaceVertexKind::Corner);
    EXPECT_EQ(r.kind(3 * 7 + 0), SurfaceVertexKind::Corner);  // ridge meets the boundary: 3 feature edges
    EXPECT_EQ(r.kind(2 * 7 + 3), SurfaceVertexKind::Smooth);
    // The smooth vertex below the ridge finds originals on its own side only.
    const std::int32_t got = r.nearest_original({0.5, 0.55, 0}, 2 * 7 + 3, true);
    EXPECT_LT(r.frame(got).origin[1], 0.5);
}

TEST(SurfaceModel, ConstQueriesAreThreadSafeAndDeterministic) {
    const SurfaceModel m = model_of(test::cube_surface(6));
    const auto n = static_cast<std::int32_t>(m.vertex_count());
    std::vector<Vec3> serial(static_cast<std::size_t>(n)), parallel(static_cast<std::size_t>(n));
    auto work = [&](std::int32_t k) {
        const double r = 0.4 * m.reach(k);
        const Vec3 p = m.surface_point(k, r, -0.5 * r) + m.surface_normal(k, r, r);
        return p + Vec3{0, 0, static_cast<double>(m.nearest_original(p, (k * 7) % n))};
    };
    for (std::int32_t k = 0; k < n; ++k) serial[static_cast<std::size_t>(k)] = work(k);
#pragma omp parallel for schedule(dynamic, 3) num_threads(4)
    for (std::int32_t k = 0; k < n; ++k) parallel[static_cast<std::size_t>(k)] = work(k);
    EXPECT_EQ(serial, parallel);
    const SurfaceModel again = model_of(test::cube_surface(6));
    for (std::int32_t k = 0; k < n; ++k) EXPECT_EQ(again.surface_point(k, 0.01, 0.02), m.surface_point(k, 0.01, 0.02));
}

TEST(SurfaceModel, ConstructionDoesNotDependOnThreadCount) {
    // Level 5 (10 242 vertices): large enough for the parallel sector and blend-set steps.
    Surface s = test::icosphere(5);
    test::jitter_on_sphere(s, 0.25, 0.075);
    SurfaceModelOptions one, three;
    one.threads = 1;
    three.threads = 3;
    one.feature_angle = three.feature_angle = 20;  // some creases on the jittered sphere: sectors
    const SurfaceModel a = model_of(s, one), b = model_of(s, three);
    EXPECT_GT(a.counts().feature_edges, 0u);
    EXPECT_EQ(a.feature_edges(), b.feature_edges());
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(a.vertex_count()); ++k) {
        ASSERT_EQ(a.kind(k), b.kind(k));
        EXPECT_EQ(a.frame(k).normal, b.frame(k).normal);
        EXPECT_EQ(a.surface_point(k, 0.02, -0.01), b.surface_point(k, 0.02, -0.01));
        EXPECT_EQ(a.nearest_original({0.3, 0.3, 0.9}, k), b.nearest_original({0.3, 0.3, 0.9}, k));
    }
}

// A features-only model finished by complete() is the model built in one go,
// with the same feature edges (given as user edges at angle 180, the way the
// optimizer passes its filtered set).
TEST(SurfaceModel, CompleteEqualsDirectConstruction) {
    const Surface s = test::cube_surface(6);
    SurfaceModelOptions first;
    first.features_only = true;
    SurfaceModel staged(s.points, s.triangles, first);
    std::vector<std::int32_t> edges = staged.feature_edges();
    edges.resize(edges.size() / 2);  // keep only some of the creases
    SurfaceModelOptions only_given;
    only_given.feature_angle = 180.0;
    staged.complete(only_given, edges, {});
    const SurfaceModel direct(s.points, s.triangles, only_given, edges, {});
    EXPECT_THROW(staged.complete(only_given, edges, {}), std::logic_error);
    ASSERT_EQ(staged.feature_edges(), direct.feature_edges());
    EXPECT_EQ(staged.counts().feature_edges, direct.counts().feature_edges);
    EXPECT_EQ(staged.counts().corner, direct.counts().corner);
    EXPECT_EQ(staged.counts().feature_lines, direct.counts().feature_lines);
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(s.points.size()); ++k) {
        ASSERT_EQ(staged.kind(k), direct.kind(k));
        EXPECT_EQ(staged.frame(k).normal, direct.frame(k).normal);
        const Vec3 a = staged.surface_point(k, 0.01, -0.02), b = direct.surface_point(k, 0.01, -0.02);
        EXPECT_EQ(a, b);
        EXPECT_EQ(staged.nearest_original(a, k), direct.nearest_original(b, k));
    }
}

// The batched maps the search uses are the one-point maps up to rounding (the
// vectorised loops may fuse multiply-adds differently): on Smooth vertices
// (their vectorised paths) and on Feature and Corner vertices (the fallback),
// including the vertex itself (u = v = 0).
void expect_near(const Vec3& a, const Vec3& b, double scale) {
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(a[c], b[c], 1e-14 * scale);
}

void expect_batched_maps_equal(const SurfaceModel& m) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(m.vertex_count()); ++k) {
        const double r = 0.6 * m.reach(k);
        std::array<double, 12> us{}, vs{};
        for (std::size_t i = 1; i < us.size(); ++i) us[i] = r * unit(rng), vs[i] = r * unit(rng);
        std::array<Vec3, 12> batch{};
        m.surface_points(k, us.data(), vs.data(), static_cast<int>(us.size()), batch.data());
        const double scale = norm(m.frame(k).origin) + m.reach(k);
        for (std::size_t i = 0; i < us.size(); ++i) {
            SCOPED_TRACE("vertex " + std::to_string(k) + " point " + std::to_string(i));
            expect_near(batch[i], m.surface_point(k, us[i], vs[i]), scale);
        }
        EXPECT_EQ(batch[0], m.frame(k).origin);  // exact at the vertex
        std::array<Vec3, 5 * 7> grid{};
        m.patch_surface_grid(k, us.data(), 5, vs.data(), 7, grid.data());
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 7; ++j) {
                SCOPED_TRACE("vertex " + std::to_string(k) + " grid " + std::to_string(i) + "," + std::to_string(j));
                expect_near(grid[static_cast<std::size_t>(i * 7 + j)],
                            m.patch_surface_point(k, us[static_cast<std::size_t>(i)], vs[static_cast<std::size_t>(j)]), scale);
            }
    }
}

TEST(SurfaceModel, BatchedMapsEqualOnePointMaps) {
    Surface sphere = test::icosphere(3);
    test::jitter_on_sphere(sphere, 0.25, 0.075);
    const SurfaceModel round = model_of(sphere);
    ASSERT_EQ(round.counts().smooth, round.vertex_count());
    expect_batched_maps_equal(round);
    const SurfaceModel cube = model_of(test::cube_surface(6));  // Feature and Corner vertices: the fallback
    ASSERT_GT(cube.counts().feature, 0u);
    ASSERT_GT(cube.counts().corner, 0u);
    ASSERT_GT(cube.counts().smooth, 0u);
    expect_batched_maps_equal(cube);
}

}  // namespace
}  // namespace dmo
