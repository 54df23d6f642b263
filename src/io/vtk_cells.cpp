#include "io/cell_quality.hpp"
#include "io/vtk_cells.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dmo/error.hpp"
#include "io/data_arrays.hpp"
#include "io/element_kinds.hpp"
#include "io/surface_blocks.hpp"
#include "io/text_scanner.hpp"

namespace dmo::io::vtk {

int cell_type(ElementType type) {
    switch (type) {
        case ElementType::Point: return 1;
        case ElementType::Line: return 3;
        case ElementType::Triangle: return 5;
        case ElementType::Quad: return 9;
        case ElementType::Tetrahedron: return 10;
        case ElementType::Hexahedron: return 12;
        case ElementType::Prism: return 13;
        case ElementType::Pyramid: return 14;
    }
    return 0;
}

std::array<std::uint8_t, 8> node_order(ElementType type) {
    if (type == ElementType::Prism) return {0, 2, 1, 3, 5, 4, 6, 7};
    return {0, 1, 2, 3, 4, 5, 6, 7};
}

namespace {

std::string cell_label(std::size_t c) { return "cell " + std::to_string(c + 1); }

// VTK's names of the cell types of the mesh model.
const char* vtk_name(ElementType kind) {
    switch (kind) {
        case ElementType::Point: return "vertex";
        case ElementType::Line: return "line";
        case ElementType::Triangle: return "triangle";
        case ElementType::Quad: return "quad";
        case ElementType::Tetrahedron: return "tetra";
        case ElementType::Hexahedron: return "hexahedron";
        case ElementType::Prism: return "wedge";
        case ElementType::Pyramid: return "pyramid";
    }
    return "?";
}

void check_node_count(ElementType kind, std::int64_t actual, std::size_t c, const std::string& path) {
    const int expected = nodes_per_element(kind);
    if (actual != expected)
        fail_file(path, cell_label(c) + ": VTK cell type " + std::to_string(cell_type(kind)) + " (" + vtk_name(kind) +
                            ") needs " + std::to_string(expected) + " nodes, found " + std::to_string(actual));
}

// The quadratic and higher-order cell types of VTK (vtkCellType.h); nodes 0
// where the type has no fixed node count.
struct HigherOrderCell {
    int type;
    int nodes;
    const char* name;
};
constexpr HigherOrderCell kHigherOrderCells[] = {
    {21, 3, "quadratic line"},
    {22, 6, "quadratic triangle"},
    {23, 8, "quadratic quad"},
    {24, 10, "quadratic tetrahedron"},
    {25, 20, "quadratic hexahedron"},
    {26, 15, "quadratic wedge"},
    {27, 13, "quadratic pyramid"},
    {28, 9, "biquadratic quad"},
    {29, 27, "triquadratic hexahedron"},
    {30, 6, "quadratic-linear quad"},
    {31, 12, "quadratic-linear wedge"},
    {32, 18, "biquadratic-quadratic wedge"},
    {33, 24, "biquadratic-quadratic hexahedron"},
    {34, 7, "biquadratic triangle"},
    {35, 4, "cubic line"},
    {36, 0, "quadratic polygon"},
    {37, 19, "triquadratic pyramid"},
    {51, 0, "parametric curve"},
    {52, 0, "parametric surface"},
    {53, 0, "parametric triangle surface"},
    {54, 0, "parametric quad surface"},
    {55, 0, "parametric tetrahedron region"},
    {56, 0, "parametric hexahedron region"},
    {60, 0, "higher-order line"},
    {61, 0, "higher-order triangle"},
    {62, 0, "higher-order quad"},
    {63, 0, "higher-order polygon"},
    {64, 0, "higher-order tetrahedron"},
    {65, 0, "higher-order wedge"},
    {66, 0, "higher-order pyramid"},
    {67, 0, "higher-order hexahedron"},
    {68, 0, "Lagrange curve"},
    {69, 0, "Lagrange triangle"},
    {70, 0, "Lagrange quadrilateral"},
    {71, 0, "Lagrange tetrahedron"},
    {72, 0, "Lagrange hexahedron"},
    {73, 0, "Lagrange wedge"},
    {74, 0, "Lagrange pyramid"},
    {75, 0, "Bezier curve"},
    {76, 0, "Bezier triangle"},
    {77, 0, "Bezier quadrilateral"},
    {78, 0, "Bezier tetrahedron"},
    {79, 0, "Bezier hexahedron"},
    {80, 0, "Bezier wedge"},
    {81, 0, "Bezier pyramid"},
};

// Linear VTK cells outside the mesh model.
const char* other_cell_name(std::int64_t type) {
    switch (type) {
        case 0: return "empty cell";
        case 6: return "triangle strip";
        case 8: return "pixel";
        case 11: return "voxel";
        case 15: return "pentagonal prism";
        case 16: return "hexagonal prism";
        case 41: return "convex point set";
        case 42: return "polyhedron";
        default: return nullptr;
    }
}

[[noreturn]] void fail_unsupported(std::int64_t type, std::int64_t nodes, std::size_t c, const std::string& path) {
    const std::string code = " (VTK cell type " + std::to_string(type) + ")";
    for (const HigherOrderCell& h : kHigherOrderCells)
        if (h.type == type)
            fail_file(path, cell_label(c) + ": " +
                                (h.nodes > 0 ? std::to_string(h.nodes) + "-node " + h.name
                                             : std::string(h.name) + " of " + std::to_string(nodes) + " nodes") +
                                code + ": " + linear_only_advice(path, false));
    if (const char* name = other_cell_name(type))
        fail_file(path, cell_label(c) + ": unsupported VTK cell type " + std::to_string(type) + " (" + name + ")");
    fail_file(path, cell_label(c) + ": unknown VTK cell type " + std::to_string(type));
}

}  // namespace

void append_cells(Mesh& mesh, const CellArrays& cells, std::size_t point_count, const std::string& path) {
    const std::size_t n = cells.count();
    if (cells.offsets.size() != n + 1) fail_file(path, "cell offsets do not match the cell count");
    if ((!cells.ref.empty() && cells.ref.size() != n) || (!cells.entity.empty() && cells.entity.size() != n))
        fail_file(path, "cell data size does not match the cell count");
    // Elements still to come per kind (the fixed-size cell types), so that a
    // block is given room for them when it starts: no growth by doubling
    // over large blocks.
    std::array<std::size_t, kElementTypeCount> remaining{};
    for (std::size_t c = 0; c < n; ++c)
        for (ElementType kind : kElementTypes)
            if (cells.types[c] == cell_type(kind)) ++remaining[static_cast<std::size_t>(kind)];
    for (const DataArray& a : cells.data)
        if (a.tuples() != n || a.value_count() != n * static_cast<std::size_t>(a.components))
            fail_file(path, "cell data array '" + a.name + "' has " + std::to_string(a.tuples()) +
                                " tuples, but there are " + std::to_string(n) + " cells");
    std::vector<std::size_t> element_cell;  // the cell of each element (when there is cell data)
    std::vector<std::int32_t> nodes;
    for (std::size_t c = 0; c < n; ++c) {
        const std::int64_t begin = cells.offsets[c];
        const std::int64_t end = cells.offsets[c + 1];
        if (begin < 0 || end < begin || end > static_cast<std::int64_t>(cells.connectivity.size()))
            fail_file(path, cell_label(c) + ": invalid cell offsets " + std::to_string(begin) + ".." + std::to_string(end));
        nodes.clear();
        for (std::int64_t i = begin; i < end; ++i) {
            const std::int64_t v = cells.connectivity[static_cast<std::size_t>(i)];
            if (v < 0 || v >= static_cast<std::int64_t>(point_count))
                fail_file(path, cell_label(c) + ": point index " + std::to_string(v) + " out of range [0, " +
                                    std::to_string(point_count) + ")");
            nodes.push_back(static_cast<std::int32_t>(v));
        }
        const auto k = static_cast<std::int64_t>(nodes.size());
        const std::optional<std::int32_t> ref = cells.ref.empty() ? std::nullopt : std::optional(cells.ref[c]);
        const std::optional<std::int32_t> entity = cells.entity.empty() ? std::nullopt : std::optional(cells.entity[c]);
        auto add = [&](ElementType type, std::size_t first, std::size_t count) {
            const std::size_t blocks = mesh.blocks.size();
            surface::append_element(mesh, type, std::span<const std::int32_t>(nodes.data() + first, count), ref, entity);
            std::size_t& left = remaining[static_cast<std::size_t>(type)];
            if (mesh.blocks.size() != blocks && left > 1) {  // a new block: room for the rest of its kind
                ElementBlock& block = mesh.blocks.back();
                block.nodes.reserve(left * count);
                if (ref) block.ref.reserve(left);
                if (entity) block.entity.reserve(left);
            }
            if (left > 0) --left;
            if (!cells.data.empty()) element_cell.push_back(c);
        };
        const std::int64_t type = cells.types[c];
        switch (type) {
            case 1: check_node_count(ElementType::Point, k, c, path); add(ElementType::Point, 0, 1); break;
            case 3: check_node_count(ElementType::Line, k, c, path); add(ElementType::Line, 0, 2); break;
            case 5: check_node_count(ElementType::Triangle, k, c, path); add(ElementType::Triangle, 0, 3); break;
            case 9: check_node_count(ElementType::Quad, k, c, path); add(ElementType::Quad, 0, 4); break;
            case 10: check_node_count(ElementType::Tetrahedron, k, c, path); add(ElementType::Tetrahedron, 0, 4); break;
            case 12:
            case 13:
            case 14: {
                const ElementType kind = type == 12   ? ElementType::Hexahedron
                                         : type == 13 ? ElementType::Prism
                                                      : ElementType::Pyramid;
                check_node_count(kind, k, c, path);
                const auto per = static_cast<std::size_t>(nodes_per_element(kind));
                const std::array<std::uint8_t, 8> order = node_order(kind);
                std::array<std::int32_t, 8> ordered{};
                for (std::size_t j = 0; j < per; ++j) ordered[j] = nodes[order[j]];
                std::copy(ordered.begin(), ordered.begin() + static_cast<std::ptrdiff_t>(per), nodes.begin());
                add(kind, 0, per);
                break;
            }
            case 2:  // poly-vertex
                if (k < 1) fail_file(path, cell_label(c) + ": empty poly-vertex");
                for (std::size_t i = 0; i < nodes.size(); ++i) add(ElementType::Point, i, 1);
                break;
            case 4:  // polyline
                if (k < 2) fail_file(path, cell_label(c) + ": a polyline needs at least 2 points");
                for (std::size_t i = 0; i + 1 < nodes.size(); ++i) add(ElementType::Line, i, 2);
                break;
            case 7: {  // polygon: only triangles and quads are part of the mesh model
                const auto polygon = surface::polygon_type(k);
                if (!polygon) fail_file(path, cell_label(c) + ": " + surface::polygon_problem(k));
                add(*polygon, 0, nodes.size());
                break;
            }
            default: fail_unsupported(type, k, c, path);
        }
    }
    for (const DataArray& a : cells.data)
        mesh.cell_data.push_back(element_cell.size() == n ? a : data::pick_tuples(a, element_cell));
}

namespace {

constexpr std::array<std::string_view, 4> kRefNames = {"gmsh:physical", "medit:ref", "CellEntityIds", "ref"};
constexpr std::array<std::string_view, 2> kEntityNames = {"gmsh:geometrical", "entity"};

template <std::size_t N>
int rank_of(const std::array<std::string_view, N>& names, std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == name) return static_cast<int>(i);
    return INT_MAX;
}

std::optional<std::vector<std::int32_t>> as_int32(const std::vector<double>& values) {
    std::vector<std::int32_t> out;
    out.reserve(values.size());
    for (double v : values) {
        if (!(v >= std::numeric_limits<std::int32_t>::min() && v <= std::numeric_limits<std::int32_t>::max()) ||
            v != std::trunc(v))
            return std::nullopt;
        out.push_back(static_cast<std::int32_t>(v));
    }
    return out;
}

}  // namespace

