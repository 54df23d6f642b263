#pragma once
// Estimated surfaces in the optimizer: which triangles define the surface
// (a surface mesh itself, or the boundary faces of a tet mesh), the surface
// model built from them, and the roles of the vertices on it.
#include <memory>

#include "dmo/optimize.hpp"
#include "mesh/topology.hpp"
#include "optimizer/vertex_roles.hpp"
#include "surface/surface_model.hpp"

namespace dmo {

/// Crease vertices the feature filter freed as tessellation noise: vertices of
/// dropped feature edges that lie on no kept one.
struct FreedCreases {
    std::size_t edges = 0, vertices = 0;
};

/// Builds the estimated surface of `topology` (its 2D elements, or a tet
/// mesh's boundary facets) with the mesh's user tags as features and corners.
/// With `freed`, also says what the feature filter freed.
std::unique_ptr<SurfaceModel> build_surface_model(const Mesh& mesh, const Topology& topology,
                                                  const OptimizeOptions& options, FreedCreases* freed = nullptr);

/// Surface meshes: orients the internal elements like the model (consistent
/// per component), so signed qualities see folds and not input orientation.
void orient_like_model(Topology& topology, const SurfaceModel& model);

/// Vertices on the surface that are not otherwise fixed slide: Smooth ones on
/// the surface, Feature ones on their feature curve; Corners stay. With
/// `keep_boundary`, vertices on the mesh boundary stay fixed.
void assign_surface_roles(const Topology& topology, const SurfaceModel& model, bool keep_boundary, VertexRoles& roles);

/// Builds the polylines of input feature edges that Feature vertices slide on;
/// a Feature vertex that ends up on no polyline is held as a corner.
void attach_feature_polylines(const Mesh& mesh, const SurfaceModel& model, VertexRoles& roles);

}  // namespace dmo
