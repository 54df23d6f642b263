// Stereolithography (.stl), ASCII and binary. STL stores each triangle with
// its own three corner coordinates; the reader welds corners with exactly
// equal coordinates into one vertex, numbered in order of first occurrence,
// so the result does not depend on hashing. Normals in the file are ignored.
#include <array>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <unordered_map>

#include "dmo/error.hpp"
#include "io/formats.hpp"
#include "io/surface_binary.hpp"
#include "io/surface_blocks.hpp"
#include "io/text_scanner.hpp"

namespace dmo::io {
namespace {

constexpr std::size_t kBinaryHeader = 84;  // 80-byte comment + uint32 triangle count
constexpr std::size_t kBinaryRecord = 50;  // normal, 3 corners (12 float32) + uint16 attribute

// Merges corners with equal coordinates. -0.0 and +0.0 are equal numbers and
// share a key; the stored point keeps the first occurrence's bits.
class Welder {
public:
    explicit Welder(Mesh& mesh) : mesh_(mesh) {}

    std::int32_t index_of(const Vec3& p, const std::string& path) {
        Key key{};
        for (std::size_t a = 0; a < 3; ++a) {
            const double c = p[a] == 0.0 ? 0.0 : p[a];
            std::memcpy(&key[a], &c, sizeof c);
        }
        const auto [it, inserted] = ids_.try_emplace(key, static_cast<std::int32_t>(mesh_.points.size()));
        if (inserted) {
            if (mesh_.points.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
                fail_file(path, "too many vertices");
            mesh_.points.push_back(p);
        }
        return it->second;
    }

private:
    using Key = std::array<std::uint64_t, 3>;
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = 1469598103934665603ull;
            for (std::uint64_t v : k) h = (h ^ v) * 1099511628211ull ^ (v >> 29);
            return static_cast<std::size_t>(h);
        }
    };
    Mesh& mesh_;
    std::unordered_map<Key, std::int32_t, KeyHash> ids_;
};

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

// ASCII when the file starts with "solid" and its next line starts with
// "facet" or "endsolid": binary files may also begin with "solid" in their
// free-form header, so the keyword alone does not decide.
bool looks_ascii(const std::string& data) {
    TextScanner sc(data, "", '\0');
    if (!iequals(sc.next_token(), "solid")) return false;
    sc.rest_of_line();
    const std::string_view next = sc.next_token();
    return iequals(next, "facet") || iequals(next, "endsolid");
}

void expect_keyword(TextScanner& sc, const char* keyword) {
    const std::string_view token = sc.expect_token(keyword);
    if (!iequals(token, keyword))
        sc.fail(std::string("expected '") + keyword + "', found '" + surface::excerpt(token) + "'");
}

void read_ascii(const std::string& data, const std::string& path, Mesh& mesh) {
    TextScanner sc(data, path, '\0');
    Welder welder(mesh);
    std::array<std::int32_t, 3> corners{};
    expect_keyword(sc, "solid");
    sc.rest_of_line();  // the solid's name
    for (;;) {
        const std::string_view token = sc.expect_token("'facet' or 'endsolid'");
        if (iequals(token, "endsolid")) {
            sc.rest_of_line();
            // Several solids may follow each other; anything else after the
            // last one is ignored.
            const std::size_t at = sc.offset();
            const int line = sc.line();
            if (!iequals(sc.next_token(), "solid")) {
                sc.seek(at, line);
                return;
            }
            sc.rest_of_line();
            continue;
        }
        if (!iequals(token, "facet"))
            sc.fail("expected 'facet' or 'endsolid', found '" + surface::excerpt(token) + "'");
        expect_keyword(sc, "normal");
        for (int i = 0; i < 3; ++i) sc.expect_token("normal component");  // not needed, not validated
        expect_keyword(sc, "outer");
        expect_keyword(sc, "loop");
        for (std::size_t c = 0; c < 3; ++c) {
            expect_keyword(sc, "vertex");
            Vec3 p{};
            for (double& x : p) x = sc.read_double("vertex coordinate");
            corners[c] = welder.index_of(p, path);
        }
        const std::string_view end = sc.expect_token("'endloop'");
        if (iequals(end, "vertex")) sc.fail("facet with more than 3 vertices (STL facets are triangles)");
        if (!iequals(end, "endloop")) sc.fail("expected 'endloop', found '" + surface::excerpt(end) + "'");
        expect_keyword(sc, "endfacet");
        surface::append_element(mesh, ElementType::Triangle, corners);
    }
}

void read_binary(const std::string& data, const std::string& path, Mesh& mesh) {
    surface::ByteReader reader(data, 80, false, path);
    const std::uint32_t count = reader.read<std::uint32_t>("triangle count");
    if (!reader.can_hold(count, kBinaryRecord) || data.size() != kBinaryHeader + kBinaryRecord * count)
        fail_file(path, "binary STL header announces " + std::to_string(count) + " triangles (" +
                            std::to_string(kBinaryHeader + kBinaryRecord * std::uint64_t{count}) +
                            " bytes), but the file has " + std::to_string(data.size()) +
                            " bytes (an ASCII STL must start with 'solid' followed by 'facet')");
    Welder welder(mesh);
    std::array<std::int32_t, 3> corners{};
    for (std::uint32_t t = 0; t < count; ++t) {
        reader.skip(12, "facet normal");
        for (std::size_t c = 0; c < 3; ++c) {
            Vec3 p{};
            for (double& x : p) {
                x = static_cast<double>(reader.read<float>("vertex coordinate"));
                if (!std::isfinite(x)) fail_file(path, "triangle " + std::to_string(t + 1) + " has a non-finite coordinate");
            }
            corners[c] = welder.index_of(p, path);
        }
        reader.skip(2, "attribute byte count");
        surface::append_element(mesh, ElementType::Triangle, corners);
    }
}

Vec3 unit_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const Vec3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(length > 0.0) || !std::isfinite(length)) return {0.0, 0.0, 0.0};
    for (double& x : n) x /= length;
    return n;
}

