#pragma once
// Adjacency derived once from the element list: vertex -> elements and
// vertex -> vertices (CSR), and the boundary facets (faces of tets, edges of
// 2D elements, used by exactly one element) with non-manifold detection.
#include <cstdint>
#include <span>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

struct Csr {
    std::vector<std::int32_t> offsets{0};  ///< size = rows + 1
    std::vector<std::int32_t> items;
    std::span<const std::int32_t> row(std::size_t r) const {
        return {items.data() + offsets[r], static_cast<std::size_t>(offsets[r + 1] - offsets[r])};
    }
    std::size_t rows() const { return offsets.size() - 1; }
};

struct Topology {
    ElementType type = ElementType::Triangle;
    int nodes = 3;                       ///< nodes per element
    std::vector<std::int32_t> elements;  ///< primary elements (orientation-normalised), nodes per element each
    Csr vertex_elements;                 ///< elements incident to each vertex
    Csr vertex_neighbors;                ///< vertices sharing an element with each vertex (sorted, no self)
    /// Boundary facets (2 nodes for 2D elements, 3 for tets), oriented as seen from their element.
    std::vector<std::int32_t> boundary_facets;
    std::vector<std::uint8_t> on_boundary;   ///< per vertex: lies on a boundary facet
    std::vector<std::uint8_t> non_manifold;  ///< per vertex: on a facet shared by > 2 elements (or a bow-tie)
    std::size_t non_manifold_facets = 0;

    std::size_t element_count() const { return elements.size() / static_cast<std::size_t>(nodes); }
};

/// Builds the topology of `elements` (`nodes` per element, type `type`) over
/// `vertex_count` vertices.
Topology build_topology(ElementType type, std::vector<std::int32_t> elements, std::size_t vertex_count);

/// Per vertex, the elements (`nodes` vertex indices each) that contain it,
/// ascending; an element listing a vertex twice appears twice in its row.
Csr vertex_incidence(const std::vector<std::int32_t>& elements, int nodes, std::size_t vertex_count);

/// The surface as triangles: the boundary facets of tets, the triangles of a
/// triangle mesh, each quad as the triangles (0 1 2) and (0 2 3).
std::vector<std::int32_t> surface_triangles(const Topology& topology);

}  // namespace dmo
