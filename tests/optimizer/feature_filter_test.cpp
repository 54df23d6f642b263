// Which detected creases become features (the rules of significant_features
// in src/optimizer/surface_roles.cpp): on generated meshes, one rule at a time
// (sharp, machined, long on a CAD-like model, and noise dropped), and on real
// meshes (skipped without ../shared/meshes): CAD models keep every crease above
// the feature angle, the wandering creases of organic models are not pinned.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "dmo/io.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "mesh/mesh_utils.hpp"
#include "mesh/topology.hpp"
#include "mesh/vec.hpp"
#include "optimizer/surface_roles.hpp"

namespace dmo {
namespace {

std::string shared(const std::string& file) { return std::string(DMO_SHARED_MESHES) + "/" + file; }

struct Model {
    Topology topology;
    std::unique_ptr<SurfaceModel> model;
};

Model model_of(const Mesh& mesh) {
    Model m;
    m.topology = build_topology(oriented_elements(mesh, detect_frame(mesh)), mesh.points.size());
    m.model = build_surface_model(mesh, m.topology, OptimizeOptions{});
    return m;
}

// Edges whose two faces' normals (in the file's orientation) differ by more than `degrees`.
std::set<std::pair<std::int32_t, std::int32_t>> creases(const Mesh& mesh, double degrees) {
    const std::vector<std::int32_t> t = mesh.elements_of(ElementType::Triangle);
    std::map<std::pair<std::int32_t, std::int32_t>, std::vector<Vec3>> normals;
    for (std::size_t f = 0; f + 3 <= t.size(); f += 3) {
        const Vec3 n = normalized(cross(mesh.points[t[f + 1]] - mesh.points[t[f]], mesh.points[t[f + 2]] - mesh.points[t[f]]));
        for (int j = 0; j < 3; ++j) {
            const std::int32_t a = t[f + j], b = t[f + (j + 1) % 3];
            normals[{std::min(a, b), std::max(a, b)}].push_back(n);
        }
    }
    std::set<std::pair<std::int32_t, std::int32_t>> out;
    for (const auto& [edge, n] : normals)
        if (n.size() == 2 && std::acos(std::clamp(dot(n[0], n[1]), -1.0, 1.0)) * 180.0 / 3.141592653589793 > degrees)
            out.insert(edge);
    return out;
}

std::set<std::pair<std::int32_t, std::int32_t>> features(const SurfaceModel& model) {
    std::set<std::pair<std::int32_t, std::int32_t>> out;
    const auto& e = model.feature_edges();
    for (std::size_t i = 0; i + 1 < e.size(); i += 2) out.insert({std::min(e[i], e[i + 1]), std::max(e[i], e[i + 1])});
    return out;
}

using EdgeSet = std::set<std::pair<std::int32_t, std::int32_t>>;

// Surface of the unit cube, n x n cells of two triangles per face, oriented
// outwards; `lift` moves a vertex (given its grid coordinates) off the cube.
Mesh box(int n, const std::function<Vec3(int, int, int)>& lift) {
    Mesh m;
    std::map<std::array<int, 3>, std::int32_t> index;
    auto vertex = [&](std::array<int, 3> g) {
        const auto [it, added] = index.try_emplace(g, static_cast<std::int32_t>(m.points.size()));
        if (added) m.points.push_back(Vec3{g[0] / double(n), g[1] / double(n), g[2] / double(n)} + lift(g[0], g[1], g[2]));
        return it->second;
    };
    ElementBlock block;
    block.type = ElementType::Triangle;
    for (int axis = 0; axis < 3; ++axis)
        for (int side : {0, n}) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // e_u x e_v = e_axis
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    std::array<std::int32_t, 4> q;
                    const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
                    for (int c = 0; c < 4; ++c) {
                        std::array<int, 3> g{};
                        g[axis] = side, g[u] = i + di[c], g[v] = j + dj[c];
                        q[c] = vertex(g);
                    }
                    if (side == 0) std::swap(q[1], q[3]);  // outwards is -e_axis
                    block.nodes.insert(block.nodes.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
                }
        }
    m.blocks.push_back(std::move(block));
    return m;
}

// Two cones base to base about the z axis (apexes at z = +-height, rim of
// radius 1 at z = 0), `rings` rings of `n` vertices per cone, oriented
// outwards. The rim is a crease of 2 atan(1 / height) degrees (height 2: 53,
// above the feature angle and below twice it; height 0.5: 127); the other edges
// are flatter than the feature angle (for n >= 12). rim_out(j) moves rim vertex
// j outwards (a sharper or flatter rim there).
Mesh bicone(int n, int rings, const std::function<double(int)>& rim_out, double height = 2.0) {
    Mesh m;
    ElementBlock block;
    block.type = ElementType::Triangle;
    m.points.push_back({0, 0, height});
    std::vector<std::vector<std::int32_t>> ring;
    for (int k = 1; k < 2 * rings; ++k) {  // ring `rings` is the rim
        const double r = k <= rings ? double(k) / rings : double(2 * rings - k) / rings;
        const double z = (k <= rings ? height : -height) * (1.0 - r);
        ring.emplace_back();
        for (int j = 0; j < n; ++j) {
            const double phi = 2.0 * std::numbers::pi * j / n, radius = r + (k == rings ? rim_out(j) : 0.0);
            ring.back().push_back(static_cast<std::int32_t>(m.points.size()));
            m.points.push_back({radius * std::cos(phi), radius * std::sin(phi), z});
        }
    }
    m.points.push_back({0, 0, -height});
    const auto bottom = static_cast<std::int32_t>(m.points.size() - 1);
    for (int j = 0; j < n; ++j) {
        const int next = (j + 1) % n;
        block.nodes.insert(block.nodes.end(), {0, ring.front()[j], ring.front()[next]});
        for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
            const auto &a = ring[k], &b = ring[k + 1];
            block.nodes.insert(block.nodes.end(), {a[j], b[j], b[next], a[j], b[next], a[next]});
        }
        block.nodes.insert(block.nodes.end(), {ring.back()[j], bottom, ring.back()[next]});
    }
    m.blocks.push_back(std::move(block));
    return m;
}

