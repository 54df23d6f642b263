#include <gtest/gtest.h>

#include "io/surface_io_helpers.hpp"

namespace dmo {
namespace {

using namespace surface_test;

TEST(ObjIo, RoundTripTrianglesIsExact) {
    const Mesh mesh = exact_triangles();
    const Mesh back = round_trip(mesh, "tri.obj");
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
}

TEST(ObjIo, RoundTripMixedFacesLinesAndPoints) {
    Mesh mesh = mixed_surface();
    mesh.blocks.push_back(make_block(ElementType::Line, {0, 1, 1, 2, 2, 0}));
    mesh.blocks.push_back(make_block(ElementType::Point, {4, 5}));
    const Mesh back = round_trip(mesh, "mixed.obj");
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
    const Mesh quads = quad_strip();
    expect_same_blocks(quads, round_trip(quads, "quads.obj"), false);
}

TEST(ObjIo, IndexFormsAndIgnoredStatements) {
    const Mesh mesh = read_text("forms.obj",
                                "# comment\n"
                                "mtllib x.mtl\n"
                                "o object\n"
                                "g group\n"
                                "s 1\n"
                                "v 0 0 0\n"
                                "v 1 0 0 1.0\n"
                                "v 0 1 0 0.5 0.5 0.5\n"
                                "v 1 1 0\n"
                                "vt 0 0\n"
                                "vn 0 0 1\n"
                                "usemtl m\n"
                                "f 1/1 2/1 3/1\n"
                                "f 2//1 4//1 3//1\n"
                                "f -4/1/1 -3/1/1 -1/1/1 -2/1/1\n"
                                "l 1 2 4\n"
                                "p -1\n"
                                "sm 1 2\n"
                                "c 3 2.5\n");
    ASSERT_EQ(mesh.points.size(), 4u);
    ASSERT_EQ(mesh.blocks.size(), 4u);
    EXPECT_EQ(mesh.blocks[0].type, ElementType::Triangle);
    EXPECT_EQ(mesh.blocks[0].nodes, (std::vector<std::int32_t>{0, 1, 2, 1, 3, 2}));
    EXPECT_EQ(mesh.blocks[1].type, ElementType::Quad);
    EXPECT_EQ(mesh.blocks[1].nodes, (std::vector<std::int32_t>{0, 1, 3, 2}));
    EXPECT_EQ(mesh.blocks[2].type, ElementType::Line);
    EXPECT_EQ(mesh.blocks[2].nodes, (std::vector<std::int32_t>{0, 1, 1, 3}));
    EXPECT_EQ(mesh.blocks[3].type, ElementType::Point);
    EXPECT_EQ(mesh.blocks[3].nodes, (std::vector<std::int32_t>{3}));
}

TEST(ObjIo, ForwardReferencesAreCheckedAtTheEnd) {
    const Mesh mesh = read_text("forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_EQ(mesh.count_of(ElementType::Triangle), 1u);
    EXPECT_TRUE(read_error_contains("forward_bad.obj", "v 0 0 0\nf 1 2 3\nv 1 0 0\n", "forward_bad.obj:2: vertex index 3 out of range"));
}

TEST(ObjIo, ErrorsNameTheLineAndProblem) {
    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 2 2 0\n";
    EXPECT_TRUE(read_error_contains("pent.obj", three + "f 1 2 3 4 5\n", "pent.obj:6: unsupported polygon with 5 vertices"));
    EXPECT_TRUE(read_error_contains("zero.obj", three + "f 0 1 2\n", "zero.obj:6: vertex index 0 is invalid"));
    EXPECT_TRUE(read_error_contains("rel.obj", three + "f -1 -2 -6\n", "rel.obj:6: relative vertex index -6"));
    EXPECT_TRUE(read_error_contains("nan.obj", "v 0 inf 0\n", "nan.obj:1:"));
    EXPECT_TRUE(read_error_contains("two.obj", three + "f 1 2\n", "face with 2 vertices"));
    EXPECT_TRUE(read_error_contains("bad.obj", three + "f 1 x 3\n", "expected a vertex index, found 'x'"));
    EXPECT_TRUE(read_error_contains("empty.obj", "# nothing\n", "no vertices"));
}

TEST(ObjIo, WriterRejectsTetrahedra) {
    EXPECT_THROW(write_mesh(temp_path("tet.obj"), tet_mesh_with_refs()), OutputError);
}

struct SharedObj {
    const char* file;
    std::size_t vertices;
    std::size_t triangles;
};

class ObjShared : public ::testing::TestWithParam<SharedObj> {};

TEST_P(ObjShared, ReadsManifestCounts) {
    const std::string path = shared_mesh(GetParam().file);
    if (path.empty()) GTEST_SKIP() << "shared meshes not available";
    const Mesh mesh = read_mesh(path);
    EXPECT_EQ(mesh.points.size(), GetParam().vertices);
    EXPECT_EQ(mesh.count_of(ElementType::Triangle), GetParam().triangles);
    EXPECT_EQ(mesh.blocks.size(), 1u);
    const Mesh back = round_trip(mesh, "shared.obj");
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
}

INSTANTIATE_TEST_SUITE_P(ObjSharedMeshes, ObjShared,
                         ::testing::Values(SharedObj{"armadillo.obj", 43243, 86482}, SharedObj{"joint.obj", 20902, 41808}));

}  // namespace
}  // namespace dmo
