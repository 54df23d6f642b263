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

enum class VertexRole : std::uint8_t { Interior, Curve, Surface, Fixed };

struct VertexRoles {
    std::vector<VertexRole> role;
    BoundaryCurves curves;
    VertexCounts counts;
    std::vector<std::string> warnings;
};

VertexRoles assign_roles(const Mesh& mesh, const Topology& topology, const MeshFrame& frame,
                         const OptimizeOptions& options);

}  // namespace dmo
