#pragma once
// Greedy colouring of the movable vertices: two vertices conflict when they
// share an element, so vertices of one colour can move concurrently without
// reading each other. Vertices whose update also reads their two-ring (the
// surface guard's coverage test) conflict with the movable vertices of their
// two-ring too. Deterministic (vertex order), hence thread-count invariant.
#include <cstdint>
#include <vector>

#include "mesh/topology.hpp"

namespace dmo {

/// Vertex lists per colour, each in increasing vertex order. `reads_two_ring`
/// (per vertex, may be empty): the vertices whose update reads their two-ring.
std::vector<std::vector<std::int32_t>> color_vertices(const Csr& neighbors, const std::vector<std::uint8_t>& movable,
                                                      const std::vector<std::uint8_t>& reads_two_ring = {});

}  // namespace dmo
