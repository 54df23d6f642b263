#pragma once
// What each vertex may do: move in the interior grid, slide along a boundary
// curve, or stay. Decided once from topology, user tags and options.
#include <cstdint>
#include <string>
#include <vector>

#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "mesh/topology.hpp"
#include "optimizer/boundary_curves.hpp"

namespace dmo {

/// Interior: flat grid (3D in tets, the plane in planar meshes). Curve: planar
/// boundary polyline. Surface: on the given or estimated surface. Feature: on an
/// estimated feature curve. Fixed: stays.
enum class VertexRole : std::uint8_t { Interior, Curve, Surface, Feature, Fixed };

/// Why a vertex is fixed (Free for movable vertices).
enum class FixedReason : std::uint8_t { Free, Isolated, User, NonManifold, Boundary, Corner };

struct VertexRoles {
    std::vector<VertexRole> role;
    std::vector<FixedReason> fixed_reason;
    BoundaryCurves curves;
    VertexCounts counts;
    std::vector<std::string> warnings;
};

/// Recomputes roles.counts from roles.role and roles.fixed_reason.
void recount_roles(VertexRoles& roles);

VertexRoles assign_roles(const Mesh& mesh, const Topology& topology, const MeshFrame& frame,
                         const OptimizeOptions& options);

}  // namespace dmo
