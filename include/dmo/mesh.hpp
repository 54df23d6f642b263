#pragma once
// The mesh model: plain arrays, in the order of the input file.
//
// A mesh holds vertices (always stored as 3D points, double precision) and
// element blocks in file order. The optimised element kind is the highest-
// dimensional kind present; lower-dimensional elements (boundary triangles,
// edges, points) are kept and written back and act as constraints.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dmo {

using Vec3 = std::array<double, 3>;

enum class ElementType : std::uint8_t { Point, Line, Triangle, Quad, Tetrahedron };

/// Number of nodes of an element type (Point 1, Line 2, Triangle 3, Quad 4, Tetrahedron 4).
int nodes_per_element(ElementType type);
/// Topological dimension (Point 0, Line 1, Triangle/Quad 2, Tetrahedron 3).
int topological_dimension(ElementType type);
/// Lower-case name ("triangle", ...).
const char* element_type_name(ElementType type);

/// A run of elements of one type, in file order.
struct ElementBlock {
    ElementType type = ElementType::Triangle;
    std::vector<std::int32_t> nodes;   ///< nodes_per_element(type) * size(), 0-based vertex indices
    std::vector<std::int32_t> ref;     ///< per-element reference / physical tag; empty when the file has none
    std::vector<std::int32_t> entity;  ///< per-element elementary (geometric entity) tag; empty when none
    std::vector<std::int64_t> ids;     ///< original element ids (e.g. Gmsh tags); empty means 1..n in order

    std::size_t size() const { return nodes.size() / static_cast<std::size_t>(nodes_per_element(type)); }
};

struct Mesh {
    int dimension = 3;                   ///< ambient dimension of the file (2 for planar formats that store x,y only)
    std::vector<Vec3> points;            ///< vertex coordinates; planar files have z = 0
    std::vector<std::int32_t> point_ref; ///< per-vertex reference; empty when none
    std::vector<std::int64_t> point_ids; ///< original vertex ids (e.g. Gmsh node tags); empty means 1..n
    std::vector<ElementBlock> blocks;    ///< element blocks in file order

    // User constraints read from files (Medit), 0-based.
    std::vector<std::int32_t> corners;            ///< vertices that must not move
    std::vector<std::int32_t> required_vertices;  ///< vertices that must not move
    std::vector<std::int32_t> ridges;             ///< indices into the elements of kind Line (over all Line blocks, in order)

    /// Sections a format keeps verbatim for a faithful round trip, e.g.
    /// {"gmsh:PhysicalNames", "..."}; writers of other formats ignore them.
    std::vector<std::pair<std::string, std::string>> passthrough;

    /// The element type the optimiser works on: the highest-dimensional type
    /// present (Quad wins over Triangle only when no triangles are present).
    ElementType primary_type() const;
    /// All elements of `type`, concatenated over blocks in file order.
    std::vector<std::int32_t> elements_of(ElementType type) const;
    std::size_t count_of(ElementType type) const;
};

/// Orientation the quality of a mesh is measured in: tets whose file uses the
/// other handedness (total signed volume < 0) are measured mirrored, and
/// planar 2D elements along the plane normal that makes the total area positive.
struct MeshFrame {
    ElementType type = ElementType::Triangle;
    bool planar = false;     ///< 2D elements that all lie in one plane
    Vec3 normal{0, 0, 1};    ///< plane normal for planar meshes
    bool mirrored = false;   ///< tets stored in the left-handed convention
};

/// Detects element type, planarity and orientation convention of `mesh`.
MeshFrame detect_frame(const Mesh& mesh);

/// Checks structural validity: indices in range, finite coordinates, no empty
/// mesh. Throws InputError naming `source`, the element or vertex and the problem.
void validate(const Mesh& mesh, const std::string& source);

}  // namespace dmo
