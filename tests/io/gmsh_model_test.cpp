// Where the vertices of a Gmsh 4.1 mesh lie on its geometric model
// (Mesh::vertex_places, from the $Nodes entity blocks) and the end points of
// the model curves (Mesh::model_curves, from $Entities).
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "io/formats.hpp"
#include "io/volume_io_helpers.hpp"

namespace dmo {
namespace {

using test::expect_input_error;
using Place = std::pair<int, int>;  // (dim, tag)

std::vector<Place> places(const Mesh& m) {
    std::vector<Place> out;
    for (const ModelPlace& p : m.vertex_places) out.emplace_back(p.dim, p.tag);
    return out;
}

std::vector<std::pair<int, std::vector<std::int32_t>>> curves(const Mesh& m) {
    std::vector<std::pair<int, std::vector<std::int32_t>>> out;
    for (const ModelCurve& c : m.model_curves) out.emplace_back(c.tag, c.points);
    return out;
}

// Four model points, curves listed out of tag order (a closed curve 7 without
// points, curve 1 from point 1 to 2, curve 3 with both bounds signed), a
// surface and a volume. One node on each model point, one on curve 1 (with
// its parametric coordinate), one on the surface, one inside the volume, and
// one on surface 9, which $Entities does not list.
const char* const kModel = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
4 3 1 1
1 0 0 0 0
2 1 0 0 0
3 0 1 0 0
4 0 0 1 0
7 0 0 0 1 1 0 0 0
1 0 0 0 1 0 0 0 2 1 -2
3 0 0 0 1 1 0 0 2 -3 4
1 0 0 0 1 1 0 0 1 1
1 0 0 0 1 1 1 1 5 1 1
$EndEntities
$Nodes
8 8 1 8
0 1 0 1
1
0 0 0
0 2 0 1
2
1 0 0
0 3 0 1
3
0 1 0
0 4 0 1
4
0 0 1
1 1 1 1
5
0.5 0 0 0.5
2 1 0 1
6
0.3 0.3 0
3 1 0 1
7
0.2 0.2 0.2
2 9 0 1
8
0.1 0.4 0
$EndNodes
$Elements
1 5 1 5
3 1 4 5
1 1 5 6 7
2 5 2 6 7
3 2 3 6 7
4 1 5 7 4
5 3 1 8 7
$EndElements
)";

const std::vector<Place> kModelPlaces = {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 1}, {2, 1}, {3, 1}, {2, 9}};
const std::vector<std::pair<int, std::vector<std::int32_t>>> kModelCurves = {{1, {1, 2}}, {3, {3, 4}}, {7, {}}};

TEST(GmshModel, AsciiPlacesAndCurves) {
    const Mesh m = io::read_gmsh(kModel, "model.msh");
    validate(m, "model.msh");
    EXPECT_EQ(places(m), kModelPlaces);
    EXPECT_EQ(curves(m), kModelCurves);
    EXPECT_EQ(m.points[4], (Vec3{0.5, 0, 0}));  // the parametric coordinate is not taken for z
    EXPECT_EQ(m.blocks[0].ref, (std::vector<std::int32_t>(5, 5)));
}

// The writer keeps the node blocks only when $Entities lists each of their
// entities (else Gmsh would refuse the file): surface 9 is listed here.
TEST(GmshModel, BinaryPlacesAndCurves) {
    std::string text = kModel;
    text.replace(text.find("4 3 1 1\n"), 8, "4 3 2 1\n");
    text.replace(text.find("1 0 0 0 1 1 1 1 5 1 1\n"), 0, "9 0 0 0 1 1 0 0 0\n");
    const Mesh ascii = io::read_gmsh(text, "model.msh");
    EXPECT_EQ(places(ascii), kModelPlaces);
    const std::string binary = test::written(io::write_gmsh, ascii, true, "4.1");
    ASSERT_EQ(binary.rfind("$MeshFormat\n4.1 1 8\n", 0), 0u);
    const Mesh m = io::read_gmsh(binary, "model_bin.msh");
    validate(m, "model_bin.msh");
    EXPECT_EQ(places(m), kModelPlaces);
    EXPECT_EQ(curves(m), kModelCurves);
    test::expect_same_points(ascii, m);
}

