// Legacy VTK (.vtk), ASCII and BINARY (big-endian): DATASET UNSTRUCTURED_GRID
// and POLYDATA, with the cell layout of file versions up to 4.2 ("CELLS n
// size" followed by "k i1 .. ik" records) and of version 5.x (OFFSETS and
// CONNECTIVITY arrays). Every POINT_DATA and CELL_DATA array (SCALARS,
// VECTORS, NORMALS, TENSORS, TEXTURE_COORDINATES, FIELD arrays, ...) is kept
// in Mesh::point_data / cell_data with its type; an integer cell array named
// like a reference (see CellDataPick) also becomes block.ref. User lookup
// tables (colour maps) and dataset-level FIELD data are skipped. Header lines are read as lines; in BINARY files the data starts
// right after the newline of its header line.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <vector>

#include "dmo/error.hpp"
#include "io/data_arrays.hpp"
#include "io/formats.hpp"
#include "io/surface_binary.hpp"
#include "io/surface_blocks.hpp"
#include "io/text_scanner.hpp"
#include "io/text_sink.hpp"
#include "io/vtk_cells.hpp"

namespace dmo::io {
namespace {

using surface::NumType;

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
    return tokens;
}

std::optional<NumType> parse_type(std::string_view name) {
    const std::string n = upper(name);
    if (n == "CHAR" || n == "SIGNED_CHAR" || n == "VTKTYPEINT8") return NumType::Int8;
    if (n == "UNSIGNED_CHAR" || n == "VTKTYPEUINT8") return NumType::UInt8;
    if (n == "SHORT" || n == "VTKTYPEINT16") return NumType::Int16;
    if (n == "UNSIGNED_SHORT" || n == "VTKTYPEUINT16") return NumType::UInt16;
    // VTK's legacy writer stores vtkIdType arrays as 32-bit ints.
    if (n == "INT" || n == "VTKTYPEINT32" || n == "VTKIDTYPE") return NumType::Int32;
    if (n == "UNSIGNED_INT" || n == "VTKTYPEUINT32") return NumType::UInt32;
    if (n == "LONG" || n == "VTKTYPEINT64") return NumType::Int64;
    if (n == "UNSIGNED_LONG" || n == "VTKTYPEUINT64") return NumType::UInt64;
    if (n == "FLOAT" || n == "VTKTYPEFLOAT32") return NumType::Float32;
    if (n == "DOUBLE" || n == "VTKTYPEFLOAT64") return NumType::Float64;
    return std::nullopt;
}

class VtkReader {
public:
    VtkReader(const std::string& data, const std::string& path) : data_(data), path_(path), sc_(data, path, '\0') {}

    Mesh read() {
        read_preamble();
        while (next_line()) section();
        return build();
    }

private:
    // ---- lines and tokens -------------------------------------------------

    // Reads the next non-blank line into tokens_; false at the end of the file.
    bool next_line() {
        tokens_.clear();
        while (sc_.skip_space()) {
            line_ = sc_.line();
            tokens_ = split(sc_.rest_of_line());
            if (!tokens_.empty()) return true;
        }
        return false;
    }

    void expect_line(const char* keyword) {
        if (!next_line()) fail(std::string("unexpected end of file, expected '") + keyword + "'");
        if (upper(tokens_[0]) != keyword)
            fail(std::string("expected '") + keyword + "', found '" + surface::excerpt(tokens_[0]) + "'");
    }

    // True when the next line starts with `word`, without consuming it. In a
    // BINARY file no whitespace is skipped, since it could be part of the data.
    bool next_is(std::string_view word) {
        std::size_t at = sc_.offset();
        if (!binary_) {
            while (at < data_.size() && std::isspace(static_cast<unsigned char>(data_[at]))) ++at;
        }
        return data_.compare(at, word.size(), word) == 0;
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(path_ + ":" + std::to_string(line_) + ": " + message);
    }

    std::string_view token(std::size_t i, const char* what) const {
        if (i >= tokens_.size()) fail(std::string("missing ") + what + " in '" + std::string(tokens_[0]) + "' line");
        return tokens_[i];
    }

