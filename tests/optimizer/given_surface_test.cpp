// DMO on a given surface: every vertex stays on it to rounding, quality rises,
// nothing folds.
#include <gtest/gtest.h>

#include <cmath>

#include "dmo/error.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

double min_of(const std::vector<double>& q) { return *std::min_element(q.begin(), q.end()); }

TEST(GivenSurface, SphereVerticesStayOnTheSphere) {
    Mesh m = test::jittered_icosphere(3, 0.35);
    const double before = min_of(element_qualities(m, Metric::MeanRatio));
    OptimizeOptions o;
    o.surface = std::make_shared<GivenSurface>(GivenSurface::sphere({0, 0, 0}, 1.0));
    const OptimizeReport r = optimize(m, o).report;
    for (const Vec3& p : m.points) EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 1e-12);
    EXPECT_GT(min_of(element_qualities(m, Metric::MeanRatio)), before + 0.1);
    EXPECT_EQ(r.inverted_after, 0u);
    EXPECT_GT(r.vertex_updates, m.points.size());
}

TEST(GivenSurface, CylinderVerticesStayOnTheCylinder) {
    // An open cylinder x^2 + y^2 = 1, z in [0, 1]: a jittered quad-strip triangulation.
    Mesh m;
    const int nu = 24, nz = 8;
    for (int k = 0; k <= nz; ++k)
        for (int i = 0; i < nu; ++i) {
            const double a = 2 * M_PI * (i + (k > 0 && k < nz ? 0.3 * std::sin(7.0 * i + k) : 0.0)) / nu;
            m.points.push_back({std::cos(a), std::sin(a), static_cast<double>(k) / nz});
        }
    ElementBlock b;
    b.type = ElementType::Triangle;
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nu; ++i) {
            const std::int32_t a = k * nu + i, c = k * nu + (i + 1) % nu, d = (k + 1) * nu + i, e = (k + 1) * nu + (i + 1) % nu;
            b.nodes.insert(b.nodes.end(), {a, c, e, a, e, d});
        }
    m.blocks.push_back(b);
    const Mesh input = m;
    OptimizeOptions o;
    o.surface = std::make_shared<GivenSurface>(GivenSurface::parse("cylinder:0,0,0,0,0,1,1"));
    optimize(m, o);
    for (std::size_t v = 0; v < m.points.size(); ++v) {
        const Vec3& p = m.points[v];
        EXPECT_NEAR(std::hypot(p[0], p[1]), 1.0, 1e-12);
        if (input.points[v][2] == 0 || input.points[v][2] == 1) {
            EXPECT_EQ(p, input.points[v]);  // open boundary held
        }
    }
    EXPECT_GT(min_of(element_qualities(m, Metric::MeanRatio)), min_of(element_qualities(input, Metric::MeanRatio)));
}

TEST(GivenSurface, ParseRejectsBadSpecs) {
    EXPECT_THROW(GivenSurface::parse("torus:1,2"), OptionError);
    EXPECT_THROW(GivenSurface::parse("sphere:0,0,0"), OptionError);
    EXPECT_THROW(GivenSurface::parse("sphere:0,0,x,1"), OptionError);
    EXPECT_THROW(GivenSurface::parse("sphere:0,0,0,-1"), OptionError);
    EXPECT_NO_THROW(GivenSurface::parse("plane:0,0,0,0,0,1"));
}

TEST(GivenSurface, ImplicitSphereProjects) {
    const GivenSurface s = GivenSurface::implicit([](const Vec3& x) { return x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 4; },
                                                  [](const Vec3& x) { return Vec3{2 * x[0], 2 * x[1], 2 * x[2]}; });
    const Vec3 p = s.project({1.0, 1.2, 1.9});
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 2.0, 1e-12);
}

}  // namespace
}  // namespace dmo
