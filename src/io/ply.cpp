// Polygon File Format (.ply): ascii, binary_little_endian and
// binary_big_endian. The "vertex" element gives x, y, z (any numeric type;
// other vertex properties are skipped), the "face" element gives the
// `vertex_indices` (or `vertex_index`) list with any integer count and index
// types; other face properties and all other elements are skipped, also in
// binary files where their size must be walked. Faces must be triangles or quads.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <type_traits>
#include <vector>

#include "dmo/error.hpp"
#include "io/formats.hpp"
#include "io/text_sink.hpp"
#include "io/surface_binary.hpp"
#include "io/surface_blocks.hpp"
#include "io/text_scanner.hpp"

namespace dmo::io {
namespace {

using surface::NumType;

struct Property {
    std::string name;
    bool is_list = false;
    NumType count_type = NumType::UInt8;  ///< list length type (lists only)
    NumType type = NumType::Float32;      ///< value type (list entries for lists)
};

struct Element {
    std::string name;
    std::int64_t count = 0;
    std::vector<Property> properties;
    int line = 0;
};

enum class Encoding { Ascii, BinaryLittle, BinaryBig };

struct Header {
    Encoding encoding = Encoding::Ascii;
    std::vector<Element> elements;
    std::size_t body_offset = 0;
    int body_line = 0;
};

std::optional<NumType> parse_type(std::string_view name) {
    if (name == "char" || name == "int8") return NumType::Int8;
    if (name == "uchar" || name == "uint8") return NumType::UInt8;
    if (name == "short" || name == "int16") return NumType::Int16;
    if (name == "ushort" || name == "uint16") return NumType::UInt16;
    if (name == "int" || name == "int32") return NumType::Int32;
    if (name == "uint" || name == "uint32") return NumType::UInt32;
    if (name == "float" || name == "float32") return NumType::Float32;
    if (name == "double" || name == "float64") return NumType::Float64;
    return std::nullopt;
}

NumType expect_type(TextScanner& line, bool integer_only) {
    const std::string_view token = line.expect_token("property type");
    const auto type = parse_type(token);
    if (!type) line.fail("unknown PLY property type '" + surface::excerpt(token) + "'");
    if (integer_only && !surface::num_is_integer(*type))
        line.fail("list length type must be an integer type, not '" + std::string(token) + "'");
    return *type;
}

void parse_header_line(TextScanner& line, Header& header, bool& has_format) {
    const std::string_view keyword = line.next_token();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") return;
    if (keyword == "format") {
        const std::string_view name = line.expect_token("format name");
        if (name == "ascii") header.encoding = Encoding::Ascii;
        else if (name == "binary_little_endian") header.encoding = Encoding::BinaryLittle;
        else if (name == "binary_big_endian") header.encoding = Encoding::BinaryBig;
        else line.fail("unknown PLY format '" + surface::excerpt(name) + "'");
        has_format = true;
    } else if (keyword == "element") {
        Element element;
        element.name = std::string(line.expect_token("element name"));
        element.count = line.read_int_in("element count", 0, std::numeric_limits<std::int64_t>::max());
        element.line = line.line();
        header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
        if (header.elements.empty()) line.fail("property before any element");
        Property property;
        const std::size_t at = line.offset();
        if (line.expect_token("property type") == "list") {
            property.is_list = true;
            property.count_type = expect_type(line, true);
        } else {
            line.seek(at, line.line());
        }
        property.type = expect_type(line, false);
        property.name = std::string(line.expect_token("property name"));
        header.elements.back().properties.push_back(std::move(property));
    } else {
        line.fail("unknown PLY header keyword '" + surface::excerpt(keyword) + "'");
    }
}

Header parse_header(const std::string& data, const std::string& path) {
    TextScanner lines(data, path, '\0');
    {
        TextScanner magic(lines.rest_of_line(), path, '\0');
        if (magic.next_token() != "ply" || !magic.at_end()) magic.fail("not a PLY file (the first line must be 'ply')");
    }
    Header header;
    bool has_format = false;
    for (;;) {
        if (lines.offset() >= data.size()) lines.fail("unexpected end of file in the header, expected 'end_header'");
        const int number = lines.line();
        TextScanner line(lines.rest_of_line(), path, '\0');
        line.seek(0, number);
        if (line.next_token() == "end_header") {
            if (!has_format) line.fail("missing 'format' line");
            header.body_offset = lines.offset();
            header.body_line = lines.line();
            return header;
        }
        line.seek(0, number);
        parse_header_line(line, header, has_format);
    }
}

// Reading values from the body, the same way for text and binary data.
class AsciiValues {
public:
    AsciiValues(TextScanner& sc, std::size_t size) : sc_(sc), size_(size) {}
    double real(NumType, const char* what) { return sc_.read_double(what); }
    std::int64_t integer(NumType, const char* what) { return sc_.read_int(what); }
    void skip(NumType, std::int64_t count) {
        for (std::int64_t i = 0; i < count; ++i) sc_.expect_token("property value");
    }
    /// True when `count` records of at least `min_values` values each could fit.
    bool could_hold(std::int64_t count, std::size_t min_values, std::size_t /*min_bytes*/) const {
        const std::size_t remaining = size_ - std::min(size_, sc_.offset());
        return surface::text_could_hold(remaining, static_cast<std::uint64_t>(count), min_values);
    }
    [[noreturn]] void fail(const std::string& message) const { sc_.fail(message); }

private:
    TextScanner& sc_;
    std::size_t size_;
};

class BinaryValues {
public:
    explicit BinaryValues(surface::ByteReader& reader) : reader_(reader) {}
    double real(NumType type, const char* what) { return reader_.read_real(type, what); }
    std::int64_t integer(NumType type, const char* what) { return reader_.read_integer(type, what); }
    void skip(NumType type, std::int64_t count) {
        if (!reader_.can_hold(static_cast<std::uint64_t>(count), surface::num_size(type)))
            reader_.fail("unexpected end of data: " + std::to_string(count) + " property values of " +
                         std::to_string(surface::num_size(type)) + " bytes at byte offset " +
                         std::to_string(reader_.offset()) + " run past the end of the file");
        reader_.skip(static_cast<std::size_t>(count) * surface::num_size(type), "property values");
    }
    bool could_hold(std::int64_t count, std::size_t /*min_values*/, std::size_t min_bytes) const {
        return reader_.can_hold(static_cast<std::uint64_t>(count), min_bytes);
    }
    [[noreturn]] void fail(const std::string& message) const { reader_.fail(message); }

private:
    surface::ByteReader& reader_;
};

// Smallest size of one record of `element`: every scalar, and every list empty.
std::size_t min_record_bytes(const Element& element) {
    std::size_t bytes = 0;
    for (const Property& p : element.properties) bytes += surface::num_size(p.is_list ? p.count_type : p.type);
    return bytes;
}

template <class Values>
void check_count(Values& values, const Element& element) {
    if (!values.could_hold(element.count, element.properties.size(), min_record_bytes(element)))
        values.fail("element '" + element.name + "' count " + std::to_string(element.count) +
                    " is larger than the file could hold");
}

template <class Values>
void skip_property(Values& values, const Property& p) {
    if (!p.is_list) {
        values.skip(p.type, 1);
        return;
    }
    const std::int64_t n = values.integer(p.count_type, "list length");
    if (n < 0) values.fail("negative list length " + std::to_string(n) + " in property '" + p.name + "'");
    values.skip(p.type, n);
}

std::optional<std::size_t> find_property(const Element& element, std::string_view name) {
    for (std::size_t i = 0; i < element.properties.size(); ++i)
        if (element.properties[i].name == name) return i;
    return std::nullopt;
}

template <class Values>
void read_vertices(Values& values, const Element& element, Mesh& mesh, const std::string& path) {
    std::array<std::size_t, 3> axis{};
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const auto index = find_property(element, names[a]);
        if (!index || element.properties[*index].is_list)
            throw InputError(path + ":" + std::to_string(element.line) + ": vertex element has no scalar property '" +
                             names[a] + "'");
        axis[static_cast<std::size_t>(a)] = *index;
    }
    if (element.count > std::numeric_limits<std::int32_t>::max()) values.fail("too many vertices");
    check_count(values, element);
    mesh.points.reserve(static_cast<std::size_t>(element.count));
    for (std::int64_t v = 0; v < element.count; ++v) {
        Vec3 p{};
        for (std::size_t i = 0; i < element.properties.size(); ++i) {
            const Property& prop = element.properties[i];
            if (i == axis[0] || i == axis[1] || i == axis[2]) {
                const double value = values.real(prop.type, "vertex coordinate");
                if (!std::isfinite(value)) values.fail("vertex " + std::to_string(v + 1) + " has a non-finite coordinate");
                for (std::size_t a = 0; a < 3; ++a)
                    if (i == axis[a]) p[a] = value;
            } else {
                skip_property(values, prop);
            }
        }
        mesh.points.push_back(p);
    }
}

template <class Values>
void read_faces(Values& values, const Element& element, std::int64_t vertex_count, Mesh& mesh, const std::string& path) {
    auto list = find_property(element, "vertex_indices");
    if (!list) list = find_property(element, "vertex_index");
    if (!list || !element.properties[*list].is_list)
        throw InputError(path + ":" + std::to_string(element.line) +
                         ": face element has no 'vertex_indices' list property");
    if (!surface::num_is_integer(element.properties[*list].type))
        throw InputError(path + ":" + std::to_string(element.line) + ": face vertex indices must have an integer type");
    check_count(values, element);
    std::array<std::int32_t, 4> nodes{};
    for (std::int64_t f = 0; f < element.count; ++f) {
        std::optional<ElementType> type;
        std::int64_t k = 0;
        for (std::size_t i = 0; i < element.properties.size(); ++i) {
            const Property& prop = element.properties[i];
            if (i != *list) {
                skip_property(values, prop);
                continue;
            }
            k = values.integer(prop.count_type, "face vertex count");
            type = surface::polygon_type(k);
            if (!type) values.fail("face " + std::to_string(f + 1) + ": " + surface::polygon_problem(k));
            for (std::int64_t j = 0; j < k; ++j) {
                const std::int64_t index = values.integer(prop.type, "vertex index");
                if (index < 0 || index >= vertex_count)
                    values.fail("face " + std::to_string(f + 1) + ": vertex index " + std::to_string(index) +
                                " out of range [0, " + std::to_string(vertex_count - 1) + "]");
                nodes[static_cast<std::size_t>(j)] = static_cast<std::int32_t>(index);
            }
        }
        surface::append_element(mesh, *type, std::span<const std::int32_t>(nodes.data(), static_cast<std::size_t>(k)));
    }
}

template <class Values>
void skip_element(Values& values, const Element& element) {
    if (element.properties.empty() || element.count == 0) return;
    check_count(values, element);
    for (std::int64_t r = 0; r < element.count; ++r)
        for (const Property& p : element.properties) skip_property(values, p);
}

// Binary elements of scalars only have a fixed record size and are skipped in one step.
void skip_element(BinaryValues& values, surface::ByteReader& reader, const Element& element) {
    bool fixed = true;
    for (const Property& p : element.properties) fixed = fixed && !p.is_list;
    if (!fixed) {
        skip_element(values, element);
        return;
    }
    check_count(values, element);
    reader.skip(static_cast<std::size_t>(element.count) * min_record_bytes(element), element.name.c_str());
}

template <class Values>
void read_elements(Values& values, const Header& header, Mesh& mesh, const std::string& path,
                   surface::ByteReader* reader) {
    const Element* vertex = nullptr;
    for (const Element& element : header.elements)
        if (element.name == "vertex" && vertex == nullptr) vertex = &element;
    if (vertex == nullptr) throw InputError(path + ": the PLY header has no 'vertex' element");
    for (const Element& element : header.elements) {
        if (&element == vertex) {
            read_vertices(values, element, mesh, path);
        } else if (element.name == "face") {
            read_faces(values, element, vertex->count, mesh, path);
        } else if constexpr (std::is_same_v<Values, BinaryValues>) {
            skip_element(values, *reader, element);
        } else {
            skip_element(values, element);
        }
    }
}

}  // namespace

