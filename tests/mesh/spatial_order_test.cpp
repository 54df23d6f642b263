// The internal cache-friendly order: a permutation, spatially coherent, and a
// renumbered mesh that describes the same elements and constraints.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "mesh/spatial_order.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

TEST(SpatialOrder, IsAPermutationAndKeepsNeighboursClose) {
    Mesh m = test::jittered_tet_cube(8, 0.3);
    // Scramble the input numbering so that the order has something to fix.
    std::vector<std::int32_t> scramble(m.points.size());
    for (std::size_t i = 0; i < scramble.size(); ++i) scramble[i] = static_cast<std::int32_t>((i * 7919) % scramble.size());
    ASSERT_EQ(std::set<std::int32_t>(scramble.begin(), scramble.end()).size(), scramble.size());
    const Mesh scrambled = renumbered(m, scramble);
    const std::vector<std::int32_t> order = spatial_order(scrambled.points);
    std::vector<std::int32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], static_cast<std::int32_t>(i));
    // Mean index distance between the vertices of an element drops.
    const auto spread = [](const Mesh& mesh) {
        double sum = 0;
        const auto& n = mesh.blocks[0].nodes;
        for (std::size_t e = 0; e + 4 <= n.size(); e += 4)
            sum += *std::max_element(n.begin() + static_cast<std::ptrdiff_t>(e), n.begin() + static_cast<std::ptrdiff_t>(e + 4)) -
                   *std::min_element(n.begin() + static_cast<std::ptrdiff_t>(e), n.begin() + static_cast<std::ptrdiff_t>(e + 4));
        return sum;
    };
    EXPECT_LT(spread(renumbered(scrambled, order)), spread(scrambled) / 3);
}

TEST(SpatialOrder, RenumberedMeshHasTheSameElementsAndConstraints) {
    Mesh m = test::jittered_tet_cube(4, 0.3);
    m.corners = {0, 5};
    m.required_vertices = {7};
    for (std::size_t v = 0; v < m.points.size(); ++v)
        m.vertex_places.push_back({static_cast<std::int8_t>(v % 4), static_cast<std::int32_t>(v)});
    m.model_curves = {{1, {2, 3}}, {4, {}}};
    m.blocks[0].ref.assign(m.blocks[0].size(), 0);
    for (std::size_t e = 0; e < m.blocks[0].size(); ++e) m.blocks[0].ref[e] = static_cast<std::int32_t>(e);
    const std::vector<std::int32_t> order = spatial_order(m.points);
    const Mesh r = renumbered(m, order);
    ASSERT_EQ(r.points.size(), m.points.size());
    for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(r.points[i], m.points[static_cast<std::size_t>(order[i])]);
    // Each element, mapped back to the input numbering, keeps its nodes (in order) and tag.
    std::set<std::pair<std::array<std::int32_t, 4>, std::int32_t>> before, after;
    for (std::size_t e = 0; e < m.blocks[0].size(); ++e) {
        std::array<std::int32_t, 4> a{}, b{};
        for (int k = 0; k < 4; ++k) {
            a[k] = m.blocks[0].nodes[4 * e + k];
            b[k] = order[static_cast<std::size_t>(r.blocks[0].nodes[4 * e + k])];
        }
        before.insert({a, m.blocks[0].ref[e]});
        after.insert({b, r.blocks[0].ref[e]});
    }
    EXPECT_EQ(before, after);
    EXPECT_EQ(order[static_cast<std::size_t>(r.corners[0])], 0);
    EXPECT_EQ(order[static_cast<std::size_t>(r.corners[1])], 5);
    EXPECT_EQ(order[static_cast<std::size_t>(r.required_vertices[0])], 7);
    // Each vertex keeps its place on the model.
    ASSERT_EQ(r.vertex_places.size(), m.vertex_places.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        EXPECT_EQ(r.vertex_places[i].tag, order[i]);
        EXPECT_EQ(r.vertex_places[i].dim, order[i] % 4);
    }
    ASSERT_EQ(r.model_curves.size(), 2u);
    EXPECT_EQ(r.model_curves[0].points, (std::vector<std::int32_t>{2, 3}));
}

}  // namespace
}  // namespace dmo
