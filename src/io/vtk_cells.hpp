#pragma once
// Pieces shared by the legacy VTK (.vtk) and XML VTU (.vtu) readers and
// writers: VTK cell type codes, the conversion of VTK cell arrays into
// element blocks, the names of cell arrays taken as references, and the cell
// data the writers emit.
#include <array>
#include <climits>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dmo/io.hpp"
#include "dmo/mesh.hpp"

namespace dmo::io::vtk {

/// VTK cell type code: 1 vertex, 3 line, 5 triangle, 9 quad, 10 tetra,
/// 12 hexahedron, 13 wedge, 14 pyramid.
int cell_type(ElementType type);

/// Node j of a VTK cell of `type` is node order[j] of the element in the
/// mesh model's order, and the other way round (the permutations are their
/// own inverses). VTK's hexahedron, pyramid and the other kinds share the
/// model's (Gmsh's) order; its wedge is mirrored: the base 0 1 2 winds
/// clockwise seen from the top 3 4 5 (vtkWedge: the base normal points away
/// from the top), while a Gmsh prism's winds counter-clockwise. Swapping
/// nodes 1 and 2 and nodes 4 and 5 maps one to the other, so a prism keeps
/// its orientation (and a VTK file its exact node lists) through VTK.
std::array<std::uint8_t, 8> node_order(ElementType type);

/// Cells as VTK stores them: cell c has the nodes
/// connectivity[offsets[c] .. offsets[c + 1]) and the type types[c].
struct CellArrays {
    std::vector<std::int64_t> offsets{0};
    std::vector<std::int64_t> connectivity;
    std::vector<std::int64_t> types;
    std::vector<std::int32_t> ref;     ///< one per cell, or empty
    std::vector<std::int32_t> entity;  ///< one per cell, or empty
    std::vector<DataArray> data;       ///< cell data arrays, one tuple per cell

    std::size_t count() const { return types.size(); }
};

/// Appends the cells to `mesh` as element blocks (consecutive cells of one
/// type share a block). Accepted: 1 vertex, 2 poly-vertex (a Point per node),
/// 3 line, 4 polyline (a Line per segment), 5 triangle, 7 polygon with 3 or 4
/// nodes, 9 quad, 10 tetra, 12 hexahedron, 13 wedge, 14 pyramid (nodes put in
/// the model's order, see node_order); a split cell's ref/entity and data
/// tuples go to all its pieces. The data arrays become mesh.cell_data.
/// A quadratic or higher-order cell is an InputError naming the cell, its
/// kind and how to convert the mesh to first order; any other type
/// "unsupported VTK cell type T (name)" or "unknown VTK cell type T"; a
/// fixed-size cell with a wrong node count says so. Checks the offsets and
/// that node indices are in [0, point_count).
void append_cells(Mesh& mesh, const CellArrays& cells, std::size_t point_count, const std::string& path);

/// Chooses, among the cell data arrays of a file, the one taken as the
/// element reference ("gmsh:physical", "medit:ref", "CellEntityIds", "ref",
/// in this order of preference) and the one taken as the geometric entity
/// ("gmsh:geometrical", "entity").
class CellDataPick {
public:
    /// True when an array of this name would be used (so it is worth reading).
    bool wants(std::string_view name) const;
    /// Offers the values of array `name`; kept when the name is preferred over
    /// the current choice and all values are integers in the int32 range.
    void offer(std::string_view name, const std::vector<double>& values);

    std::vector<std::int32_t> ref;
    std::vector<std::int32_t> entity;

private:
    int ref_rank_ = INT_MAX;
    int entity_rank_ = INT_MAX;
};

/// Names of the cell arrays read as references or entities (CellDataPick).
bool is_tag_name(std::string_view name);

/// The cell data the VTK writers emit, one value per cell in block order.
struct CellDataOut {
    /// The mesh's cell arrays, less one named like the quality (replaced by it).
    std::vector<const DataArray*> arrays;
    /// Empty when no block has refs, or when one of `arrays` named like a
    /// reference already holds them (it is read back as the reference); else
    /// 0 for blocks without.
    std::vector<std::int32_t> ref;
    /// options.cell_quality over all cells (io/cell_quality.hpp: NaN for the
    /// elements it gives no value). Empty when no quality was given.
    std::vector<double> quality;
    std::string quality_name;
};

/// Builds the cell data; throws OutputError when options.cell_quality has
/// neither one value per element nor one per optimised element.
CellDataOut writer_cell_data(const Mesh& mesh, const WriteOptions& options);

/// Total number of elements over all blocks.
std::size_t cell_count(const Mesh& mesh);

}  // namespace dmo::io::vtk
