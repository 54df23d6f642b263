#include <gtest/gtest.h>

#include <bit>

#include "io/surface_io_helpers.hpp"

namespace dmo {
namespace {

using namespace surface_test;

std::string data_file(const std::string& name) { return std::string(DMO_TEST_DATA) + "/surface/" + name; }

template <class T>
void put_be(std::string& s, T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::little)
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

TEST(VtkIo, RoundTripAsciiAndBinaryWithRefs) {
    for (bool binary : {false, true}) {
        WriteOptions options;
        options.binary = binary;
        for (const Mesh& mesh : {tet_mesh_with_refs(), exact_triangles(), mixed_surface()}) {
            const Mesh back = round_trip(mesh, binary ? "b.vtk" : "a.vtk", options);
            expect_same_points(mesh, back);
            expect_same_blocks(mesh, back, true);
        }
    }
}

TEST(VtkIo, BlocksWithoutRefsGetZeroWhenOthersHaveRefs) {
    Mesh mesh = tet_mesh_with_refs();
    mesh.blocks[1].ref.clear();
    const Mesh back = round_trip(mesh, "partial.vtk");
    EXPECT_EQ(back.blocks[1].ref, (std::vector<std::int32_t>{0, 0}));
    EXPECT_EQ(back.blocks[3].ref, mesh.blocks[3].ref);
}

TEST(VtkIo, CellQualityArray) {
    WriteOptions options;
    options.cell_quality = {0.5, 0.25};
    options.cell_quality_name = "mean ratio";
    const std::string path = temp_path("q.vtk");
    write_mesh(path, tet_mesh_with_refs(), Format::Auto, options);
    const std::string text = read_file(path);
    // Given for the tets only: the lower-dimensional cells (1 point, 2 lines, 2 triangles) get NaN.
    EXPECT_NE(text.find("SCALARS mean_ratio double 1\nLOOKUP_TABLE default\nnan\nnan\nnan\nnan\nnan\n0.5\n0.25\n"),
              std::string::npos)
        << text;
    // Given for every cell: as given.
    options.cell_quality = {0.1, 0.2, 0.3, 0.4, 0.6, 0.5, 0.25};
    write_mesh(path, tet_mesh_with_refs(), Format::Auto, options);
    EXPECT_NE(read_file(path).find("LOOKUP_TABLE default\n0.1\n0.2\n0.3\n0.4\n0.6\n0.5\n0.25\n"), std::string::npos);
    EXPECT_NE(text.find("SCALARS ref int 1\nLOOKUP_TABLE default\n7\n5\n6\n3\n4\n1\n2\n"), std::string::npos);
    const Mesh back = read_mesh(path);
    EXPECT_EQ(back.blocks.at(3).ref, (std::vector<std::int32_t>{1, 2}));
    options.binary = true;
    write_mesh(path, tet_mesh_with_refs(), Format::Auto, options);
    expect_same_points(tet_mesh_with_refs(), read_mesh(path));

    options.cell_quality = {1.0};
    EXPECT_THROW(write_mesh(path, tet_mesh_with_refs(), Format::Auto, options), OutputError);
}

TEST(VtkIo, ReadsMeshioFiles) {
    for (const char* name : {"meshio_binary_51.vtk", "meshio_binary_42.vtk", "meshio_ascii_51.vtk"}) {
        SCOPED_TRACE(name);
        const Mesh mesh = read_mesh(data_file(name));
        ASSERT_EQ(mesh.points.size(), 5u);
        EXPECT_EQ(mesh.points[4][0], 0.1);
        EXPECT_EQ(mesh.points[4][1], 1.0 / 3.0);
        EXPECT_EQ(mesh.points[4][2], -2.5e17);
        ASSERT_EQ(mesh.blocks.size(), 3u);
        EXPECT_EQ(mesh.blocks[0].type, ElementType::Triangle);
        EXPECT_EQ(mesh.blocks[0].ref, (std::vector<std::int32_t>{1, 2}));
        EXPECT_EQ(mesh.blocks[0].entity, (std::vector<std::int32_t>{5, 6}));
        EXPECT_EQ(mesh.blocks[1].type, ElementType::Tetrahedron);
        EXPECT_EQ(mesh.blocks[1].nodes, (std::vector<std::int32_t>{0, 1, 2, 4}));
        EXPECT_EQ(mesh.blocks[2].type, ElementType::Line);
        EXPECT_EQ(mesh.blocks[2].ref, (std::vector<std::int32_t>{4}));
    }
}

TEST(VtkIo, SkipsAttributesAndMetadata) {
    const Mesh mesh = read_text("attrs.vtk",
                                "# vtk DataFile Version 3.0\n"
                                "title line\n"
                                "ASCII\n"
                                "DATASET UNSTRUCTURED_GRID\n"
                                "FIELD FieldData 1\n"
                                "TIME 1 1 double\n"
                                "0.5\n"
                                "POINTS 4 float\n"
                                "0 0 0  1 0 0\n0 1 0\n0 0 1\n"
                                "METADATA\nINFORMATION 0\n\n"
                                "CELLS 2 9\n4 0 1 2 3\n3 0 1 2\n"
                                "CELL_TYPES 2\n10\n5\n"
                                "POINT_DATA 4\n"
                                "SCALARS fixed float\n"
                                "LOOKUP_TABLE default\n"
                                "nan 1 0 1\n"
                                "VECTORS velocity double\n"
                                "1 2 3 4 5 6 7 8 9 1 2 3\n"
                                "CELL_DATA 2\n"
                                "SCALARS quality double\n"
                                "nan 0.5\n"
                                "SCALARS medit:ref int 1\n"
                                "LOOKUP_TABLE default\n"
                                "3 4\n"
                                "NORMALS n float\n0 0 1 0 0 1\n");
    ASSERT_EQ(mesh.blocks.size(), 2u);
    EXPECT_EQ(mesh.blocks[0].type, ElementType::Tetrahedron);
    EXPECT_EQ(mesh.blocks[0].ref, (std::vector<std::int32_t>{3}));
    EXPECT_EQ(mesh.blocks[1].ref, (std::vector<std::int32_t>{4}));
}

TEST(VtkIo, RefNamePreference) {
    const std::string base =
        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\n"
        "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\nCELL_DATA 1\n";
    const Mesh a = read_text("pref.vtk", base + "SCALARS ref int\n8\nSCALARS CellEntityIds int\n9\n");
    EXPECT_EQ(a.blocks[0].ref, (std::vector<std::int32_t>{9}));
    const Mesh b = read_text("frac.vtk", base + "SCALARS ref float\n8.5\n");
    EXPECT_TRUE(b.blocks[0].ref.empty());
}

TEST(VtkIo, PolyData) {
    const Mesh mesh = read_text("poly.vtk",
                                "# vtk DataFile Version 3.0\n"
                                "polydata\n"
                                "ASCII\n"
                                "DATASET POLYDATA\n"
                                "POINTS 5 double\n"
                                "0 0 0 1 0 0 1 1 0 0 1 0 2 2 2\n"
                                "POLYGONS 2 9\n"
                                "4 0 1 2 3\n"
                                "3 0 2 4\n"
                                "LINES 1 4\n"
                                "3 0 1 2\n"
                                "VERTICES 1 2\n"
                                "1 4\n"
                                "CELL_DATA 4\n"
                                "SCALARS ref int 1\n"
                                "LOOKUP_TABLE default\n"
                                "1 2 3 4\n");
    // Cells are ordered vertices, lines, polygons (VTK's cell data order).
    ASSERT_EQ(mesh.blocks.size(), 4u);
    EXPECT_EQ(mesh.blocks[0].type, ElementType::Point);
    EXPECT_EQ(mesh.blocks[0].ref, (std::vector<std::int32_t>{1}));
    EXPECT_EQ(mesh.blocks[1].type, ElementType::Line);
    EXPECT_EQ(mesh.blocks[1].nodes, (std::vector<std::int32_t>{0, 1, 1, 2}));
    EXPECT_EQ(mesh.blocks[1].ref, (std::vector<std::int32_t>{2, 2}));
    EXPECT_EQ(mesh.blocks[2].type, ElementType::Quad);
    EXPECT_EQ(mesh.blocks[3].type, ElementType::Triangle);
    EXPECT_EQ(mesh.blocks[3].ref, (std::vector<std::int32_t>{4}));
}

TEST(VtkIo, BinaryLegacyLayoutBuiltByHand) {
    std::string s = "# vtk DataFile Version 2.0\nhand made\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
    // 10 is '\n' and 32 is ' ': binary values that look like text must not confuse the reader.
    const float xyz[12] = {0, 0, 0, 10, 32, 0, 0, 1, 0, 0, 0, 1};
    for (float v : xyz) put_be(s, v);
    s += "\nCELLS 1 5\n";
    for (std::int32_t v : {4, 0, 1, 2, 3}) put_be(s, v);
    s += "\nCELL_TYPES 1\n";
    put_be<std::int32_t>(s, 10);
    s += "\nCELL_DATA 1\nSCALARS CellEntityIds int 1\nLOOKUP_TABLE default\n";
    put_be<std::int32_t>(s, 32);
    s += "\n";
    const Mesh mesh = read_text("hand.vtk", s);
    ASSERT_EQ(mesh.points.size(), 4u);
    EXPECT_EQ(mesh.points[1][0], 10.0);
    EXPECT_EQ(mesh.points[1][1], 32.0);
    EXPECT_EQ(mesh.blocks.at(0).ref, (std::vector<std::int32_t>{32}));
}

TEST(VtkIo, Errors) {
    const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    const std::string points = "POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n";
    EXPECT_TRUE(read_error_contains("hex.vtk", head + points + "CELLS 1 8\n7 0 1 2 3 4 5 6\nCELL_TYPES 1\n12\n", "cell 1: VTK cell type 12 (hexahedron) needs 8 nodes, found 7"));
    EXPECT_TRUE(read_error_contains("pyr.vtk", head + points + "CELLS 2 11\n4 0 1 2 4\n5 0 1 2 3 4\nCELL_TYPES 2\n10\n27\n", "cell 2: 13-node quadratic pyramid (VTK cell type 27): dmo optimises linear elements only; convert the mesh to first order first, e.g. with meshio and Gmsh: meshio convert "));
    EXPECT_TRUE(read_error_contains("hex27.vtk", head + points + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n29\n", "cell 1: 27-node triquadratic hexahedron (VTK cell type 29)"));
    EXPECT_TRUE(read_error_contains("lag.vtk", head + points + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n71\n", "cell 1: Lagrange tetrahedron of 8 nodes (VTK cell type 71)"));
    EXPECT_TRUE(read_error_contains("poly.vtk", head + points + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n42\n", "cell 1: unsupported VTK cell type 42 (polyhedron)"));
    EXPECT_TRUE(read_error_contains("odd.vtk", head + points + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n-3\n", "cell 1: unknown VTK cell type -3"));
    EXPECT_TRUE(read_error_contains("range.vtk", head + points + "CELLS 1 4\n3 0 1 8\nCELL_TYPES 1\n5\n", "point index 8 out of range"));
    EXPECT_TRUE(read_error_contains("count.vtk", head + points + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n", "needs 4 nodes, found 3"));
    EXPECT_TRUE(read_error_contains("types.vtk", head + points + "CELLS 2 8\n3 0 1 2\n3 0 2 3\nCELL_TYPES 1\n5\n", "CELL_TYPES count 1 does not match the 2 CELLS"));
    EXPECT_TRUE(read_error_contains("huge.vtk", head + "POINTS 2000000000 double\n0 0 0\n", "more than the file could hold"));
    EXPECT_TRUE(read_error_contains("nan.vtk", head + "POINTS 1 double\n0 nan 0\n", "nan.vtk:6:"));
    EXPECT_TRUE(read_error_contains("grid.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n", "unsupported VTK dataset type 'STRUCTURED_POINTS'"));
    EXPECT_TRUE(read_error_contains("magic.vtk", "hello\n", "not a legacy VTK file"));
}

TEST(VtkIo, SharedTetMeshes) {
    struct Case {
        const char* file;
        std::size_t vertices, tets;
    };
    for (const Case& c : {Case{"tire.vtk", 2570, 11098}, Case{"flat-tet-sphere.vtk", 4793, 23636}}) {
        const std::string path = shared_mesh(c.file);
        if (path.empty()) GTEST_SKIP() << "shared meshes not available";
        const Mesh mesh = read_mesh(path);
        EXPECT_EQ(mesh.points.size(), c.vertices);
        EXPECT_EQ(mesh.count_of(ElementType::Tetrahedron), c.tets);
        EXPECT_EQ(mesh.primary_type(), ElementType::Tetrahedron);
        for (bool binary : {false, true}) {
            WriteOptions options;
            options.binary = binary;
            const Mesh back = round_trip(mesh, "shared.vtk", options);
            expect_same_points(mesh, back);
            expect_same_blocks(mesh, back, true);
        }
    }
}

}  // namespace
}  // namespace dmo