    std::int64_t count(std::size_t i, const char* what) const {
        const std::string_view t = token(i, what);
        std::int64_t value = -1;
        const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec != std::errc() || ptr != t.data() + t.size() || value < 0 ||
            value > std::numeric_limits<std::int32_t>::max())
            fail(std::string("invalid ") + what + " '" + surface::excerpt(t) + "'");
        return value;
    }

    NumType type(std::size_t i) const {
        const std::string_view t = token(i, "data type");
        const auto parsed = parse_type(t);
        if (!parsed) fail("unsupported VTK data type '" + surface::excerpt(t) + "'");
        return *parsed;
    }

    // ---- arrays -------------------------------------------------------------

    // Rejects a count of values that the rest of the file cannot hold, before
    // anything is allocated for it.
    void check_fits(std::uint64_t values, NumType t) const {
        const std::size_t remaining = data_.size() - std::min(data_.size(), sc_.offset());
        const bool fits = binary_ ? (values <= remaining / surface::num_size(t))
                                  : surface::text_could_hold(remaining, values, 1);
        if (!fits) fail("'" + std::string(tokens_[0]) + "' announces " + std::to_string(values) +
                        " values, more than the file could hold");
    }

    template <class T, class ReadBinary, class ReadText>
    std::vector<T> read_values(std::uint64_t n, NumType t, ReadBinary&& read_binary, ReadText&& read_text) {
        check_fits(n, t);
        std::vector<T> values;
        values.reserve(static_cast<std::size_t>(n));
        if (binary_) {
            surface::ByteReader reader(data_, sc_.offset(), true, path_);
            for (std::uint64_t i = 0; i < n; ++i) values.push_back(read_binary(reader));
            sc_.seek(reader.offset(), sc_.line());
        } else {
            for (std::uint64_t i = 0; i < n; ++i) values.push_back(read_text());
        }
        return values;
    }

    std::vector<double> read_reals(std::uint64_t n, NumType t, const char* what) {
        return read_values<double>(
            n, t,
            [&](surface::ByteReader& r) {
                const double v = r.read_real(t, what);
                if (!std::isfinite(v)) r.fail(std::string(what) + " is not finite");
                return v;
            },
            [&] { return sc_.read_double(what); });
    }

    std::vector<std::int64_t> read_ints(std::uint64_t n, NumType t, const char* what) {
        if (!surface::num_is_integer(t)) fail(std::string(what) + " must have an integer type");
        return read_values<std::int64_t>(
            n, t, [&](surface::ByteReader& r) { return r.read_integer(t, what); }, [&] { return sc_.read_int(what); });
    }

    void skip_values(std::uint64_t n, NumType t) {
        check_fits(n, t);
        if (binary_) {
            sc_.seek(sc_.offset() + static_cast<std::size_t>(n) * surface::num_size(t), sc_.line());
        } else {
            for (std::uint64_t i = 0; i < n; ++i) sc_.expect_token("data value");
        }
    }

    // ---- sections -----------------------------------------------------------

    void read_preamble() {
        line_ = 1;
        const std::string_view first = sc_.rest_of_line();
        if (first.substr(0, 1) != "#" || upper(first).find("VTK DATAFILE") == std::string::npos)
            fail("not a legacy VTK file (expected '# vtk DataFile Version x.x')");
        sc_.rest_of_line();  // title
        line_ = 3;
        if (!next_line()) fail("unexpected end of file, expected ASCII or BINARY");
        const std::string encoding = upper(tokens_[0]);
        if (encoding == "BINARY") binary_ = true;
        else if (encoding != "ASCII") fail("expected ASCII or BINARY, found '" + surface::excerpt(tokens_[0]) + "'");
        expect_line("DATASET");
        const std::string kind = upper(token(1, "dataset type"));
        if (kind == "POLYDATA") polydata_ = true;
        else if (kind != "UNSTRUCTURED_GRID")
            fail("unsupported VTK dataset type '" + surface::excerpt(tokens_[1]) +
                 "' (only UNSTRUCTURED_GRID and POLYDATA)");
    }

