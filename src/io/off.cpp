// Object File Format (.off), ASCII: "OFF", "nv nf ne", nv vertex records,
// nf face records "k i1 .. ik [colour]". Variants with per-vertex extras
// (COFF, NOFF, STOFF, ...) are read by taking x y z and ignoring the rest of
// the vertex line; homogeneous (4OFF), n-dimensional (nOFF) and binary OFF
// are rejected. Faces must be triangles or quads (see polygon_type).
#include <algorithm>
#include <array>
#include <cctype>
#include <limits>
#include <ostream>

#include "dmo/error.hpp"
#include "io/formats.hpp"
#include "io/text_sink.hpp"
#include "io/surface_blocks.hpp"
#include "io/text_scanner.hpp"

namespace dmo::io {
namespace {

enum class Header { None, Plain, WithExtras };

// Recognises "OFF" with the optional prefixes [ST][C][N] of the Geomview spec.
// Returns None for a token that is not an OFF keyword (some files start
// directly with the counts).
Header classify_header(std::string_view token, const TextScanner& scanner) {
    if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return Header::None;
    std::string_view prefix = token.substr(0, token.size() - 3);
    if (prefix.empty()) return Header::Plain;
    if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
        scanner.fail("unsupported OFF variant '" + surface::excerpt(token) +
                     "' (homogeneous or n-dimensional vertices)");
    if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
    if (!prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
    if (!prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
    if (!prefix.empty()) scanner.fail("unknown OFF header '" + surface::excerpt(token) + "'");
    return Header::WithExtras;
}

bool starts_like_number(std::string_view token) {
    const char c = token.front();
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
}

struct Counts {
    std::int64_t vertices = 0;
    std::int64_t faces = 0;
};

Counts read_header(TextScanner& sc, Header& header) {
    const std::size_t start = sc.offset();
    const int start_line = sc.line();
    const std::string_view first = sc.expect_token("'OFF' header");
    header = classify_header(first, sc);
    if (header == Header::None) {
        if (!starts_like_number(first))
            sc.fail("not an OFF file: expected 'OFF', found '" + surface::excerpt(first) + "'");
        sc.seek(start, start_line);  // no keyword: the counts come first
        header = Header::Plain;
    } else {
        const std::size_t after = sc.offset();
        const int after_line = sc.line();
        if (sc.next_token() == "BINARY") sc.fail("binary OFF is not supported");
        sc.seek(after, after_line);
    }
    const std::int64_t int_max = std::numeric_limits<std::int32_t>::max();
    Counts counts;
    counts.vertices = sc.read_int_in("vertex count", 0, int_max);
    counts.faces = sc.read_int_in("face count", 0, int_max);
    // The edge count is unused. A few writers omit it; it is taken only when it
    // is on the same line as the face count, so that a missing one is not
    // mistaken for the first coordinate.
    const int counts_line = sc.line();
    const std::size_t after_faces = sc.offset();
    if (sc.skip_space() && sc.line() == counts_line) {
        sc.read_int("edge count");
    } else {
        sc.seek(after_faces, counts_line);
    }
    return counts;
}

void read_vertices(TextScanner& sc, Mesh& mesh, std::int64_t count, bool extras, std::size_t data_size) {
    if (!surface::text_could_hold(data_size - std::min(data_size, sc.offset()), static_cast<std::uint64_t>(count), 3))
        sc.fail("vertex count " + std::to_string(count) + " is larger than the file could hold");
    mesh.points.reserve(static_cast<std::size_t>(count));
    for (std::int64_t i = 0; i < count; ++i) {
        Vec3 p{};
        p[0] = sc.read_double("vertex x coordinate");
        p[1] = sc.read_double("vertex y coordinate");
        p[2] = sc.read_double("vertex z coordinate");
        if (extras) sc.rest_of_line();  // normals, colours, texture coordinates
        mesh.points.push_back(p);
    }
}

void read_faces(TextScanner& sc, Mesh& mesh, std::int64_t count, std::size_t data_size) {
    if (!surface::text_could_hold(data_size - std::min(data_size, sc.offset()), static_cast<std::uint64_t>(count), 4))
        sc.fail("face count " + std::to_string(count) + " is larger than the file could hold");
    const auto max_index = static_cast<std::int64_t>(mesh.points.size()) - 1;
    std::array<std::int32_t, 4> nodes{};
    for (std::int64_t f = 0; f < count; ++f) {
        const std::int64_t k = sc.read_int("face vertex count");
        const auto type = surface::polygon_type(k);
        if (!type) sc.fail("face " + std::to_string(f + 1) + ": " + surface::polygon_problem(k));
        for (std::int64_t j = 0; j < k; ++j)
            nodes[static_cast<std::size_t>(j)] = static_cast<std::int32_t>(sc.read_int_in("vertex index", 0, max_index));
        sc.rest_of_line();  // optional colour values
        surface::append_element(mesh, *type, std::span<const std::int32_t>(nodes.data(), static_cast<std::size_t>(k)));
    }
}

}  // namespace

Mesh read_off(const std::string& data, const std::string& path) {
    TextScanner sc(data, path, '#');
    Header header = Header::Plain;
    const Counts counts = read_header(sc, header);
    Mesh mesh;
    mesh.dimension = 3;
    read_vertices(sc, mesh, counts.vertices, header == Header::WithExtras, data.size());
    read_faces(sc, mesh, counts.faces, data.size());
    return mesh;
}

// Writes OFF: all vertices (so indices are kept) and the triangle and quad
// blocks in order. Line and point elements have no OFF representation and
// are left out.
void write_off(std::ostream& stream, const Mesh& mesh, const WriteOptions& /*options*/) {
    surface::require_surface_mesh(mesh, "OFF");
    surface::require_faces(mesh, "OFF");
    surface::require_int32_vertices(mesh, "OFF");
    TextSink out(stream);
    out << "OFF\n" << mesh.points.size() << ' ' << surface::face_count(mesh) << " 0\n";
    for (const Vec3& p : mesh.points)
        out << real(p[0]) << ' ' << real(p[1]) << ' ' << real(p[2]) << '\n';
    for (const ElementBlock& block : mesh.blocks) {
        if (block.type != ElementType::Triangle && block.type != ElementType::Quad) continue;
        const int k = nodes_per_element(block.type);
        for (std::size_t e = 0; e < block.size(); ++e) {
            out << k;
            for (int j = 0; j < k; ++j) out << ' ' << block.nodes[e * static_cast<std::size_t>(k) + static_cast<std::size_t>(j)];
            out << '\n';
        }
    }
}

}  // namespace dmo::io
