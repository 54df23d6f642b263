#pragma once
// The adjacency of a triangle surface, built once and shared by the estimated
// surface (surface/surface_model) and the surface guard: faces per vertex,
// one-rings, edges with their faces. Degenerate triangles (a repeated vertex)
// are left out of the adjacency but listed as such.
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/topology.hpp"

namespace dmo {

struct SurfaceTopology {
    std::vector<std::uint8_t> degenerate;  ///< per face: a repeated vertex
    std::size_t degenerate_faces = 0;
    Csr vertex_faces;                      ///< non-degenerate faces per vertex, ascending
    Csr vertex_all_faces;                  ///< every face per vertex, degenerate ones too, ascending
    Csr vertex_neighbors;                  ///< one-ring per vertex (corners of its faces), ascending
    std::vector<std::array<std::int32_t, 2>> edges;  ///< sorted vertex pairs (a < b), in pair order
    Csr edge_faces;                        ///< per edge: its faces, ascending
    std::vector<std::int32_t> face_edges;  ///< 3 per face: edge id of (t[i], t[i+1]), -1 for degenerate faces
};

/// The adjacency of `triangles` (3 vertex indices each) over `vertex_count` vertices.
SurfaceTopology build_surface_topology(const std::vector<std::int32_t>& triangles, std::size_t vertex_count);

}  // namespace dmo
