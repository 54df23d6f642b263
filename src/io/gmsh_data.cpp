#include "io/gmsh_data.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "dmo/error.hpp"
#include "io/surface_blocks.hpp"

namespace dmo::io::gmsh {

const char* data_section_name(DataKind kind) {
    switch (kind) {
        case DataKind::Node: return "NodeData";
        case DataKind::Element: return "ElementData";
        case DataKind::ElementNode: return "ElementNodeData";
    }
    return "NodeData";
}

std::string data_key(DataKind kind) { return std::string("gmsh:") + data_section_name(kind); }

namespace {

// A data value: any double, nan and inf included (data may hold them).
double read_value(TextScanner& sc) {
    const std::string_view t = sc.expect_token("data value");
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) return t[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    if (ec != std::errc() || end != t.data() + t.size()) sc.fail("invalid data value '" + std::string(t.substr(0, 40)) + "'");
    return v;
}

}  // namespace

void read_data_header(TextScanner& sc, DataSection& d) {
    constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
    const std::int64_t n_strings = sc.read_int_in("number of string tags", 0, 1000);
    for (std::int64_t i = 0; i < n_strings; ++i) {
        if (!sc.skip_space()) sc.fail("unexpected end of file, expected a string tag");
        std::string_view line = sc.rest_of_line();
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
        if (line.size() >= 2 && line.front() == '"' && line.back() == '"') line = line.substr(1, line.size() - 2);
        d.strings.emplace_back(line);
    }
    const std::int64_t n_reals = sc.read_int_in("number of real tags", 0, 1000);
    for (std::int64_t i = 0; i < n_reals; ++i) d.reals.push_back(sc.read_double("real tag"));
    const std::int64_t n_ints = sc.read_int_in("number of integer tags", 3, 1000);
    for (std::int64_t i = 0; i < n_ints; ++i) d.ints.push_back(sc.read_int("integer tag"));
    if (d.ints[1] < 1 || d.ints[1] > (1 << 20))
        sc.fail(std::string("$") + data_section_name(d.kind) + ": invalid number of components " + std::to_string(d.ints[1]));
    if (d.ints[2] < 0 || d.ints[2] > kMax)
        sc.fail(std::string("$") + data_section_name(d.kind) + ": invalid number of records " + std::to_string(d.ints[2]));
}

void read_data_records(TextScanner& sc, DataSection& d, std::size_t remaining) {
    const auto records = static_cast<std::uint64_t>(d.ints[2]);
    const auto k = static_cast<std::uint64_t>(d.components());
    if (!surface::text_could_hold(remaining, records, 1 + k))
        sc.fail(std::string("$") + data_section_name(d.kind) + " announces " + std::to_string(records) +
                " records, more than the rest of the file holds");
    d.tags.reserve(static_cast<std::size_t>(records));
    for (std::uint64_t r = 0; r < records; ++r) {
        d.tags.push_back(sc.read_int("tag"));
        std::uint64_t count = k;
        if (d.kind == DataKind::ElementNode) {
            const auto n = static_cast<std::int32_t>(sc.read_int_in("number of nodes per element", 1, 1000));
            d.nodes.push_back(n);
            count = k * static_cast<std::uint64_t>(n);
        }
        for (std::uint64_t i = 0; i < count; ++i) d.values.push_back(read_value(sc));
    }
}

std::string data_to_text(const DataSection& d) {
    std::string out = std::to_string(d.strings.size()) + "\n";
    for (const std::string& s : d.strings) out += "\"" + s + "\"\n";
    out += std::to_string(d.reals.size()) + "\n";
    for (double r : d.reals) out += format_double(r) + "\n";
    out += std::to_string(d.ints.size()) + "\n";
    for (std::int64_t i : d.ints) out += std::to_string(i) + "\n";
    std::size_t at = 0;
    const auto k = static_cast<std::size_t>(d.components());
    for (std::size_t r = 0; r < d.tags.size(); ++r) {
        out += std::to_string(d.tags[r]);
        std::size_t count = k;
        if (d.kind == DataKind::ElementNode) {
            out += " " + std::to_string(d.nodes[r]);
            count = k * static_cast<std::size_t>(d.nodes[r]);
        }
        for (std::size_t i = 0; i < count; ++i) out += " " + format_double(d.values[at++]);
        out += "\n";
    }
    return out;
}

DataSection data_from_text(DataKind kind, std::string_view text) {
    TextScanner sc(text, std::string("kept $") + data_section_name(kind), '\0');
    DataSection d;
    d.kind = kind;
    read_data_header(sc, d);
    read_data_records(sc, d, text.size() - sc.offset());
    if (!sc.at_end()) sc.fail("more records than announced");
    return d;
}

DataSection section_of(DataKind kind, const DataArray& a, const std::vector<std::int64_t>& tags) {
    DataSection d;
    d.kind = kind;
    d.strings = {a.name};
    d.reals = {0.0};
    d.ints = {0, a.components, static_cast<std::int64_t>(tags.size())};
    d.tags = tags;
    d.values.resize(a.value_count());
    for (std::size_t i = 0; i < d.values.size(); ++i) d.values[i] = a.value(i);
    return d;
}

void write_data(TextSink& out, const DataSection& d, bool binary, const std::function<std::int64_t(std::int64_t)>& map_tag) {
    const char* name = data_section_name(d.kind);
    out << "$" << name << "\n" << std::int64_t(d.strings.size()) << "\n";
    for (const std::string& s : d.strings) out << "\"" << std::string_view(s) << "\"\n";
    out << std::int64_t(d.reals.size()) << "\n";
    for (double r : d.reals) out.num(r) << "\n";
    out << std::int64_t(d.ints.size()) << "\n";
    for (std::int64_t i : d.ints) out << i << "\n";
    std::size_t at = 0;
    const auto k = static_cast<std::size_t>(d.components());
    for (std::size_t r = 0; r < d.tags.size(); ++r) {
        const std::int64_t tag = map_tag(d.tags[r]);
        std::size_t count = k;
        if (d.kind == DataKind::ElementNode) count = k * static_cast<std::size_t>(d.nodes[r]);
        if (binary) {
            if (tag < 0 || tag > std::numeric_limits<std::int32_t>::max())
                throw OutputError(std::string("$") + name + " '" + d.name() + "': tag " + std::to_string(tag) +
                                  " does not fit the 32-bit tags of binary data sections");
            out.raw<std::int32_t>(static_cast<std::int32_t>(tag));
            if (d.kind == DataKind::ElementNode) out.raw<std::int32_t>(d.nodes[r]);
            for (std::size_t i = 0; i < count; ++i) out.raw<double>(d.values[at++]);
        } else {
            out << tag;
            if (d.kind == DataKind::ElementNode) out << " " << d.nodes[r];
            for (std::size_t i = 0; i < count; ++i) {
                out << " ";
                out.num(d.values[at++]);
            }
            out << "\n";
        }
    }
    if (binary) out << "\n";
    out << "$End" << name << "\n";
}

}  // namespace dmo::io::gmsh
