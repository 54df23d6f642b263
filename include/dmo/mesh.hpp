#pragma once
// The mesh model: plain arrays, in the order of the input file.
//
// A mesh holds vertices (always stored as 3D points, double precision) and
// element blocks in file order. The optimised element kind is the highest-
// dimensional kind present; lower-dimensional elements (boundary triangles,
// edges, points) are kept and written back and act as constraints.
//
// Data arrays of the file (VTK/VTU point and cell arrays, Gmsh $NodeData and
// $ElementData) are kept in point_data and cell_data and written back where
// the output format can carry them. Point data is NOT re-interpolated when
// the optimiser moves vertices: each vertex keeps its values.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dmo {

using Vec3 = std::array<double, 3>;

/// Linear element kinds. Node orders are Gmsh's (= VTK's, but for the prism,
/// whose bottom triangle 0 1 2 winds counter-clockwise seen from the top 3 4 5
/// here): a hexahedron's bottom face 0 1 2 3 and top 4 5 6 7 (4 above 0), a
/// pyramid's base 0 1 2 3 and apex 4.
enum class ElementType : std::uint8_t { Point, Line, Triangle, Quad, Tetrahedron, Hexahedron, Prism, Pyramid };

/// Every kind, in enum order.
inline constexpr ElementType kElementTypes[] = {ElementType::Point,       ElementType::Line,       ElementType::Triangle,
                                                ElementType::Quad,        ElementType::Tetrahedron, ElementType::Hexahedron,
                                                ElementType::Prism,       ElementType::Pyramid};
inline constexpr int kElementTypeCount = 8;

/// Number of nodes of an element type (Point 1, Line 2, Triangle 3, Quad 4,
/// Tetrahedron 4, Hexahedron 8, Prism 6, Pyramid 5).
int nodes_per_element(ElementType type);
/// Topological dimension (Point 0, Line 1, Triangle/Quad 2, the others 3).
int topological_dimension(ElementType type);
/// Lower-case name ("triangle", "hexahedron", "prism", "pyramid", ...).
const char* element_type_name(ElementType type);

/// The numeric type of a data array in its file. A writer of the same
/// format writes the array back in this type (bit-identical values); Gmsh
/// stores every value as a double and reads back Float64.
enum class ValueType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

/// True for the integer types (all but Float32 and Float64).
bool is_integer(ValueType type);
/// VTK XML name of the type ("Int32", "Float64", ...).
const char* value_type_name(ValueType type);

/// A named array of value tuples, `components` values per tuple, tuple by
/// tuple. The values live in `integers` for integer types (UInt64 values
/// above INT64_MAX keep their bits, wrapped into int64) and in `reals` for
/// Float32/Float64 (a Float32 value is held exactly as a double); the other
/// vector is empty.
struct DataArray {
    std::string name;
    int components = 1;
    ValueType type = ValueType::Float64;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;

    std::size_t value_count() const { return is_integer(type) ? integers.size() : reals.size(); }
    std::size_t tuples() const { return components > 0 ? value_count() / static_cast<std::size_t>(components) : 0; }
    /// Value i as a double (exact for floats and integers up to 2^53).
    double value(std::size_t i) const {
        return is_integer(type) ? static_cast<double>(integers[i]) : reals[i];
    }
};

/// A run of elements of one type, in file order.
struct ElementBlock {
    ElementType type = ElementType::Triangle;
    std::vector<std::int32_t> nodes;   ///< nodes_per_element(type) * size(), 0-based vertex indices
    std::vector<std::int32_t> ref;     ///< per-element reference / physical tag; empty when the file has none
    std::vector<std::int32_t> entity;  ///< per-element elementary (geometric entity) tag; empty when none
    std::vector<std::int64_t> ids;     ///< original element ids (e.g. Gmsh tags); empty means 1..n in order

    std::size_t size() const { return nodes.size() / static_cast<std::size_t>(nodes_per_element(type)); }
};

/// Where a vertex lies on the geometric model the mesh was made from (a Gmsh 4
/// node block's entity): on a model point (dim 0), a curve (1), a surface (2)
/// or inside a volume (3), and the entity's tag.
struct ModelPlace {
    std::int8_t dim = -1;  ///< -1: unknown
    std::int32_t tag = 0;
};
/// A model curve and the tags of the model points that bound it (none for a closed curve, e.g. a circle without a vertex).
struct ModelCurve {
    std::int32_t tag = 0;
    std::vector<std::int32_t> points;
};

struct Mesh {
    int dimension = 3;                   ///< ambient dimension of the file (2 for planar formats that store x,y only)
    std::vector<Vec3> points;            ///< vertex coordinates; planar files have z = 0
    std::vector<std::int32_t> point_ref; ///< per-vertex reference; empty when none
    std::vector<std::int64_t> point_ids; ///< original vertex ids (e.g. Gmsh node tags); empty means 1..n
    std::vector<ElementBlock> blocks;    ///< element blocks in file order

