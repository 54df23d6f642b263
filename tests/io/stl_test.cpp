#include <gtest/gtest.h>

#include <cmath>

#include "io/surface_io_helpers.hpp"

namespace dmo {
namespace {

using namespace surface_test;

// Triangles whose vertices appear in first-occurrence order, so that welding
// on reading gives back the same numbering.
Mesh welded_order_triangles() {
    Mesh mesh;
    mesh.points = awkward_points();
    mesh.blocks.push_back(make_block(ElementType::Triangle, {0, 1, 2, 2, 1, 3, 3, 4, 5, 5, 0, 3}));
    return mesh;
}

TEST(StlIo, AsciiRoundTripIsExactAndWelds) {
    const Mesh mesh = welded_order_triangles();
    const Mesh back = round_trip(mesh, "a.stl");
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
}

TEST(StlIo, BinaryRoundTripOfFloatCoordinates) {
    Mesh mesh = welded_order_triangles();
    // Binary STL stores float32: only float-representable coordinates survive exactly.
    const float values[6][3] = {{0.1f, 1.0f / 3.0f, -2.5e17f}, {1e-30f, 0.2f, -0.0f}, {2.0f / 3.0f, -1e-5f, 3e38f},
                                {1.0f, 1.0f, 1.0f},          {-0.3f, 7.0f, 1e-45f}, {5.0f, -6.0f, 0.0f}};
    for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t a = 0; a < 3; ++a) mesh.points[i][a] = static_cast<double>(values[i][a]);
    WriteOptions options;
    options.binary = true;
    const std::string path = temp_path("b.stl");
    write_mesh(path, mesh, Format::Auto, options);
    const std::string bytes = read_file(path);
    EXPECT_EQ(bytes.size(), 84u + 50u * 4u);
    EXPECT_NE(bytes.substr(0, 5), "solid");
    const Mesh back = read_mesh(path);
    expect_same_points(mesh, back);
    expect_same_blocks(mesh, back, false);
}

TEST(StlIo, QuadsAreSplitIntoTwoTriangles) {
    const Mesh back = round_trip(quad_strip(), "q.stl");
    EXPECT_EQ(back.points.size(), 6u);
    EXPECT_EQ(back.count_of(ElementType::Triangle), 4u);
    EXPECT_EQ(back.count_of(ElementType::Quad), 0u);
}

TEST(StlIo, BinaryStartingWithSolidIsBinary) {
    std::string data(80, ' ');
    data.replace(0, 11, "solid thing");
    const std::uint32_t n = 1;
    data.append(reinterpret_cast<const char*>(&n), 4);  // tests run little-endian
    const float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    data.append(reinterpret_cast<const char*>(values), sizeof values);
    data.append(2, '\0');
    const Mesh mesh = read_text("solid_binary.stl", data);
    EXPECT_EQ(mesh.points.size(), 3u);
    EXPECT_EQ(mesh.points[2][1], 1.0);
}

TEST(StlIo, AsciiCaseAndSeveralSolids) {
    const Mesh mesh = read_text("two.stl",
                                "solid first\n"
                                "  FACET NORMAL nan nan nan\n"
                                "    OUTER LOOP\n"
                                "      VERTEX 0 0 0\n"
                                "      VERTEX 1 0 0\n"
                                "      VERTEX 0 1 0\n"
                                "    ENDLOOP\n"
                                "  ENDFACET\n"
                                "endsolid first\n"
                                "solid second\n"
                                "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                "endsolid\n");
    EXPECT_EQ(mesh.points.size(), 4u);
    EXPECT_EQ(mesh.blocks.at(0).nodes, (std::vector<std::int32_t>{0, 1, 2, 1, 3, 2}));
}

TEST(StlIo, NegativeZeroWeldsWithZero) {
    const Mesh mesh = read_text("zero.stl",
                                "solid z\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                                "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0 0 0\nvertex 0 1 0\n"
                                "vertex -1 0 0\nendloop\nendfacet\nendsolid z\n");
    EXPECT_EQ(mesh.points.size(), 4u);
    EXPECT_FALSE(std::signbit(mesh.points[0][0]));
}

TEST(StlIo, Errors) {
    EXPECT_TRUE(read_error_contains("short.stl", "abc", "not an STL file"));
    EXPECT_TRUE(read_error_contains("size.stl", std::string(84 + 49, '\0'), "binary STL header announces 0 triangles"));
    EXPECT_TRUE(read_error_contains("quadfacet.stl",
                         "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                         "vertex 0 1 0\nendloop\nendfacet\nendsolid q\n", "quadfacet.stl:7: facet with more than 3 vertices"));
    EXPECT_TRUE(read_error_contains("trunc.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "unexpected end of file"));
    EXPECT_TRUE(read_error_contains("empty.stl", "solid e\nendsolid e\n", "no vertices"));
}

TEST(StlIo, WriterRejectsTetrahedra) {
    EXPECT_THROW(write_mesh(temp_path("tet.stl"), tet_mesh_with_refs()), OutputError);
}

}  // namespace
}  // namespace dmo
