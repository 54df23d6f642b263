#pragma once
// Shared pieces of the OFF / OBJ / PLY / STL / VTK / VTU tests: sample meshes
// with awkward doubles, temporary paths, exact comparisons.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dmo/error.hpp"
#include "dmo/io.hpp"
#include "dmo/mesh.hpp"

namespace dmo::surface_test {

inline std::string temp_path(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "dmo_surface_io";
    std::filesystem::create_directories(dir);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string prefix = info ? std::string(info->test_suite_name()) + "_" + info->name() + "_" : std::string();
    for (char& c : prefix)
        if (c == '/') c = '_';
    return (dir / (prefix + name)).string();
}

inline void write_file(const std::string& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << content;
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Writes `content` to a temporary file named `name` and reads it with read_mesh.
inline Mesh read_text(const std::string& name, const std::string& content) {
    const std::string path = temp_path(name);
    write_file(path, content);
    return read_mesh(path);
}

/// The message of the InputError that reading `content` (as file `name`) raises; "" if none.
inline std::string read_error(const std::string& name, const std::string& content) {
    try {
        read_text(name, content);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// Success when reading `content` (as file `name`) raises an InputError whose message contains `expected`.
inline ::testing::AssertionResult read_error_contains(const std::string& name, const std::string& content,
                                                      const std::string& expected) {
    const std::string message = read_error(name, content);
    if (message.find(expected) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected an error containing \"" << expected << "\", got \"" << message
                                         << "\"";
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expect_same_points(const Mesh& expected, const Mesh& actual) {
    ASSERT_EQ(expected.points.size(), actual.points.size());
    for (std::size_t i = 0; i < expected.points.size(); ++i)
        for (std::size_t a = 0; a < 3; ++a)
            EXPECT_TRUE(same_bits(expected.points[i][a], actual.points[i][a]))
                << "vertex " << i << " axis " << a << ": " << expected.points[i][a] << " vs " << actual.points[i][a];
}

inline void expect_same_blocks(const Mesh& expected, const Mesh& actual, bool refs) {
    ASSERT_EQ(expected.blocks.size(), actual.blocks.size());
    for (std::size_t b = 0; b < expected.blocks.size(); ++b) {
        EXPECT_EQ(expected.blocks[b].type, actual.blocks[b].type) << "block " << b;
        EXPECT_EQ(expected.blocks[b].nodes, actual.blocks[b].nodes) << "block " << b;
        if (refs) {
            EXPECT_EQ(expected.blocks[b].ref, actual.blocks[b].ref) << "block " << b;
        }
    }
}

inline ElementBlock make_block(ElementType type, std::vector<std::int32_t> nodes, std::vector<std::int32_t> ref = {}) {
    ElementBlock block;
    block.type = type;
    block.nodes = std::move(nodes);
    block.ref = std::move(ref);
    return block;
}

/// Coordinates that a lossy writer would change: 0.1, 1/3, tiny, huge, negative zero.
inline std::vector<Vec3> awkward_points() {
    return {{0.1, 1.0 / 3.0, 1e-300},
            {-2.5e17, 0.2, -0.0},
            {2.0 / 3.0, -1e-5, 123456789.123456789},
            {5e-324, 1.7976931348623157e308, -0.3},
            {1.0, 1.0, 1.0},
            {-1.0 / 7.0, 3.14159265358979, 2.718281828459045}};
}

/// Two triangles on the awkward points.
inline Mesh exact_triangles() {
    Mesh mesh;
    mesh.points = awkward_points();
    mesh.blocks.push_back(make_block(ElementType::Triangle, {0, 1, 2, 2, 3, 4, 4, 5, 0}));
    return mesh;
}

/// A 2x1 quad strip (planar, z = 0).
inline Mesh quad_strip() {
    Mesh mesh;
    mesh.points = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {0, 0.25, 0}, {0.5, 0.25, 0}, {1, 0.25, 0}};
    mesh.blocks.push_back(make_block(ElementType::Quad, {0, 1, 4, 3, 1, 2, 5, 4}));
    return mesh;
}

/// Triangles, then quads, then triangles again: three blocks.
inline Mesh mixed_surface() {
    Mesh mesh;
    mesh.points = awkward_points();
    mesh.blocks.push_back(make_block(ElementType::Triangle, {0, 1, 2}));
    mesh.blocks.push_back(make_block(ElementType::Quad, {1, 2, 3, 4, 2, 3, 4, 5}));
    mesh.blocks.push_back(make_block(ElementType::Triangle, {3, 4, 5, 5, 0, 1}));
    return mesh;
}

/// Two tetrahedra with boundary triangles, edges and a corner point, all with refs.
inline Mesh tet_mesh_with_refs() {
    Mesh mesh;
    mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1.0 / 3.0, 1.0 / 3.0, -0.1}};
    mesh.blocks.push_back(make_block(ElementType::Point, {0}, {7}));
    mesh.blocks.push_back(make_block(ElementType::Line, {0, 1, 1, 2}, {5, 6}));
    mesh.blocks.push_back(make_block(ElementType::Triangle, {0, 2, 1, 0, 1, 3}, {3, 4}));
    mesh.blocks.push_back(make_block(ElementType::Tetrahedron, {0, 1, 2, 3, 0, 2, 1, 4}, {1, 2}));
    return mesh;
}

/// Path of a mesh of ../shared/meshes, or "" when that folder is absent.
inline std::string shared_mesh(const std::string& name) {
    const std::filesystem::path path = std::filesystem::path(DMO_SHARED_MESHES) / name;
    return std::filesystem::exists(path) ? path.string() : std::string();
}

/// Writes `mesh` to a temporary file with extension `ext` and reads it back.
inline Mesh round_trip(const Mesh& mesh, const std::string& name, const WriteOptions& options = {}) {
    const std::string path = temp_path(name);
    write_mesh(path, mesh, Format::Auto, options);
    return read_mesh(path);
}

}  // namespace dmo::surface_test