    void section() {
        const std::string key = upper(tokens_[0]);
        if (key == "POINTS") return read_points();
        if (key == "CELLS" && !polydata_) return read_cells(cells_);
        if (key == "CELL_TYPES" && !polydata_) return read_cell_types();
        if (polydata_ && (key == "VERTICES" || key == "LINES" || key == "POLYGONS")) {
            const std::size_t slot = key == "VERTICES" ? 0 : key == "LINES" ? 1 : 2;
            return read_cells(poly_[slot]);
        }
        if (key == "TRIANGLE_STRIPS") fail("VTK triangle strips are not supported");
        if (key == "POINT_DATA" || key == "CELL_DATA") {
            in_cell_data_ = key == "CELL_DATA";
            attribute_count_ = count(1, "data count");
            (in_cell_data_ ? cell_data_count_ : point_data_count_) = attribute_count_;
            return;
        }
        if (key == "FIELD") return read_field();
        if (key == "METADATA") return skip_metadata();
        return read_attribute(key);
    }

    void read_points() {
        const std::int64_t n = count(1, "point count");
        const NumType t = type(2);
        const std::vector<double> xyz = read_reals(3 * static_cast<std::uint64_t>(n), t, "point coordinate");
        points_.resize(static_cast<std::size_t>(n));
        for (std::size_t i = 0; i < points_.size(); ++i) points_[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
        have_points_ = true;
    }

    // "CELLS n size": either n records "k i1 .. ik" (size values in all), or,
    // in version 5 files, OFFSETS (n values) and CONNECTIVITY (size values).
    void read_cells(vtk::CellArrays& cells) {
        const std::int64_t n = count(1, "cell count");
        const std::int64_t size = count(2, "cell list size");
        if (next_is("OFFSETS")) {
            expect_line("OFFSETS");
            const NumType offset_type = type(1);
            cells.offsets = read_ints(static_cast<std::uint64_t>(n), offset_type, "cell offset");
            expect_line("CONNECTIVITY");
            const NumType node_type = type(1);
            cells.connectivity = read_ints(static_cast<std::uint64_t>(size), node_type, "cell node");
            if (cells.offsets.empty()) cells.offsets.push_back(0);
            if (cells.offsets.front() != 0 || cells.offsets.back() != size)
                fail("cell offsets must run from 0 to the connectivity size " + std::to_string(size));
        } else {
            const std::vector<std::int64_t> list = read_ints(static_cast<std::uint64_t>(size), NumType::Int32, "cell list value");
            // Each cell takes at least its node count from the list: a larger count is not believed (nor reserved for).
            if (static_cast<std::uint64_t>(n) > list.size())
                fail(std::to_string(n) + " cells need at least as many CELLS list values, but the list size is " +
                     std::to_string(size));
            cells.offsets.assign(1, 0);
            cells.offsets.reserve(static_cast<std::size_t>(n) + 1);
            cells.connectivity.clear();
            cells.connectivity.reserve(list.size());
            std::size_t at = 0;
            for (std::int64_t c = 0; c < n; ++c) {
                const std::int64_t k = at < list.size() ? list[at] : -1;
                if (k < 0 || static_cast<std::uint64_t>(k) > list.size() - at - 1)
                    fail("cell " + std::to_string(c + 1) + ": node count runs past the CELLS list size " +
                         std::to_string(size));
                cells.connectivity.insert(cells.connectivity.end(), list.begin() + static_cast<std::ptrdiff_t>(at + 1),
                                          list.begin() + static_cast<std::ptrdiff_t>(at + 1 + static_cast<std::size_t>(k)));
                cells.offsets.push_back(static_cast<std::int64_t>(cells.connectivity.size()));
                at += 1 + static_cast<std::size_t>(k);
            }
            if (at != list.size()) fail("CELLS list size " + std::to_string(size) + " does not match its " +
                                        std::to_string(n) + " cells");
        }
        cell_line_ = line_;
    }

    void read_cell_types() {
        const std::int64_t n = count(1, "cell count");
        cells_.types = read_ints(static_cast<std::uint64_t>(n), NumType::Int32, "cell type");
    }

    std::size_t cell_total() const {
        if (!polydata_) return cells_.types.size();
        std::size_t n = 0;
        for (const vtk::CellArrays& cells : poly_) n += cells.offsets.size() - 1;
        return n;
    }

    // A named array of POINT_DATA or CELL_DATA: kept in the type of the
    // file; a single-component cell array named like a reference also
    // offered as the reference. An array whose tuple count is not the
    // section's is skipped and noted.
    void take(std::string_view raw_name, std::uint64_t components, std::uint64_t tuples, NumType t) {
        const std::string name = decode_name(raw_name);
        if (components < 1 || tuples != static_cast<std::uint64_t>(attribute_count_)) {
            skip_values(components * tuples, t);
            unread_.push_back(std::string(in_cell_data_ ? "cell" : "point") + " array '" + name + "' (" +
                              std::to_string(tuples) + " tuples in a section of " + std::to_string(attribute_count_) + ")");
            return;
        }
        const std::uint64_t n = components * tuples;
        check_fits(n, t);
        DataArray a = data::make(name, static_cast<int>(components), t, static_cast<std::size_t>(n));
        if (binary_) {
            surface::ByteReader reader(data_, sc_.offset(), true, path_);
            for (std::uint64_t i = 0; i < n; ++i) data::read_binary(a, reader);
            sc_.seek(reader.offset(), sc_.line());
        } else {
            for (std::uint64_t i = 0; i < n; ++i) data::read_text(a, sc_);
        }
        if (in_cell_data_ && components == 1 && pick_.wants(name)) pick_.offer(name, data::as_doubles(a));
        (in_cell_data_ ? cell_arrays_ : point_arrays_).push_back(std::move(a));
    }

    // VTK writes spaces and other special characters of names as %XX.
    static std::string decode_name(std::string_view name) {
        std::string out;
        for (std::size_t i = 0; i < name.size(); ++i) {
            int value = 0;
            if (name[i] == '%' && i + 2 < name.size() &&
                std::from_chars(name.data() + i + 1, name.data() + i + 3, value, 16).ptr == name.data() + i + 3) {
                out += static_cast<char>(value);
                i += 2;
            } else {
                out += name[i];
            }
        }
        return out;
    }

    void read_attribute(const std::string& key) {
        if (attribute_count_ < 0) fail("unknown VTK section '" + surface::excerpt(tokens_[0]) + "'");
        const auto n = static_cast<std::uint64_t>(attribute_count_);
        if (key == "SCALARS") {
            const std::string_view name = token(1, "array name");
            const NumType t = type(2);
            const std::int64_t components = tokens_.size() > 3 ? count(3, "component count") : 1;
            if (components < 1 || components > 4) fail("SCALARS component count must be 1 to 4");
            if (next_is("LOOKUP_TABLE")) expect_line("LOOKUP_TABLE");
            take(name, static_cast<std::uint64_t>(components), n, t);
            return;
        }
        std::uint64_t per_tuple = 0;
        NumType t = NumType::Float32;
        std::uint64_t tuples = n;
        if (key == "VECTORS" || key == "NORMALS") {
            per_tuple = 3;
            t = type(2);
        } else if (key == "TENSORS") {
            per_tuple = 9;
            t = type(2);
        } else if (key == "TENSORS6") {
            per_tuple = 6;
            t = type(2);
        } else if (key == "TEXTURE_COORDINATES") {
            per_tuple = static_cast<std::uint64_t>(count(2, "dimension"));
            t = type(3);
        } else if (key == "GLOBAL_IDS" || key == "PEDIGREE_IDS") {
            per_tuple = 1;
            t = type(2);
        } else if (key == "COLOR_SCALARS") {  // floats in ASCII, unsigned chars in BINARY
            per_tuple = static_cast<std::uint64_t>(count(2, "component count"));
            t = binary_ ? NumType::UInt8 : NumType::Float32;
        } else if (key == "LOOKUP_TABLE") {  // a user table (RGBA per entry): a colour map, not data
            skip_values(4 * static_cast<std::uint64_t>(count(2, "table size")), binary_ ? NumType::UInt8 : NumType::Float32);
            return;
        } else {
            fail("unknown VTK section '" + surface::excerpt(tokens_[0]) + "'");
        }
        take(token(1, "array name"), per_tuple, tuples, t);
    }

    // "FIELD name k" and k arrays "name components tuples type".
    void read_field() {
        const std::int64_t arrays = count(2, "array count");
        for (std::int64_t a = 0; a < arrays; ++a) {
            if (!next_line()) fail("unexpected end of file in FIELD data");
            if (upper(tokens_[0]) == "NULL_ARRAY") continue;
            const std::string_view name = tokens_[0];
            const auto components = static_cast<std::uint64_t>(count(1, "component count"));
            const auto tuples = static_cast<std::uint64_t>(count(2, "tuple count"));
            const NumType t = type(3);
            if (attribute_count_ >= 0) {
                take(name, components, tuples, t);
            } else {
                skip_values(components * tuples, t);  // dataset-level field data
            }
            if (next_is("METADATA")) {
                next_line();
                skip_metadata();
            }
        }
    }

    // VTK 8+ writes METADATA blocks (component names, information keys) that
    // end with an empty line.
    void skip_metadata() {
        while (sc_.offset() < data_.size()) {
            const std::string_view line = sc_.rest_of_line();
            if (split(line).empty()) return;
        }
    }

    // ---- result -------------------------------------------------------------

    Mesh build() {
        if (!have_points_) fail("no POINTS section");
        vtk::CellArrays all;
        if (polydata_) {
            // Cell data of POLYDATA is ordered vertices, lines, polygons, whatever the section order.
            const std::array<std::int64_t, 3> single = {1, 3, 7};
            const std::array<std::int64_t, 3> multi = {2, 4, 7};
            std::size_t cell_count = 0, node_count = 0;
            for (const vtk::CellArrays& part : poly_) {
                cell_count += part.offsets.empty() ? 0 : part.offsets.size() - 1;
                node_count += part.connectivity.size();
            }
            all.types.reserve(cell_count);
            all.offsets.reserve(cell_count + 1);
            all.connectivity.reserve(node_count);
            for (std::size_t s = 0; s < 3; ++s) {
                const vtk::CellArrays& part = poly_[s];
                for (std::size_t c = 0; c + 1 < part.offsets.size(); ++c) {
                    const std::int64_t k = part.offsets[c + 1] - part.offsets[c];
                    const bool one = (s == 0 && k == 1) || (s == 1 && k == 2);
                    all.types.push_back(one ? single[s] : multi[s]);
                    for (std::int64_t i = part.offsets[c]; i < part.offsets[c + 1]; ++i)
                        all.connectivity.push_back(part.connectivity[static_cast<std::size_t>(i)]);
                    all.offsets.push_back(static_cast<std::int64_t>(all.connectivity.size()));
                }
            }
        } else {
            all = std::move(cells_);
            if (all.types.size() + 1 != all.offsets.size()) {
                line_ = cell_line_;
                fail("CELL_TYPES count " + std::to_string(all.types.size()) + " does not match the " +
                     std::to_string(all.offsets.size() - 1) + " CELLS");
            }
        }
        if (!point_arrays_.empty() && point_data_count_ != static_cast<std::int64_t>(points_.size()))
            fail_file(path_, "POINT_DATA has " + std::to_string(point_data_count_) + " tuples, but there are " +
                                 std::to_string(points_.size()) + " points");
        if (!cell_arrays_.empty() && cell_data_count_ != static_cast<std::int64_t>(all.types.size()))
            fail_file(path_, "CELL_DATA has " + std::to_string(cell_data_count_) + " tuples, but there are " +
                                 std::to_string(all.types.size()) + " cells");
        if (pick_.ref.size() == all.types.size()) all.ref = std::move(pick_.ref);
        if (pick_.entity.size() == all.types.size()) all.entity = std::move(pick_.entity);
        all.data = std::move(cell_arrays_);
        Mesh mesh;
        mesh.dimension = 3;
        mesh.points = std::move(points_);
        mesh.point_data = std::move(point_arrays_);
        vtk::append_cells(mesh, all, mesh.points.size(), path_);
        for (std::string& note : unread_) mesh.passthrough.emplace_back(data::kUnread, std::move(note));
        return mesh;
    }

    const std::string& data_;
    const std::string& path_;
    TextScanner sc_;
    std::vector<std::string_view> tokens_;
    int line_ = 1;
    int cell_line_ = 1;
    bool binary_ = false;
    bool polydata_ = false;
    bool have_points_ = false;
    bool in_cell_data_ = false;
    std::int64_t attribute_count_ = -1;  ///< tuples per array in POINT_DATA / CELL_DATA; -1 before them
    std::int64_t point_data_count_ = -1, cell_data_count_ = -1;
    std::vector<DataArray> point_arrays_, cell_arrays_;
    std::vector<std::string> unread_;
    std::vector<Vec3> points_;
    vtk::CellArrays cells_;
    std::array<vtk::CellArrays, 3> poly_;  ///< POLYDATA vertices, lines, polygons
    vtk::CellDataPick pick_;
};

// Values as text, one record per line, or as big-endian binary (legacy VTK's byte order).
class VtkWriter {
public:
    VtkWriter(TextSink& out, bool binary) : out_(out), binary_(binary) {}