    /// Point data: one tuple per vertex, in vertex order. Values stay with
    /// their vertex when it moves (no re-interpolation).
    std::vector<DataArray> point_data;
    /// Cell data: one tuple per element over all blocks, blocks in file order
    /// (the cell order of a VTK file; a VTK cell split into several elements,
    /// such as a polyline, gives each of them the cell's tuple).
    std::vector<DataArray> cell_data;

    // User constraints read from files (Medit), 0-based.
    std::vector<std::int32_t> corners;            ///< vertices that must not move
    std::vector<std::int32_t> required_vertices;  ///< vertices that must not move
    std::vector<std::int32_t> ridges;             ///< indices into the elements of kind Line (over all Line blocks, in order)

    // The geometric model (Gmsh 4.1 with $Entities): what the optimiser may
    // keep fixed (model points) or move along (curves, surfaces).
    std::vector<ModelPlace> vertex_places;  ///< per vertex, or empty when the file does not say
    std::vector<ModelCurve> model_curves;   ///< sorted by tag; from $Entities

    /// Sections a format keeps verbatim for a faithful round trip, e.g.
    /// {"gmsh:PhysicalNames", "..."}, or Gmsh data sections that are not one
    /// plain array ("gmsh:NodeData", "gmsh:ElementData",
    /// "gmsh:ElementNodeData": time steps, partitions, values per element
    /// node); writers of other formats ignore them (data_left_out names the
    /// data ones). "dmo:unread" notes an array a reader could not keep.
    std::vector<std::pair<std::string, std::string>> passthrough;

    /// The first, in enum order, of the highest-dimensional kinds present
    /// (MeshFrame says which kinds the optimiser works on).
    ElementType primary_type() const;
    /// All elements of `type`, concatenated over blocks in file order.
    std::vector<std::int32_t> elements_of(ElementType type) const;
    std::size_t count_of(ElementType type) const;
};

/// What the optimiser works on and the orientation its quality is measured
/// in: the elements of the highest topological dimension present, of one
/// kind or several (tets, hexahedra, prisms, pyramids together; triangles and
/// quads together). Volume kinds whose file uses the other handedness (their
/// total signed corner volume < 0) are measured mirrored, each kind on its
/// own; planar 2D elements along the plane normal that makes the total area
/// positive.
struct MeshFrame {
    ElementType type = ElementType::Triangle;  ///< the first optimised kind in enum order (the kind, when there is one)
    int dimension = 2;                          ///< topological dimension of the optimised kinds
    std::uint8_t kinds = 0;                     ///< bit per ElementType: the optimised kinds present
    bool planar = false;     ///< 2D elements that all lie in one plane
    Vec3 normal{0, 0, 1};    ///< plane normal for planar meshes
    std::uint8_t mirrored_kinds = 0;  ///< bit per volume kind stored in the left-handed convention

    bool has(ElementType t) const { return (kinds >> static_cast<int>(t)) & 1u; }
    bool mirrored(ElementType t) const { return (mirrored_kinds >> static_cast<int>(t)) & 1u; }
    /// More than one kind is optimised.
    bool mixed() const { return (kinds & (kinds - 1)) != 0; }
    /// Elements of kind `t` are optimised (the others are kept and constrain).
    bool optimised(ElementType t) const { return has(t); }
    bool volume() const { return dimension == 3; }
    /// "tetrahedron", or the kinds joined by '+' ("hexahedron+prism").
    std::string kinds_name() const;
};

/// Where an optimised element (numbered as element_qualities() numbers
/// them: optimised kinds only, blocks in file order) stands in its file.
struct ElementLabel {
    ElementType type = ElementType::Triangle;
    std::int64_t id = 0;    ///< the file's element id (Gmsh tags), else its 1-based place among all the file's elements
    bool has_ref = false;   ///< the element carries a reference / physical tag
    std::int32_t ref = 0;
};

/// The number of optimised elements of `mesh` (of every kind `frame` optimises).
std::size_t optimised_element_count(const Mesh& mesh, const MeshFrame& frame);
/// The label of optimised element `index` (0-based) of `mesh`.
ElementLabel optimised_element_label(const Mesh& mesh, const MeshFrame& frame, std::size_t index);

/// Detects the optimised kinds, planarity and orientation conventions of `mesh`.
MeshFrame detect_frame(const Mesh& mesh);

/// Checks structural validity: indices in range, finite coordinates, no empty
/// mesh, vertex places (none or one per vertex, dimensions -1 to 3), model
/// curves sorted by tag, each tag once. Throws InputError naming `source`, the
/// element or vertex and the problem.
void validate(const Mesh& mesh, const std::string& source);
/// Checks that every data array has a tuple per vertex or element; throws
/// InputError "mesh data: point array 'T' has ... values, expected ...".
void validate_data(const Mesh& mesh);

}  // namespace dmo
