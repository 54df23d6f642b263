#pragma once
// The geometric model a mesh was made on, where its file says (Gmsh 4 node
// entities, Mesh::vertex_places): model points stay, curve vertices slide
// along their curve, surface vertices on their surface. The file's word
// replaces the crease detection on the surfaces it describes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dmo/mesh.hpp"
#include "mesh/topology.hpp"

namespace dmo {

/// Why mesh.vertex_places do not fit the mesh (a vertex of the boundary or of a
/// surface placed inside a volume, a planar boundary vertex on a surface, an
/// unknown place), or nothing when they fit or are absent.
std::optional<std::string> places_mismatch(const Mesh& mesh, const Topology& topology, bool planar);

/// The edges of `triangles` (3 vertex indices each) that lie on a model curve,
/// as vertex pairs: both ends on the same curve, or one on a curve and the
/// other on a model point bounding it, or both on the two points of a curve
/// without vertices of its own.
std::vector<std::int32_t> model_curve_edges(const Mesh& mesh, const std::vector<std::int32_t>& triangles);

/// The vertices on model points.
std::vector<std::int32_t> model_point_vertices(const Mesh& mesh);

}  // namespace dmo
