#pragma once
// Greedy colouring of the movable vertices: two vertices conflict when they
// share an element, so vertices of one colour can move concurrently without
// reading each other. Deterministic (vertex order), hence thread-count invariant.
#include <cstdint>
#include <vector>

#include "mesh/topology.hpp"

namespace dmo {

/// Vertex lists per colour, each in increasing vertex order.
std::vector<std::vector<std::int32_t>> color_vertices(const Csr& neighbors, const std::vector<std::uint8_t>& movable);

}  // namespace dmo