// The rim edges of bicone(n, rings, ...).
EdgeSet rim_edges(int n, int rings) {
    EdgeSet out;
    const std::int32_t first = 1 + (rings - 1) * n;
    for (int j = 0; j < n; ++j) {
        const std::int32_t a = first + j, b = first + (j + 1) % n;
        out.insert({std::min(a, b), std::max(a, b)});
    }
    return out;
}

// Sharp: the cube's 90-degree edges are features; a small bump on one face,
// whose creases are above the feature angle but shallow and uneven
// (tessellation noise), is not.
TEST(FeatureFilter, CubeKeepsItsEdgesAndDropsASmallBump) {
    const int n = 8;
    const Mesh mesh = box(n, [&](int i, int j, int k) { return i == 3 && j == 4 && k == n ? Vec3{0, 0, 0.09} : Vec3{0, 0, 0}; });
    const double angle = OptimizeOptions{}.feature_angle;
    const EdgeSet cube = creases(mesh, 89.0), bump = creases(mesh, angle + 1e-6);
    ASSERT_EQ(cube.size(), 12u * n);
    ASSERT_GT(bump.size(), cube.size()) << "the bump has no crease above the feature angle";
    EXPECT_EQ(features(*model_of(mesh).model), cube);
    // The run says so, and how to keep them.
    Mesh moved = mesh;
    OptimizeOptions o;
    o.max_iterations = 1;
    const OptimizeReport r = optimize(moved, o).report;
    const auto said = std::find_if(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
        return w.find("treated as tessellation noise") != std::string::npos && w.find("--min-feature-edges 1") != std::string::npos;
    });
    ASSERT_NE(said, r.warnings.end());
    // The bump's crease vertices on no cube edge, but those that stay corners
    // (on a CAD-like model where creases meet or turn sharply).
    std::set<std::int32_t> on_cube, freed;
    for (const auto& [a, b] : cube) on_cube.insert({a, b});
    const auto model = model_of(mesh).model;
    for (const auto& [a, b] : bump)
        for (std::int32_t v : {a, b})
            if (!cube.count({a, b}) && !on_cube.count(v) && model->kind(v) != SurfaceVertexKind::Corner) freed.insert(v);
    ASSERT_FALSE(freed.empty());
    EXPECT_EQ(said->substr(0, said->find(' ')), std::to_string(freed.size()));
    o.min_feature_edges = 1;
    Mesh kept = mesh;
    for (const std::string& w : optimize(kept, o).report.warnings) EXPECT_EQ(w.find("tessellation noise"), std::string::npos) << w;
}

// Machined: a crease line of one angle (to within 1 degree) is a feature
// though shallow and short; the same line with uneven angles is noise.
TEST(FeatureFilter, ShallowCreaseOfOneAngleIsKeptUnevenOneIsNot) {
    const int n = 12, rings = 3;
    const double angle = OptimizeOptions{}.feature_angle;
    const Mesh even = bicone(n, rings, [](int) { return 0.0; });
    ASSERT_EQ(creases(even, angle + 1e-6), rim_edges(n, rings));
    ASSERT_TRUE(creases(even, 2 * angle).empty());
    EXPECT_EQ(features(*model_of(even).model), rim_edges(n, rings));

    std::mt19937 rng(2);
    std::vector<double> noise(n);
    for (double& d : noise) d = std::uniform_real_distribution<double>(-0.03, 0.03)(rng);
    const Mesh uneven = bicone(n, rings, [&](int j) { return noise[static_cast<std::size_t>(j)]; });
    ASSERT_EQ(creases(uneven, angle + 1e-6), rim_edges(n, rings));
    EXPECT_TRUE(features(*model_of(uneven).model).empty());
}