// Calls `emit(a, b, c)` for every triangle of the mesh, in block order. STL
// holds only triangles, so a quad (a, b, c, d) is written as the two
// triangles (a, b, c) and (a, c, d); lines and points are left out.
template <class Emit>
void for_each_triangle(const Mesh& mesh, Emit&& emit) {
    for (const ElementBlock& block : mesh.blocks) {
        const std::vector<std::int32_t>& n = block.nodes;
        if (block.type == ElementType::Triangle) {
            for (std::size_t e = 0; e < block.size(); ++e) emit(n[3 * e], n[3 * e + 1], n[3 * e + 2]);
        } else if (block.type == ElementType::Quad) {
            for (std::size_t e = 0; e < block.size(); ++e) {
                emit(n[4 * e], n[4 * e + 1], n[4 * e + 2]);
                emit(n[4 * e], n[4 * e + 2], n[4 * e + 3]);
            }
        }
    }
}

void write_ascii(std::ostream& out, const Mesh& mesh) {
    out << "solid dmo\n";
    for_each_triangle(mesh, [&](std::int32_t a, std::int32_t b, std::int32_t c) {
        const Vec3& pa = mesh.points[static_cast<std::size_t>(a)];
        const Vec3& pb = mesh.points[static_cast<std::size_t>(b)];
        const Vec3& pc = mesh.points[static_cast<std::size_t>(c)];
        const Vec3 n = unit_normal(pa, pb, pc);
        out << "facet normal " << format_double(n[0]) << ' ' << format_double(n[1]) << ' ' << format_double(n[2])
            << "\n outer loop\n";
        for (const Vec3* p : {&pa, &pb, &pc})
            out << "  vertex " << format_double((*p)[0]) << ' ' << format_double((*p)[1]) << ' '
                << format_double((*p)[2]) << '\n';
        out << " endloop\nendfacet\n";
    });
    out << "endsolid dmo\n";
}

// Binary STL stores float32, so it is exact only for coordinates that are
// float-representable; ASCII STL keeps doubles exactly.
void write_binary(std::ostream& out, const Mesh& mesh) {
    std::size_t count = 0;
    for_each_triangle(mesh, [&](std::int32_t, std::int32_t, std::int32_t) { ++count; });
    if (count > std::numeric_limits<std::uint32_t>::max()) throw OutputError("binary STL: too many triangles");
    for (const Vec3& p : mesh.points)
        for (double x : p)
            if (std::fabs(x) > static_cast<double>(FLT_MAX))
                throw OutputError("binary STL stores float32; coordinate " + format_double(x) + " is out of range");
    // The header must not start with "solid", or readers would take the file for ASCII.
    char header[80];
    std::memset(header, ' ', sizeof header);
    const char text[] = "binary STL written by dmo";
    std::memcpy(header, text, sizeof text - 1);
    out.write(header, sizeof header);
    surface::put_binary(out, static_cast<std::uint32_t>(count), false);
    for_each_triangle(mesh, [&](std::int32_t a, std::int32_t b, std::int32_t c) {
        const Vec3* corners[3] = {&mesh.points[static_cast<std::size_t>(a)], &mesh.points[static_cast<std::size_t>(b)],
                                  &mesh.points[static_cast<std::size_t>(c)]};
        for (double x : unit_normal(*corners[0], *corners[1], *corners[2]))
            surface::put_binary(out, static_cast<float>(x), false);
        for (const Vec3* p : corners)
            for (double x : *p) surface::put_binary(out, static_cast<float>(x), false);
        surface::put_binary(out, std::uint16_t{0}, false);
    });
}

}  // namespace

Mesh read_stl(const std::string& data, const std::string& path) {
    Mesh mesh;
    mesh.dimension = 3;
    if (looks_ascii(data)) {
        read_ascii(data, path, mesh);
    } else if (data.size() >= kBinaryHeader) {
        read_binary(data, path, mesh);
    } else {
        fail_file(path, "not an STL file (too short for binary STL, and no 'solid ... facet' text)");
    }
    return mesh;
}

void write_stl(std::ostream& out, const Mesh& mesh, const WriteOptions& options) {
    surface::require_surface_mesh(mesh, "STL");
    surface::require_faces(mesh, "STL");
    if (options.binary) {
        write_binary(out, mesh);
    } else {
        write_ascii(out, mesh);
    }
}

}  // namespace dmo::io
