// Which detected creases become features, on real meshes (skipped without
// ../shared/meshes): CAD models keep every crease above the feature angle,
// the wandering creases of organic models are not pinned.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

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
    m.topology = build_topology(ElementType::Triangle, oriented_elements(mesh, detect_frame(mesh)), mesh.points.size());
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
