#pragma once
// Gmsh post-processing sections: $NodeData, $ElementData and
// $ElementNodeData (the same syntax in MSH 2.2 and 4.1). A section that is
// one plain array over all nodes or all elements (one string tag, its name;
// time 0, time step 0; no partition) becomes a Mesh data array; any other
// (time series, partitions, partial coverage, $ElementNodeData) is kept in
// Mesh::passthrough under data_key(kind) as its ASCII body and written back
// to Gmsh as read, its node and element tags being those of the mesh.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dmo/mesh.hpp"
#include "io/text_scanner.hpp"
#include "io/text_sink.hpp"

namespace dmo::io::gmsh {

enum class DataKind : std::uint8_t { Node, Element, ElementNode };

/// "NodeData", "ElementData", "ElementNodeData".
const char* data_section_name(DataKind kind);
/// Passthrough key of a kept section: "gmsh:NodeData", ...
std::string data_key(DataKind kind);

struct DataSection {
    DataKind kind = DataKind::Node;
    std::vector<std::string> strings;  ///< string tags, unquoted (the first is the name)
    std::vector<double> reals;         ///< real tags (the time)
    std::vector<std::int64_t> ints;    ///< integer tags: time step, components, records, [partition]
    std::vector<std::int64_t> tags;    ///< node or element tag of each record
    std::vector<std::int32_t> nodes;   ///< ElementNode: nodes of each record's element
    std::vector<double> values;        ///< record by record

    int components() const { return static_cast<int>(ints[1]); }
    std::string name() const { return strings.empty() ? std::string() : strings[0]; }
};

/// Reads the string, real and integer tags after the section header line
/// (checking components >= 1 and a record count >= 0); leaves the scanner
/// after the last integer tag.
void read_data_header(TextScanner& scanner, DataSection& section);
/// Reads the records of an ASCII section (`remaining` bytes are left in the file).
void read_data_records(TextScanner& scanner, DataSection& section, std::size_t remaining);
/// The section's body in ASCII syntax (exact doubles), ending with a newline.
std::string data_to_text(const DataSection& section);
/// Parses data_to_text output (or an ASCII body read from a file).
DataSection data_from_text(DataKind kind, std::string_view text);

/// A plain section for one array: name, time 0, step 0.
DataSection section_of(DataKind kind, const DataArray& array, const std::vector<std::int64_t>& tags);

/// Writes "$<Name>", the body (records in binary when `binary`, tags through
/// `map_tag`) and "$End<Name>".
void write_data(TextSink& out, const DataSection& section, bool binary,
                const std::function<std::int64_t(std::int64_t)>& map_tag);

}  // namespace dmo::io::gmsh
