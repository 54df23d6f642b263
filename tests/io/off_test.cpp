#include <gtest/gtest.h>

#include "io/surface_io_helpers.hpp"

namespace dmo {
namespace {

using namespace surface_test;

TEST(OffIo, RoundTripTrianglesIsExact) {
    const Mesh mesh = exact_triangles();
    const Mesh back = round_trip(mesh, "tri.off");
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
}

TEST(OffIo, RoundTripQuadsAndMixedBlocks) {
    for (const Mesh& mesh : {quad_strip(), mixed_surface()}) {
        const Mesh back = round_trip(mesh, "mixed.off");
        expect_same_points(mesh, back);
        expect_same_blocks(mesh, back, false);
    }
}

TEST(OffIo, ReadsCommentsVariantsAndColours) {
    const Mesh mesh = read_text("variants.off",
                                "# a comment\n"
                                "OFF\n"
                                "\n"
                                "4 2 5   # counts\n"
                                "0 0 0\n"
                                "1 0 0\n"
                                "0 1 0 # vertex comment\n"
                                "+1e0 1.5 -2\n"
                                "3 0 1 2 255 0 0\n"
                                "4 0 1 3 2 0.5 0.5 0.5 1\n");
    ASSERT_EQ(mesh.points.size(), 4u);
    EXPECT_EQ(mesh.points[3][2], -2.0);
    ASSERT_EQ(mesh.blocks.size(), 2u);
    EXPECT_EQ(mesh.blocks[0].type, ElementType::Triangle);
    EXPECT_EQ(mesh.blocks[1].type, ElementType::Quad);
    EXPECT_EQ(mesh.blocks[1].nodes, (std::vector<std::int32_t>{0, 1, 3, 2}));
}

TEST(OffIo, ReadsCoffAndNoffByIgnoringExtras) {
    const Mesh coff = read_text("c.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
    EXPECT_EQ(coff.points.size(), 3u);
    EXPECT_EQ(coff.points[1][0], 1.0);
    const Mesh noff = read_text("n.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
    EXPECT_EQ(noff.points[2][1], 1.0);
    EXPECT_EQ(noff.blocks.at(0).size(), 1u);
}

TEST(OffIo, HeaderlessCountsAndMissingEdgeCount) {
    const Mesh a = read_text("noheader.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_EQ(a.points.size(), 3u);
    const Mesh b = read_text("noedges.off", "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 2 1 0\n");
    EXPECT_EQ(b.blocks.at(0).nodes, (std::vector<std::int32_t>{2, 1, 0}));
    const Mesh c = read_text("sameline.off", "OFF 3 1 0 0 0 0 1 0 0 0 1 0 3 0 1 2\n");
    EXPECT_EQ(c.points.size(), 3u);
}

TEST(OffIo, CrLfLineEnds) {
    const Mesh mesh = read_text("crlf.off", "OFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
    EXPECT_EQ(mesh.count_of(ElementType::Triangle), 1u);
}

TEST(OffIo, ErrorsNameTheLineAndProblem) {
    EXPECT_TRUE(read_error_contains("pent.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 2 0\n5 0 1 2 3 4\n", "pent.off:8: face 1: unsupported polygon with 5 vertices"));
    EXPECT_TRUE(read_error_contains("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "range.off:6: vertex index 3"));
    EXPECT_TRUE(read_error_contains("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "nan.off:4:"));
    EXPECT_TRUE(read_error_contains("short.off", "OFF\n3 1 0\n0.0000 0.0000 0.0000\n1.0000 0.0000 0.0000\n", "unexpected end of file"));
    EXPECT_TRUE(read_error_contains("huge.off", "OFF\n2000000000 1 0\n0 0 0\n", "larger than the file could hold"));
    EXPECT_TRUE(read_error_contains("binary.off", "OFF BINARY\n", "binary OFF"));
    EXPECT_TRUE(read_error_contains("hom.off", "4OFF\n", "unsupported OFF variant"));
}

TEST(OffIo, WriterRejectsTetrahedra) {
    const std::string path = temp_path("tet.off");
    try {
        write_mesh(path, tet_mesh_with_refs());
        FAIL() << "expected OutputError";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find("OFF cannot store tetrahedra; use .mesh, .msh, .vtk, .vtu or .node"),
                  std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(OffIo, WriterLeavesOutLinesAndPoints) {
    Mesh mesh = exact_triangles();
    mesh.blocks.insert(mesh.blocks.begin(), make_block(ElementType::Line, {0, 1}));
    mesh.blocks.push_back(make_block(ElementType::Point, {3}));
    const Mesh back = round_trip(mesh, "lines.off");
    ASSERT_EQ(back.blocks.size(), 1u);
    EXPECT_EQ(back.blocks[0].nodes, mesh.blocks[1].nodes);
}

struct SharedOff {
    const char* file;
    std::size_t vertices;
    std::size_t faces;
    ElementType type;
};

class OffShared : public ::testing::TestWithParam<SharedOff> {};

TEST_P(OffShared, ReadsManifestCounts) {
    const SharedOff& expected = GetParam();
    const std::string path = shared_mesh(expected.file);
    if (path.empty()) GTEST_SKIP() << "shared meshes not available";
    const Mesh mesh = read_mesh(path);
    EXPECT_EQ(mesh.points.size(), expected.vertices);
    EXPECT_EQ(mesh.count_of(expected.type), expected.faces);
    EXPECT_EQ(mesh.primary_type(), expected.type);
    const Mesh back = round_trip(mesh, "shared.off");
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
}

INSTANTIATE_TEST_SUITE_P(OffSharedMeshes, OffShared,
                         ::testing::Values(SharedOff{"rocker-arm.off", 10044, 20088, ElementType::Triangle},
                                           SharedOff{"stanford-bunny.off", 34835, 69666, ElementType::Triangle},
                                           SharedOff{"hemisphere.off", 1861, 3600, ElementType::Triangle},
                                           SharedOff{"transition4to1.off", 812, 1512, ElementType::Triangle},
                                           SharedOff{"lquad_jittered.off", 1177, 1083, ElementType::Quad},
                                           SharedOff{"annulus_jittered.off", 5486, 10392, ElementType::Triangle}));

}  // namespace
}  // namespace dmo