    void real(double v) {
        if (binary_) out_.raw(v, true);
        else out_.num(v);
    }
    void integer(std::int32_t v) {
        if (binary_) out_.raw(v, true);
        else out_ << v;
    }
    void separator(bool end_of_record) {
        if (!binary_) out_ << (end_of_record ? '\n' : ' ');
    }
    void end_array() {
        if (binary_) out_ << '\n';
    }

private:
    TextSink& out_;
    bool binary_;
};

std::string vtk_name(const std::string& name) {
    std::string out = name;
    for (char& c : out)
        if (std::isspace(static_cast<unsigned char>(c))) c = '_';  // legacy VTK names cannot contain spaces
    return out.empty() ? "quality" : out;
}

// Array names as VTK writes them: spaces, '%' and control characters as %XX.
std::string encoded_name(const std::string& name) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    for (char c : name) {
        const auto u = static_cast<unsigned char>(c);
        if (u <= ' ' || c == '%' || u >= 127) {
            out += '%';
            out += kHex[u >> 4];
            out += kHex[u & 15];
        } else {
            out += c;
        }
    }
    return out.empty() ? "unnamed" : out;
}

const char* legacy_type_name(ValueType type) {
    switch (type) {
        case ValueType::Int8: return "signed_char";
        case ValueType::UInt8: return "unsigned_char";
        case ValueType::Int16: return "short";
        case ValueType::UInt16: return "unsigned_short";
        case ValueType::Int32: return "int";
        case ValueType::UInt32: return "unsigned_int";
        case ValueType::Int64: return "vtktypeint64";
        case ValueType::UInt64: return "vtktypeuint64";
        case ValueType::Float32: return "float";
        case ValueType::Float64: return "double";
    }
    return "double";
}

