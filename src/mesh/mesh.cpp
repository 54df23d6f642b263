#include "dmo/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dmo/error.hpp"

namespace dmo {

int nodes_per_element(ElementType type) {
    switch (type) {
        case ElementType::Point: return 1;
        case ElementType::Line: return 2;
        case ElementType::Triangle: return 3;
        case ElementType::Quad: return 4;
        case ElementType::Tetrahedron: return 4;
        case ElementType::Hexahedron: return 8;
        case ElementType::Prism: return 6;
        case ElementType::Pyramid: return 5;
    }
    return 0;
}

int topological_dimension(ElementType type) {
    switch (type) {
        case ElementType::Point: return 0;
        case ElementType::Line: return 1;
        case ElementType::Triangle:
        case ElementType::Quad: return 2;
        case ElementType::Tetrahedron:
        case ElementType::Hexahedron:
        case ElementType::Prism:
        case ElementType::Pyramid: return 3;
    }
    return 0;
}

const char* element_type_name(ElementType type) {
    switch (type) {
        case ElementType::Point: return "point";
        case ElementType::Line: return "line";
        case ElementType::Triangle: return "triangle";
        case ElementType::Quad: return "quad";
        case ElementType::Tetrahedron: return "tetrahedron";
        case ElementType::Hexahedron: return "hexahedron";
        case ElementType::Prism: return "prism";
        case ElementType::Pyramid: return "pyramid";
    }
    return "?";
}

ElementType Mesh::primary_type() const {
    bool has[kElementTypeCount] = {};
    for (const ElementBlock& block : blocks)
        if (block.size() > 0) has[static_cast<int>(block.type)] = true;
    for (ElementType t : {ElementType::Tetrahedron, ElementType::Hexahedron, ElementType::Prism, ElementType::Pyramid})
        if (has[static_cast<int>(t)]) return t;
    if (has[static_cast<int>(ElementType::Triangle)]) return ElementType::Triangle;
    if (has[static_cast<int>(ElementType::Quad)]) return ElementType::Quad;
    if (has[static_cast<int>(ElementType::Line)]) return ElementType::Line;
    return ElementType::Point;
}

std::vector<std::int32_t> Mesh::elements_of(ElementType type) const {
    std::vector<std::int32_t> out;
    for (const ElementBlock& block : blocks)
        if (block.type == type) out.insert(out.end(), block.nodes.begin(), block.nodes.end());
    return out;
}

std::size_t Mesh::count_of(ElementType type) const {
    std::size_t n = 0;
    for (const ElementBlock& block : blocks)
        if (block.type == type) n += block.size();
    return n;
}

bool is_integer(ValueType type) { return type != ValueType::Float32 && type != ValueType::Float64; }

const char* value_type_name(ValueType type) {
    switch (type) {
        case ValueType::Int8: return "Int8";
        case ValueType::UInt8: return "UInt8";
        case ValueType::Int16: return "Int16";
        case ValueType::UInt16: return "UInt16";
        case ValueType::Int32: return "Int32";
        case ValueType::UInt32: return "UInt32";
        case ValueType::Int64: return "Int64";
        case ValueType::UInt64: return "UInt64";
        case ValueType::Float32: return "Float32";
        case ValueType::Float64: return "Float64";
    }
    return "?";
}

namespace {

void validate_arrays(const std::vector<DataArray>& arrays, std::size_t tuples, const char* kind, const std::string& source) {
    for (const DataArray& a : arrays) {
        const std::size_t expected = tuples * static_cast<std::size_t>(std::max(a.components, 0));
        const std::size_t other = is_integer(a.type) ? a.reals.size() : a.integers.size();
        if (a.components < 1 || a.value_count() != expected || other != 0)
            throw InputError(source + ": " + kind + " array '" + a.name + "' has " + std::to_string(a.value_count()) +
                             " values, expected " + std::to_string(expected) + " (" + std::to_string(tuples) +
                             " tuples of " + std::to_string(a.components) + ")");
    }
}

// Vertex places and model curves (see Mesh): what the optimiser looks up by
// vertex index or by curve tag.
void validate_model(const Mesh& mesh, const std::string& source) {
    const std::size_t places = mesh.vertex_places.size();
    if (places != 0 && places != mesh.points.size())
        throw InputError(source + ": " + std::to_string(places) + " vertex places for " +
                         std::to_string(mesh.points.size()) + " vertices (expected one per vertex, or none)");
    for (std::size_t i = 0; i < places; ++i) {
        const int dim = mesh.vertex_places[i].dim;
        if (dim < -1 || dim > 3)
            throw InputError(source + ": vertex " + std::to_string(i + 1) + " lies on a model entity of dimension " +
                             std::to_string(dim) + " (expected 0 to 3, or -1 for unknown)");
    }
    for (std::size_t c = 1; c < mesh.model_curves.size(); ++c)
        if (mesh.model_curves[c].tag <= mesh.model_curves[c - 1].tag)
            throw InputError(source + ": model curve " + std::to_string(mesh.model_curves[c].tag) +
                             (mesh.model_curves[c].tag == mesh.model_curves[c - 1].tag ? " is listed twice"
                                                                                        : " is out of order (model curves go by increasing tag)"));
}

}  // namespace

void validate_data(const Mesh& mesh) {
    std::size_t total = 0;
    for (const ElementBlock& block : mesh.blocks) total += block.size();
    validate_arrays(mesh.point_data, mesh.points.size(), "point", "mesh data");
    validate_arrays(mesh.cell_data, total, "cell", "mesh data");
}

void validate(const Mesh& mesh, const std::string& source) {
    if (mesh.points.empty()) throw InputError(source + ": the mesh has no vertices");
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        for (double c : mesh.points[i])
            if (!std::isfinite(c))
                throw InputError(source + ": vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
    const auto n = static_cast<std::int64_t>(mesh.points.size());
    std::size_t total = 0;
    for (const ElementBlock& block : mesh.blocks) {
        const int k = nodes_per_element(block.type);
        if (block.nodes.size() % static_cast<std::size_t>(k) != 0)
            throw InputError(source + ": a " + element_type_name(block.type) + " block has a partial element");
        for (std::size_t e = 0; e < block.size(); ++e)
            for (int j = 0; j < k; ++j) {
                const std::int32_t v = block.nodes[e * k + j];
                if (v < 0 || v >= n)
                    throw InputError(source + ": " + element_type_name(block.type) + " " + std::to_string(e + 1) +
                                     " refers to vertex " + std::to_string(static_cast<std::int64_t>(v) + 1) +
                                     ", but there are " + std::to_string(n) + " vertices");
            }
        // A hexahedron, prism or pyramid naming a vertex twice has no shape
        // the metrics can measure (e.g. a pyramid whose apex is a base vertex).
        if (topological_dimension(block.type) == 3 && block.type != ElementType::Tetrahedron)
            for (std::size_t e = 0; e < block.size(); ++e)
                for (int i = 0; i < k; ++i)
                    for (int j = i + 1; j < k; ++j)
                        if (block.nodes[e * k + i] == block.nodes[e * k + j])
                            throw InputError(source + ": " + element_type_name(block.type) + " " + std::to_string(e + 1) +
                                             " names vertex " + std::to_string(static_cast<std::int64_t>(block.nodes[e * k + i]) + 1) +
                                             " twice (nodes " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                                             "): a collapsed element; write it as the kind it has collapsed to (a prism, pyramid or tetrahedron)");
        if (!block.ref.empty() && block.ref.size() != block.size())
            throw InputError(source + ": reference count does not match the element count");
        total += block.size();
    }
    if (total == 0) throw InputError(source + ": the mesh has no elements");
    validate_arrays(mesh.point_data, mesh.points.size(), "point", source);
    validate_arrays(mesh.cell_data, total, "cell", source);
    for (const auto* list : {&mesh.corners, &mesh.required_vertices})
        for (std::int32_t v : *list)
            if (v < 0 || v >= n) throw InputError(source + ": constrained vertex " + std::to_string(v + 1) + " out of range");
    validate_model(mesh, source);
}

}  // namespace dmo