TEST(GmshModel, UnknownWithoutNodeEntitiesOrEntities) {
    // MSH 2.2 has no node entities, whether hand-written or written from a 4.1 mesh.
    const Mesh v22 = io::read_gmsh(
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
        "$Elements\n1\n1 2 2 0 1 1 2 3\n$EndElements\n",
        "v22.msh");
    EXPECT_TRUE(v22.vertex_places.empty());
    EXPECT_TRUE(v22.model_curves.empty());
    for (bool binary : {false, true}) {
        const Mesh back =
            io::read_gmsh(test::written(io::write_gmsh, io::read_gmsh(kModel, "model.msh"), binary, "2.2"), "back.msh");
        EXPECT_EQ(back.points.size(), 8u);
        EXPECT_TRUE(back.vertex_places.empty());
        EXPECT_TRUE(back.model_curves.empty());
    }
    // MSH 4.1 without $Entities.
    const Mesh bare = io::read_gmsh(
        "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 0 0 3\n1\n2\n3\n"
        "0 0 0\n1 0 0\n0 1 0\n$EndNodes\n$Elements\n1 1 1 1\n2 0 2 1\n1 1 2 3\n$EndElements\n",
        "bare.msh");
    EXPECT_TRUE(bare.vertex_places.empty());
    EXPECT_TRUE(bare.model_curves.empty());
}

// Node tags out of order, with gaps and one beyond 32 bits: each element node
// finds the place of the node its tag names.
TEST(GmshModel, PlacesFollowSparseUnsortedTags) {
    const char* const text = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Entities
2 1 1 1
3 0 0 0 0
7 1 0 0 0
5 0 0 0 1 0 0 0 2 3 -7
1 0 0 0 1 1 0 0 1 5
1 0 0 0 1 1 1 0 1 1
$EndEntities
$Nodes
5 6 3 5000000000
3 1 0 2
5000000000
40
0.25 0.25 0.25
0.2 0.1 0.3
0 7 0 1
7
1 0 0
1 5 0 1
50
0.5 0 0
0 3 0 1
3
0 0 0
2 1 0 1
12
0.3 0.3 0
$EndNodes
$Elements
1 2 1 2
3 1 4 2
1 3 50 12 5000000000
2 7 50 12 40
$EndElements
)";
    const Mesh m = io::read_gmsh(text, "sparse.msh");
    validate(m, "sparse.msh");
    EXPECT_EQ(m.point_ids, (std::vector<std::int64_t>{5000000000, 40, 7, 50, 3, 12}));
    EXPECT_EQ(places(m), (std::vector<Place>{{3, 1}, {3, 1}, {0, 7}, {1, 5}, {0, 3}, {2, 1}}));
    const std::map<std::int64_t, Place> by_tag = {{5000000000, {3, 1}}, {40, {3, 1}}, {7, {0, 7}},
                                                  {50, {1, 5}},         {3, {0, 3}},  {12, {2, 1}}};
    const std::vector<std::int64_t> element_tags = {3, 50, 12, 5000000000, 7, 50, 12, 40};
    ASSERT_EQ(m.blocks.size(), 1u);
    ASSERT_EQ(m.blocks[0].nodes.size(), element_tags.size());
    for (std::size_t k = 0; k < element_tags.size(); ++k) {
        const auto v = static_cast<std::size_t>(m.blocks[0].nodes[k]);
        EXPECT_EQ(m.point_ids[v], element_tags[k]);
        EXPECT_EQ(places(m)[v], by_tag.at(element_tags[k])) << "node tag " << element_tags[k];
    }
    EXPECT_EQ(m.points[3], (Vec3{0.5, 0, 0}));  // tag 50, on curve 5
    EXPECT_EQ(curves(m), (std::vector<std::pair<int, std::vector<std::int32_t>>>{{5, {3, 7}}}));
}

TEST(GmshModel, CurveListedTwiceIsAnError) {
    std::string text = kModel;
    text.replace(text.find("4 3 1 1\n"), 8, "4 4 1 1\n");
    text.replace(text.find("1 0 0 0 1 1 0 0 1 1\n"), 0, "1 0 0 0 1 0 0 0 0\n");
    expect_input_error([&] { io::read_gmsh(text, "twice.msh"); }, "twice.msh: $Entities lists curve 1 twice");
}

TEST(GmshModel, ValidateChecksPlacesAndCurves) {
    Mesh m = test::sample_tet_mesh();
    m.vertex_places.assign(m.points.size(), ModelPlace{2, 4});
    m.model_curves = {{1, {1, 2}}, {4, {}}};
    validate(m, "ok");
    Mesh wrong = m;
    wrong.vertex_places.pop_back();
    expect_input_error([&] { validate(wrong, "m"); },
                       "m: " + std::to_string(m.points.size() - 1) + " vertex places for " +
                           std::to_string(m.points.size()) + " vertices (expected one per vertex, or none)");
    wrong = m;
    wrong.vertex_places[2].dim = 4;
    expect_input_error([&] { validate(wrong, "m"); }, "m: vertex 3 lies on a model entity of dimension 4");
    wrong = m;
    std::swap(wrong.model_curves[0], wrong.model_curves[1]);
    expect_input_error([&] { validate(wrong, "m"); }, "m: model curve 1 is out of order");
    wrong = m;
    wrong.model_curves[1].tag = 1;
    expect_input_error([&] { validate(wrong, "m"); }, "m: model curve 1 is listed twice");
}

}  // namespace
}  // namespace dmo
