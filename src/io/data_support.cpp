// What an output format cannot carry of a mesh's data arrays and kept
// sections, for the warnings of the command-line tool.
#include <string>
#include <vector>

#include "dmo/io.hpp"
#include "io/data_arrays.hpp"
#include "io/gmsh_data.hpp"

namespace dmo {
namespace {

std::string describe(const char* kind, const DataArray& a) {
    return std::string(kind) + " array '" + a.name + "' (" + value_type_name(a.type) + ", " +
           std::to_string(a.components) + (a.components == 1 ? " component)" : " components)");
}

}  // namespace

std::vector<std::string> data_left_out(const Mesh& mesh, const std::string& path, Format format) {
    if (format == Format::Auto) format = detect_format(path);
    const std::string name = format_name(format);
    const bool arrays = format == Format::Vtk || format == Format::Vtu || format == Format::Gmsh;
    std::vector<std::string> out;
    const std::string no_place = ": " + name + " files have no place for it";
    if (!arrays) {
        for (const DataArray& a : mesh.point_data) out.push_back(describe("point", a) + no_place);
        for (const DataArray& a : mesh.cell_data) out.push_back(describe("cell", a) + no_place);
    }
    for (const auto& [key, value] : mesh.passthrough) {
        if (key == io::data::kUnread) out.push_back(value + ": not read (unsupported type)");
        if (format == Format::Gmsh) continue;
        for (const auto kind : {io::gmsh::DataKind::Node, io::gmsh::DataKind::Element, io::gmsh::DataKind::ElementNode})
            if (key == io::gmsh::data_key(kind)) {
                // The name: the first string tag, on the line after the count.
                const std::size_t start = value.find('\n') + 1;
                std::string label = value.substr(start, value.find('\n', start) - start);
                if (label.size() >= 2 && label.front() == '"') label = label.substr(1, label.size() - 2);
                out.push_back(std::string("Gmsh $") + io::gmsh::data_section_name(kind) + " '" + label + "'" +
                              (kind == io::gmsh::DataKind::ElementNode ? " (values per element node)"
                                                                       : " (not one plain array over the mesh)") +
                              ": only Gmsh output keeps it, not " + name);
            }
    }
    return out;
}

}  // namespace dmo