// "FIELD FieldData k" and the arrays, each in its type, one tuple per line.
void write_field(TextSink& out, const std::vector<const DataArray*>& arrays, bool binary) {
    out << "FIELD FieldData " << arrays.size() << '\n';
    std::string buffer;
    for (const DataArray* a : arrays) {
        out << encoded_name(a->name) << ' ' << a->components << ' ' << a->tuples() << ' ' << legacy_type_name(a->type)
            << '\n';
        const std::size_t n = a->value_count();
        for (std::size_t i = 0; i < n; ++i) {
            buffer.clear();
            if (binary) {
                data::append_binary(buffer, *a, i, true);
            } else {
                data::append_text(buffer, *a, i);
                buffer += (i + 1) % static_cast<std::size_t>(a->components) == 0 ? '\n' : ' ';
            }
            out << std::string_view(buffer);
        }
        if (binary) out << '\n';
    }
}

void write_cell_data(TextSink& out, VtkWriter& w, const vtk::CellDataOut& data, std::size_t cells, bool binary) {
    out << "CELL_DATA " << cells << '\n';
    if (!data.ref.empty()) {
        out << "SCALARS ref int 1\nLOOKUP_TABLE default\n";
        for (std::int32_t r : data.ref) {
            w.integer(r);
            w.separator(true);
        }
        w.end_array();
    }
    if (!data.quality.empty()) {
        out << "SCALARS " << vtk_name(data.quality_name) << " double 1\nLOOKUP_TABLE default\n";
        for (double q : data.quality) {
            w.real(q);
            w.separator(true);
        }
        w.end_array();
    }
    if (!data.arrays.empty()) write_field(out, data.arrays, binary);
}


}  // namespace

