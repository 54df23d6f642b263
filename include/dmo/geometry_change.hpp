#pragma once
// How much an optimisation changed the geometry: the two-sided distance
// between the input and output surfaces (the boundary faces of a tet mesh, or
// the surface mesh itself) and the volume change.
#include <cstdint>
#include <optional>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

struct GeometryChange {
    double diagonal = 0;                     ///< bounding-box diagonal of the input
    double hausdorff = 0;                    ///< sampled two-sided Hausdorff distance, absolute
    double mean_distance = 0;                ///< area-weighted mean distance, absolute
    double max_vertex_move = 0;              ///< largest vertex displacement, absolute
    std::optional<double> relative_volume;   ///< output / input volume (tets, closed planar or surface meshes)
    double hausdorff_relative() const { return diagonal > 0 ? hausdorff / diagonal : 0.0; }
    double mean_relative() const { return diagonal > 0 ? mean_distance / diagonal : 0.0; }
};

/// Compares `after` (same connectivity, moved vertices) with `before`.
GeometryChange compare_geometry(const Mesh& before, const Mesh& after);

/// The same with only the input positions kept (the connectivity is `after`'s),
/// so that a caller need not hold a copy of the whole input mesh.
GeometryChange compare_geometry(const std::vector<Vec3>& before_points, const Mesh& after);

/// The same with the surface to measure given (3 vertex indices per triangle,
/// as surface_triangles() or OptimizeOptions::surface_triangles give it): a tet
/// mesh's topology is then not derived again. Throws InputError on an index
/// out of range or a length not a multiple of 3.
GeometryChange compare_geometry(const std::vector<Vec3>& before_points, const Mesh& after,
                                const std::vector<std::int32_t>& surface);

/// The triangles of a mesh's surface: a tet mesh's boundary facets (oriented
/// outwards), a triangle mesh's triangles, each quad as two triangles.
std::vector<std::int32_t> surface_triangles(const Mesh& mesh);

}  // namespace dmo
