#include <gtest/gtest.h>

#include "io/surface_io_helpers.hpp"
#include "io/vtu_codec.hpp"

namespace dmo {
namespace {

using namespace surface_test;

std::string data_file(const std::string& name) { return std::string(DMO_TEST_DATA) + "/surface/" + name; }

template <class T>
void put_le(std::string& s, T value) {
    s.append(reinterpret_cast<const char*>(&value), sizeof(T));  // tests run little-endian
}

TEST(VtuIo, RoundTripAsciiAndBase64WithRefs) {
    for (bool binary : {false, true}) {
        WriteOptions options;
        options.binary = binary;
        for (const Mesh& mesh : {tet_mesh_with_refs(), exact_triangles(), mixed_surface(), quad_strip()}) {
            const Mesh back = round_trip(mesh, binary ? "b.vtu" : "a.vtu", options);
            expect_same_points(mesh, back);
            expect_same_blocks(mesh, back, true);
        }
    }
}

TEST(VtuIo, CellQualityArray) {
    WriteOptions options;
    options.cell_quality = {0.5, 0.25};
    options.cell_quality_name = "q<&>";
    const std::string path = temp_path("q.vtu");
    write_mesh(path, tet_mesh_with_refs(), Format::Auto, options);
    const std::string text = read_file(path);
    EXPECT_NE(text.find("Name=\"q&lt;&amp;&gt;\" format=\"ascii\">\nnan\nnan\nnan\nnan\nnan\n0.5\n0.25\n</DataArray>"),
              std::string::npos)
        << text;
    expect_same_blocks(tet_mesh_with_refs(), read_mesh(path), true);
    options.cell_quality.push_back(3.0);
    EXPECT_THROW(write_mesh(path, tet_mesh_with_refs(), Format::Auto, options), OutputError);
}

TEST(VtuIo, ReadsMeshioBase64AndZlib) {
    for (const char* name : {"meshio_base64.vtu", "meshio_zlib.vtu"}) {
        SCOPED_TRACE(name);
        if (std::string(name) == "meshio_zlib.vtu" && !io::vtu::have_zlib()) GTEST_SKIP() << "built without zlib";
        const Mesh mesh = read_mesh(data_file(name));
        ASSERT_EQ(mesh.points.size(), 5u);
        EXPECT_EQ(mesh.points[4][0], 0.1);
        EXPECT_EQ(mesh.points[4][1], 1.0 / 3.0);
        EXPECT_EQ(mesh.points[4][2], -2.5e17);
        ASSERT_EQ(mesh.blocks.size(), 3u);
        EXPECT_EQ(mesh.blocks[0].nodes, (std::vector<std::int32_t>{0, 1, 2, 0, 1, 3}));
        EXPECT_EQ(mesh.blocks[0].ref, (std::vector<std::int32_t>{1, 2}));
        EXPECT_EQ(mesh.blocks[0].entity, (std::vector<std::int32_t>{5, 6}));
        EXPECT_EQ(mesh.blocks[1].type, ElementType::Tetrahedron);
        EXPECT_EQ(mesh.blocks[2].type, ElementType::Line);
        EXPECT_EQ(mesh.blocks[2].ref, (std::vector<std::int32_t>{4}));
    }
}

// Appended raw data (VTK's default layout), UInt32 headers, Int32 connectivity,
// Float32 points, and a second piece whose indices are local to it.
TEST(VtuIo, AppendedRawAndTwoPieces) {
    std::string raw;
    auto array = [&](auto values) {
        const std::size_t offset = raw.size();
        put_le<std::uint32_t>(raw, static_cast<std::uint32_t>(values.size() * sizeof(values[0])));
        for (auto v : values) put_le(raw, v);
        return std::to_string(offset);
    };
    const std::string points = array(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::string conn = array(std::vector<std::int32_t>{0, 1, 2});
    const std::string offs = array(std::vector<std::int32_t>{3});
    const std::string types = array(std::vector<std::uint8_t>{5});
    const std::string doc =
        "<?xml version=\"1.0\"?>\n<!-- comment -->\n"
        "<VTKFile type='UnstructuredGrid' version='0.1' byte_order='LittleEndian'>\n<UnstructuredGrid>\n"
        "<Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">\n"
        "<PointData><DataArray type=\"Float32\" Name=\"junk\" format=\"ascii\">nan nan nan</DataArray></PointData>\n"
        "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" + points + "\"/></Points>\n"
        "<Cells>\n"
        "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"" + conn + "\"/>\n"
        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"appended\" offset=\"" + offs + "\"/>\n"
        "<DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" + types + "\"/>\n"
        "</Cells>\n</Piece>\n"
        "<Piece NumberOfPoints=\"2\" NumberOfCells=\"1\">\n"
        "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">5 5 5 6 6 6</DataArray></Points>\n"
        "<Cells>\n"
        "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">1 0</DataArray>\n"
        "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">2</DataArray>\n"
        "<DataArray type=\"Int64\" Name=\"types\" format=\"ascii\">3</DataArray>\n"
        "</Cells>\n<CellData><DataArray type=\"Int32\" Name=\"ref\" format=\"ascii\">9</DataArray></CellData>\n"
        "</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n   _" + raw + "\n</AppendedData>\n</VTKFile>\n";
    const Mesh mesh = read_text("appended.vtu", doc);
    ASSERT_EQ(mesh.points.size(), 5u);
    EXPECT_EQ(mesh.points[4][0], 6.0);
    ASSERT_EQ(mesh.blocks.size(), 2u);
    EXPECT_EQ(mesh.blocks[0].nodes, (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(mesh.blocks[0].ref, (std::vector<std::int32_t>{0}));  // the first piece has no ref
    EXPECT_EQ(mesh.blocks[1].nodes, (std::vector<std::int32_t>{4, 3}));
    EXPECT_EQ(mesh.blocks[1].ref, (std::vector<std::int32_t>{9}));
}

// VTK writes the header and the data of a base64 array as separately padded
// blocks; with header_type UInt64 too.
TEST(VtuIo, SeparatelyEncodedBase64Blocks) {
    auto encode = [](auto values) {
        std::string header, data;
        put_le<std::uint64_t>(header, values.size() * sizeof(values[0]));
        for (auto v : values) put_le(data, v);
        return io::vtu::base64_encode(header) + io::vtu::base64_encode(data);
    };
    const std::string doc =
        "<VTKFile type=\"UnstructuredGrid\" header_type=\"UInt64\"><UnstructuredGrid>"
        "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points>"
        "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
        encode(std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.1}) +
        "</DataArray></Points><Cells>"
        "<DataArray type=\"UInt32\" Name=\"connectivity\" format=\"binary\">\n  " +
        encode(std::vector<std::uint32_t>{0, 1, 2, 3}) +
        "\n</DataArray><DataArray type=\"Int16\" Name=\"offsets\" format=\"binary\">" +
        encode(std::vector<std::int16_t>{4}) +
        "</DataArray><DataArray type=\"Int8\" Name=\"types\" format=\"binary\">" + encode(std::vector<std::int8_t>{10}) +
        "</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>";
    const Mesh mesh = read_text("separate.vtu", doc);
    ASSERT_EQ(mesh.points.size(), 4u);
    EXPECT_EQ(mesh.points[3][2], 0.1);
    EXPECT_EQ(mesh.blocks.at(0).type, ElementType::Tetrahedron);
}

TEST(VtuIo, Base64Codec) {
    const std::string bytes("\x00\x01\x02\xff\xfe hello", 11);
    for (std::size_t n = 0; n <= bytes.size(); ++n) {
        const std::string part = bytes.substr(0, n);
        EXPECT_EQ(io::vtu::base64_decode(io::vtu::base64_encode(part), 1000, "x"), part);
    }
    EXPECT_EQ(io::vtu::base64_encode("Man"), "TWFu");
    EXPECT_EQ(io::vtu::base64_encode("Ma"), "TWE=");
    EXPECT_EQ(io::vtu::base64_decode("TWE=TWFu", 1000, "x"), "MaMan");
    EXPECT_EQ(io::vtu::base64_decode("TWFuTWFu", 4, "x"), "ManM");
    EXPECT_THROW(io::vtu::base64_decode("TW!u", 1000, "x"), InputError);
}

TEST(VtuIo, Errors) {
    const std::string head = "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">"
                             "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
                             "0 0 0 1 0 0 0 1 0</DataArray></Points><Cells>";
    auto cells = [&](const std::string& conn, const std::string& offsets, const std::string& types) {
        return head + "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" + conn +
               "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offsets +
               "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
               "</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>";
    };
    EXPECT_EQ(read_text("ok.vtu", cells("0 1 2", "3", "5")).count_of(ElementType::Triangle), 1u);
    EXPECT_TRUE(read_error_contains("hex.vtu", cells("0 1 2", "3", "12"), "cell 1: VTK cell type 12 (hexahedron) needs 8 nodes, found 3"));
    EXPECT_TRUE(read_error_contains("tri6.vtu", cells("0 1 2 0 1 2", "6", "22"), "cell 1: 6-node quadratic triangle (VTK cell type 22): dmo optimises linear elements only"));
    EXPECT_TRUE(read_error_contains("voxel.vtu", cells("0 1 2", "3", "11"), "cell 1: unsupported VTK cell type 11 (voxel)"));
    EXPECT_TRUE(read_error_contains("what.vtu", cells("0 1 2", "3", "200"), "cell 1: unknown VTK cell type 200"));
    EXPECT_TRUE(read_error_contains("range.vtu", cells("0 1 3", "3", "5"), "point index 3 out of range"));
    EXPECT_TRUE(read_error_contains("few.vtu", cells("0 1", "3", "5"), "fewer than the 3 values"));
    EXPECT_TRUE(read_error_contains("many.vtu", cells("0 1 2 0", "3", "5"), "more than the 3 values"));
    EXPECT_TRUE(read_error_contains("trunc.vtu", head, "trunc.vtu:1: unexpected end of file inside <Cells>"));
    EXPECT_TRUE(read_error_contains("poly.vtu", "<VTKFile type=\"PolyData\"></VTKFile>", "unsupported VTK XML file type 'PolyData'"));
    EXPECT_TRUE(read_error_contains("lz4.vtu", "<VTKFile type=\"UnstructuredGrid\" compressor=\"vtkLZ4DataCompressor\"></VTKFile>", "unsupported compressor"));
    EXPECT_TRUE(read_error_contains("deep.vtu", std::string(100000, '<'), "expected a name"));
    std::string nested;
    for (int i = 0; i < 10000; ++i) nested += "<a>";
    EXPECT_TRUE(read_error_contains("nested.vtu", nested, "nested too deeply"));
}

}  // namespace
}  // namespace dmo