Mesh read_vtk(const std::string& data, const std::string& path) { return VtkReader(data, path).read(); }

// Writes version 4.2 UNSTRUCTURED_GRID with every block as cells, in block
// order (prism nodes in VTK's wedge order, see vtk::node_order); CELL_DATA "ref" (int, 0 for blocks without refs) and the cell
// quality (see vtk::CellDataOut) when present, then the cell arrays as FIELD
// arrays in their types; POINT_DATA with the point arrays likewise.
void write_vtk(std::ostream& stream, const Mesh& mesh, const WriteOptions& options) {
    const vtk::CellDataOut data = vtk::writer_cell_data(mesh, options);
    const std::size_t cells = vtk::cell_count(mesh);
    std::size_t list_size = cells;
    for (const ElementBlock& block : mesh.blocks) list_size += block.nodes.size();
    if (list_size > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
        mesh.points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        throw OutputError("the mesh is too large for legacy VTK (32-bit cell lists); use .vtu");
    TextSink out(stream);
    VtkWriter w(out, options.binary);
    out << "# vtk DataFile Version 4.2\nwritten by dmo\n" << (options.binary ? "BINARY" : "ASCII")
        << "\nDATASET UNSTRUCTURED_GRID\nPOINTS " << mesh.points.size() << " double\n";
    for (const Vec3& p : mesh.points)
        for (std::size_t a = 0; a < 3; ++a) {
            w.real(p[a]);
            w.separator(a == 2);
        }
    w.end_array();
    out << "CELLS " << cells << ' ' << list_size << '\n';
    for (const ElementBlock& block : mesh.blocks) {
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        const std::array<std::uint8_t, 8> order = vtk::node_order(block.type);
        for (std::size_t e = 0; e < block.size(); ++e) {
            w.integer(static_cast<std::int32_t>(k));
            for (std::size_t j = 0; j < k; ++j) {
                w.separator(false);
                w.integer(block.nodes[e * k + order[j]]);
            }
            w.separator(true);
        }
    }
    w.end_array();
    out << "CELL_TYPES " << cells << '\n';
    for (const ElementBlock& block : mesh.blocks)
        for (std::size_t e = 0; e < block.size(); ++e) {
            w.integer(vtk::cell_type(block.type));
            w.separator(true);
        }
    w.end_array();
    if (!data.ref.empty() || !data.quality.empty() || !data.arrays.empty()) write_cell_data(out, w, data, cells, options.binary);
    if (!mesh.point_data.empty()) {
        out << "POINT_DATA " << mesh.points.size() << '\n';
        std::vector<const DataArray*> arrays;
        for (const DataArray& a : mesh.point_data) arrays.push_back(&a);
        write_field(out, arrays, options.binary);
    }
}

}  // namespace dmo::io
