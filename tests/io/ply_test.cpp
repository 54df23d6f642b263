#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "io/surface_io_helpers.hpp"

namespace dmo {
namespace {

using namespace surface_test;

// Appends `value` in the given byte order.
template <class T>
void put(std::string& s, T value, bool big_endian) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big))
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

TEST(PlyIo, RoundTripAsciiAndBinaryIsExact) {
    for (bool binary : {false, true}) {
        WriteOptions options;
        options.binary = binary;
        for (const Mesh& mesh : {exact_triangles(), quad_strip(), mixed_surface()}) {
            const Mesh back = round_trip(mesh, binary ? "b.ply" : "a.ply", options);
            expect_same_points(mesh, back);
            expect_same_blocks(mesh, back, false);
        }
    }
    WriteOptions binary;
    binary.binary = true;
    const std::string path = temp_path("header.ply");
    write_mesh(path, exact_triangles(), Format::Auto, binary);
    EXPECT_NE(read_file(path).find("format binary_little_endian 1.0"), std::string::npos);
}

TEST(PlyIo, AsciiWithExtraPropertiesAndElements) {
    const Mesh mesh = read_text("extra.ply",
                                "ply\n"
                                "format ascii 1.0\n"
                                "comment made by hand\n"
                                "obj_info nothing\n"
                                "element vertex 4\n"
                                "property float nx\n"
                                "property int x\n"
                                "property double y\n"
                                "property list uchar float texture\n"
                                "property uchar z\n"
                                "element face 2\n"
                                "property uchar flags\n"
                                "property list int uint vertex_index\n"
                                "property list uchar float texcoord\n"
                                "element edge 1\n"
                                "property int vertex1\n"
                                "property int vertex2\n"
                                "end_header\n"
                                "0.5 0 0 2 0.1 0.2 0\n"
                                "0.5 1 0 0 0\n"
                                "0.5 0 1 1 7 0\n"
                                "0.5 1 1 0 3\n"
                                "9 3 0 1 2 0\n"
                                "9 4 0 1 3 2 2 0.5 0.5\n"
                                "0 1\n");
    ASSERT_EQ(mesh.points.size(), 4u);
    EXPECT_EQ(mesh.points[3][0], 1.0);
    EXPECT_EQ(mesh.points[3][1], 1.0);
    EXPECT_EQ(mesh.points[3][2], 3.0);
    ASSERT_EQ(mesh.blocks.size(), 2u);
    EXPECT_EQ(mesh.blocks[0].nodes, (std::vector<std::int32_t>{0, 1, 2}));
    EXPECT_EQ(mesh.blocks[1].type, ElementType::Quad);
}

// A binary file with float32 coordinates, an extra element before the
// vertices (with a list, so it must be walked), and int16/uint32 face lists.
std::string binary_ply(bool big_endian) {
    std::string s = "ply\nformat ";
    s += big_endian ? "binary_big_endian" : "binary_little_endian";
    s += " 1.0\n"
         "element material 2\n"
         "property list ushort uchar name\n"
         "property double shininess\n"
         "element vertex 3\n"
         "property float x\n"
         "property float y\n"
         "property float z\n"
         "property uchar red\n"
         "element face 1\n"
         "property list short uint vertex_indices\n"
         "property int group\n"
         "end_header\n";
    put<std::uint16_t>(s, 3, big_endian);
    s += "abc";
    put<double>(s, 1.0, big_endian);
    put<std::uint16_t>(s, 0, big_endian);
    put<double>(s, 2.0, big_endian);
    const float xyz[3][3] = {{0.1f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, -2.5f}};
    for (const auto& p : xyz) {
        for (float c : p) put<float>(s, c, big_endian);
        put<std::uint8_t>(s, 200, big_endian);
    }
    put<std::int16_t>(s, 3, big_endian);
    for (std::uint32_t i : {2u, 0u, 1u}) put<std::uint32_t>(s, i, big_endian);
    put<std::int32_t>(s, -1, big_endian);
    return s;
}

TEST(PlyIo, BinaryBothEndiannessesWithSkippedElements) {
    for (bool big : {false, true}) {
        const Mesh mesh = read_text(big ? "be.ply" : "le.ply", binary_ply(big));
        ASSERT_EQ(mesh.points.size(), 3u);
        EXPECT_EQ(mesh.points[0][0], static_cast<double>(0.1f));
        EXPECT_EQ(mesh.points[2][2], -2.5);
        ASSERT_EQ(mesh.blocks.size(), 1u);
        EXPECT_EQ(mesh.blocks[0].nodes, (std::vector<std::int32_t>{2, 0, 1}));
    }
}

TEST(PlyIo, BinaryErrors) {
    std::string truncated = binary_ply(false);
    truncated.resize(truncated.size() - 3);
    EXPECT_TRUE(read_error_contains("trunc.ply", truncated, "unexpected end of data"));

    std::string nan_file =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
        "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 9; ++i) put<double>(nan_file, i == 4 ? std::nan("") : 0.0, false);
    put<std::uint8_t>(nan_file, 3, false);
    for (int i : {0, 1, 2}) put<std::int32_t>(nan_file, i, false);
    EXPECT_TRUE(read_error_contains("nan.ply", nan_file, "vertex 2 has a non-finite coordinate"));

    std::string huge = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
                       "property float y\nproperty float z\nend_header\n" + std::string(24, '\0');
    EXPECT_TRUE(read_error_contains("huge.ply", huge, "too many vertices"));
    std::string big = "ply\nformat binary_little_endian 1.0\nelement vertex 100000\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n" + std::string(24, '\0');
    EXPECT_TRUE(read_error_contains("big.ply", big, "larger than the file could hold"));
}

TEST(PlyIo, AsciiErrors) {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
    EXPECT_TRUE(read_error_contains("range.ply", head + verts + "3 0 1 3\n", "face 1: vertex index 3 out of range"));
    EXPECT_TRUE(read_error_contains("pent.ply", head + verts + "5 0 1 2 0 1\n", "unsupported polygon with 5 vertices"));
    EXPECT_TRUE(read_error_contains("inf.ply", head + "0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n", "inf.ply:11:"));
    EXPECT_TRUE(read_error_contains("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "expected 'end_header'"));
    EXPECT_TRUE(read_error_contains("fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "unknown PLY format"));
    EXPECT_TRUE(read_error_contains("magic.ply", "plx\n", "not a PLY file"));
    EXPECT_TRUE(read_error_contains("noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                    "end_header\n0 0\n", "no scalar property 'z'"));
}

TEST(PlyIo, WriterRejectsTetrahedra) {
    EXPECT_THROW(write_mesh(temp_path("tet.ply"), tet_mesh_with_refs()), OutputError);
}

}  // namespace
}  // namespace dmo