bool is_tag_name(std::string_view name) {
    return rank_of(kRefNames, name) != INT_MAX || rank_of(kEntityNames, name) != INT_MAX;
}

bool CellDataPick::wants(std::string_view name) const {
    return rank_of(kRefNames, name) < ref_rank_ || rank_of(kEntityNames, name) < entity_rank_;
}

void CellDataPick::offer(std::string_view name, const std::vector<double>& values) {
    const int ref_rank = rank_of(kRefNames, name);
    const int entity_rank = rank_of(kEntityNames, name);
    if (ref_rank >= ref_rank_ && entity_rank >= entity_rank_) return;
    auto ints = as_int32(values);
    if (!ints) return;  // not an integer array: not a reference
    if (ref_rank < ref_rank_) {
        ref_rank_ = ref_rank;
        ref = std::move(*ints);
    } else {
        entity_rank_ = entity_rank;
        entity = std::move(*ints);
    }
}

std::size_t cell_count(const Mesh& mesh) {
    std::size_t n = 0;
    for (const ElementBlock& block : mesh.blocks) n += block.size();
    return n;
}

CellDataOut writer_cell_data(const Mesh& mesh, const WriteOptions& options) {
    CellDataOut out;
    const std::size_t cells = cell_count(mesh);
    bool any_ref = false;
    for (const ElementBlock& block : mesh.blocks) any_ref = any_ref || !block.ref.empty();
    const std::string quality_name = options.cell_quality_name.empty() ? "quality" : options.cell_quality_name;
    for (const DataArray& a : mesh.cell_data)
        if (options.cell_quality.empty() || a.name != quality_name) out.arrays.push_back(&a);
    if (any_ref) {
        out.ref.reserve(cells);
        for (const ElementBlock& block : mesh.blocks) {
            if (block.ref.empty()) {
                out.ref.insert(out.ref.end(), block.size(), 0);
            } else {
                out.ref.insert(out.ref.end(), block.ref.begin(), block.ref.end());
            }
        }
        // A reference-named array that holds these values is read back as the
        // reference; a second "ref" array would only repeat it.
        for (const DataArray* a : out.arrays)
            if ((rank_of(kRefNames, a->name) != INT_MAX && data::holds(*a, out.ref)) || a->name == "ref") {
                out.ref.clear();
                break;
            }
    }
    if (!options.cell_quality.empty()) {
        out.quality = quality_per_cell(mesh, options.cell_quality);
        out.quality_name = quality_name;
    }
    return out;
}

}  // namespace dmo::io::vtk