Mesh read_ply(const std::string& data, const std::string& path) {
    const Header header = parse_header(data, path);
    Mesh mesh;
    mesh.dimension = 3;
    if (header.encoding == Encoding::Ascii) {
        TextScanner sc(data, path, '\0');
        sc.seek(header.body_offset, header.body_line);
        AsciiValues values(sc, data.size());
        read_elements(values, header, mesh, path, nullptr);
    } else {
        surface::ByteReader reader(data, header.body_offset, header.encoding == Encoding::BinaryBig, path);
        BinaryValues values(reader);
        read_elements(values, header, mesh, path, &reader);
    }
    return mesh;
}

// Writes x, y, z as double (exact) and faces as a uchar/int list; line and
// point elements have no PLY representation here and are left out.
void write_ply(std::ostream& stream, const Mesh& mesh, const WriteOptions& options) {
    surface::require_surface_mesh(mesh, "PLY");
    surface::require_faces(mesh, "PLY");
    surface::require_int32_vertices(mesh, "PLY");
    TextSink out(stream);
    out << "ply\nformat " << (options.binary ? "binary_little_endian" : "ascii") << " 1.0\n"
        << "comment written by dmo\n"
        << "element vertex " << mesh.points.size() << "\n"
        << "property double x\nproperty double y\nproperty double z\n"
        << "element face " << surface::face_count(mesh) << "\n"
        << "property list uchar int vertex_indices\nend_header\n";
    for (const Vec3& p : mesh.points) {
        if (options.binary) {
            for (double c : p) out.raw(c, false);
        } else {
            out << real(p[0]) << ' ' << real(p[1]) << ' ' << real(p[2]) << '\n';
        }
    }
    for (const ElementBlock& block : mesh.blocks) {
        if (block.type != ElementType::Triangle && block.type != ElementType::Quad) continue;
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        for (std::size_t e = 0; e < block.size(); ++e) {
            if (options.binary) {
                out.raw(static_cast<std::uint8_t>(k), false);
                for (std::size_t j = 0; j < k; ++j) out.raw(block.nodes[e * k + j], false);
            } else {
                out << k;
                for (std::size_t j = 0; j < k; ++j) out << ' ' << block.nodes[e * k + j];
                out << '\n';
            }
        }
    }
}

}  // namespace dmo::io