// Sharp: a short crease line of uneven angles is a feature when its mean angle
// is at least twice the feature angle.
TEST(FeatureFilter, SharpCreaseIsKeptThoughUnevenAndShort) {
    const int n = 12, rings = 3;
    const double angle = OptimizeOptions{}.feature_angle;
    std::mt19937 rng(4);
    std::vector<double> noise(n);
    for (double& d : noise) d = std::uniform_real_distribution<double>(-0.03, 0.03)(rng);
    const Mesh mesh = bicone(n, rings, [&](int j) { return noise[static_cast<std::size_t>(j)]; }, 0.5);
    ASSERT_EQ(creases(mesh, 2 * angle), rim_edges(n, rings));
    ASSERT_EQ(creases(mesh, angle + 1e-6), rim_edges(n, rings));
    EXPECT_EQ(features(*model_of(mesh).model), rim_edges(n, rings));
}

// Long: on a CAD-like model (a long line whose angle changes smoothly) a
// shallow line of min_feature_edges or more edges is a feature, even with
// angles that differ; the same line whose angle jumps from edge to edge
// (an organic model's crease) is not, nor is a shorter smooth one.
TEST(FeatureFilter, LongSmoothShallowCreaseIsKeptWanderingOneIsNot) {
    const int rings = 6;
    const double angle = OptimizeOptions{}.feature_angle;
    const int min_edges = OptimizeOptions{}.min_feature_edges;
    const auto smooth = [](int n) {
        return [n](int j) { return 0.02 * std::sin(2.0 * std::numbers::pi * j / n); };
    };
    std::mt19937 rng(3);
    std::vector<double> noise(static_cast<std::size_t>(min_edges));
    for (double& d : noise) d = std::uniform_real_distribution<double>(-0.04, 0.04)(rng);
    const struct {
        int n;
        std::function<double(int)> lift;
        bool kept;
    } cases[] = {{min_edges, smooth(min_edges), true},
                 {min_edges, [&](int j) { return noise[static_cast<std::size_t>(j)]; }, false},
                 {min_edges - 12, smooth(min_edges - 12), false}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.n);
        const Mesh mesh = bicone(c.n, rings, c.lift);
        ASSERT_EQ(creases(mesh, angle + 1e-6), rim_edges(c.n, rings));
        ASSERT_TRUE(creases(mesh, 2 * angle).empty());
        EXPECT_EQ(features(*model_of(mesh).model), c.kept ? rim_edges(c.n, rings) : EdgeSet{});
    }
}

class CadMeshes : public ::testing::TestWithParam<const char*> {};

TEST_P(CadMeshes, KeepEveryCreaseAboveTheFeatureAngle) {
    const std::string path = shared(GetParam());
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not available";
    const Mesh mesh = read_mesh(path);
    const Model m = model_of(mesh);
    const auto expected = creases(mesh, OptimizeOptions{}.feature_angle + 1e-6);
    const auto kept = features(*m.model);
    std::size_t missing = 0;
    for (const auto& e : expected) missing += kept.count(e) == 0;
    EXPECT_GT(expected.size(), 500u);
    EXPECT_EQ(missing, 0u) << missing << " of " << expected.size() << " creases are not features";
}

// input_wheel: 45-degree chamfers and short sliver-lined creases; fandisk and
// joint: long 90-degree lines.
INSTANTIATE_TEST_SUITE_P(Shared, CadMeshes, ::testing::Values("input_wheel.off", "fandisk_aimatshape.off", "joint.obj"));

TEST(OrganicMeshes, WanderingCreasesAreNotPinned) {
    // rocker-arm: 148 small groups of 40-50 degree creases on a coarse smooth
    // part; pinning them holds its worst triangle at 0.105 (the paper's DMO
    // reaches 0.599). armadillo.obj: a 3-edge cycle around a sliver.
    for (const char* file : {"rocker-arm.off", "armadillo.obj"}) {
        const std::string path = shared(file);
        if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not available";
        const Mesh mesh = read_mesh(path);
        EXPECT_GT(creases(mesh, 40.0).size(), 0u) << file;
        EXPECT_EQ(features(*model_of(mesh).model).size(), 0u) << file;
    }
}

}  // namespace
}  // namespace dmo
