#pragma once
// Adjacency derived once from the element list: vertex -> elements and
// vertex -> vertices (CSR), and the boundary facets (faces of volume
// elements, edges of 2D elements, used by exactly one element) with
// non-manifold detection. Elements may be of several kinds of one dimension.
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

/// Read access to elements stored as ElementList or Topology hold them.
struct ElementSpan {
    std::span<const std::int32_t> nodes;
    std::span<const std::int32_t> offsets;  ///< element starts (count + 1); empty when every element has `uniform` nodes
    int uniform = 0;
    std::size_t count() const {
        return offsets.empty() ? (uniform > 0 ? nodes.size() / static_cast<std::size_t>(uniform) : 0) : offsets.size() - 1;
    }
    std::span<const std::int32_t> operator[](std::size_t e) const {
        return offsets.empty() ? nodes.subspan(e * static_cast<std::size_t>(uniform), static_cast<std::size_t>(uniform))
                               : nodes.subspan(static_cast<std::size_t>(offsets[e]), static_cast<std::size_t>(offsets[e + 1] - offsets[e]));
    }
};

/// Elements of one kind or of several of the same dimension, nodes
/// concatenated in element order. For one kind `offsets` and `types` are
/// empty (element e starts at e * nodes_per_element(type)).
struct ElementList {
    ElementType type = ElementType::Triangle;  ///< the kind, when there is one (else the first element's)
    std::vector<std::int32_t> nodes;
    std::vector<std::int32_t> offsets;        ///< several kinds: element starts, size count + 1
    std::vector<ElementType> types;           ///< several kinds: each element's
    bool mixed() const { return !types.empty(); }
    std::size_t count() const {
        return mixed() ? types.size() : nodes.size() / static_cast<std::size_t>(nodes_per_element(type));
    }
    ElementSpan view() const { return {nodes, offsets, mixed() ? 0 : nodes_per_element(type)}; }
};

struct Topology {
    ElementType type = ElementType::Triangle;  ///< the kind when there is one (nodes > 0), else the first element's
    int dimension = 2;                   ///< topological dimension of the elements (2 or 3)
    int nodes = 3;                       ///< nodes per element; 0 when the kinds are mixed
    std::uint8_t kinds = 0;              ///< bit per ElementType present
    std::vector<std::int32_t> elements;  ///< the elements (orientation-normalised), concatenated
    std::vector<std::int32_t> offsets;   ///< mixed kinds: element starts (size count + 1); else empty
    std::vector<ElementType> types;      ///< mixed kinds: each element's kind; else empty
    Csr vertex_elements;                 ///< elements incident to each vertex
    Csr vertex_neighbors;                ///< vertices sharing an element with each vertex (sorted, no self)
    /// Boundary facets (edges of 2D elements, triangles and quads of volume
    /// elements, used by exactly one element), oriented as seen from their
    /// element, concatenated; facet f is boundary_facets[facet_offsets[f] .. facet_offsets[f + 1]).
    std::vector<std::int32_t> boundary_facets;
    std::vector<std::int32_t> facet_offsets{0};
    std::vector<std::uint8_t> on_boundary;   ///< per vertex: lies on a boundary facet
    std::vector<std::uint8_t> non_manifold;  ///< per vertex: on a facet shared by > 2 elements (or a bow-tie)
    std::size_t non_manifold_facets = 0;
    /// Internal surfaces of volume meshes (add_internal_surfaces in
    /// internal_surfaces.hpp: material interfaces, stored interior faces),
    /// laid out like the boundary facets; on_internal per vertex, empty when none.
    std::vector<std::int32_t> internal_facets;
    std::vector<std::int32_t> internal_offsets{0};
    std::vector<std::uint8_t> on_internal;

    bool mixed() const { return nodes == 0; }
    ElementSpan view() const { return {elements, offsets, nodes}; }
    std::size_t element_count() const { return mixed() ? types.size() : elements.size() / static_cast<std::size_t>(nodes); }
    ElementType type_of(std::size_t e) const { return mixed() ? types[e] : type; }
    std::size_t first_node(std::size_t e) const { return mixed() ? static_cast<std::size_t>(offsets[e]) : e * static_cast<std::size_t>(nodes); }
    int node_count(std::size_t e) const { return mixed() ? offsets[e + 1] - offsets[e] : nodes; }
    std::span<const std::int32_t> element(std::size_t e) const {
        return {elements.data() + first_node(e), static_cast<std::size_t>(node_count(e))};
    }
    std::size_t facet_count() const { return facet_offsets.size() - 1; }
    std::span<const std::int32_t> facet(std::size_t f) const {
        return {boundary_facets.data() + facet_offsets[f], static_cast<std::size_t>(facet_offsets[f + 1] - facet_offsets[f])};
    }
    std::size_t internal_count() const { return internal_offsets.size() - 1; }
    std::span<const std::int32_t> internal_facet(std::size_t f) const {
        return {internal_facets.data() + internal_offsets[f], static_cast<std::size_t>(internal_offsets[f + 1] - internal_offsets[f])};
    }
    /// On the boundary or on an internal surface.
    bool on_model_surface(std::size_t v) const { return on_boundary[v] || (!on_internal.empty() && on_internal[v]); }
    bool has(ElementType t) const { return (kinds >> static_cast<int>(t)) & 1u; }
    /// True when every element is of kind `t`.
    bool only(ElementType t) const { return kinds == (1u << static_cast<int>(t)); }
};

/// Builds the topology of `elements` over `vertex_count` vertices.
Topology build_topology(ElementList elements, std::size_t vertex_count);
/// The same for elements of one kind (`nodes_per_element(type)` indices each).
Topology build_topology(ElementType type, std::vector<std::int32_t> elements, std::size_t vertex_count);

/// Per vertex, the elements that contain it, ascending; an element listing a
/// vertex twice appears twice in its row.
Csr vertex_incidence(const ElementSpan& elements, std::size_t vertex_count);
/// The same for elements of `nodes` vertex indices each.
Csr vertex_incidence(const std::vector<std::int32_t>& elements, int nodes, std::size_t vertex_count);

/// The surface as triangles: the boundary facets of volume elements, the
/// triangles of a surface mesh; each quad as the triangles (0 1 2) and (0 2 3).
std::vector<std::int32_t> surface_triangles(const Topology& topology);
/// The surface the optimiser keeps vertices on: surface_triangles() followed
/// by the internal surfaces' facets as triangles (quads split the same way).
std::vector<std::int32_t> model_triangles(const Topology& topology);

}  // namespace dmo
