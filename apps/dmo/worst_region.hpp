#pragma once
// The region of a mesh around its worst elements, for the 3D view of
// `--plot report.html`: the worst elements and the rings of elements around
// them (elements sharing a vertex with the previous ring), bounded in size.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo::cli {

struct WorstRegion {
    std::vector<std::int32_t> vertices;  ///< the mesh vertices used, ascending
    std::vector<std::size_t> elements;   ///< optimised element indices (element_qualities order), ring by ring
    std::vector<ElementType> types;      ///< per element
    std::vector<int> rings;              ///< per element: 0 for the worst ones, r for the r-th ring around them
    std::vector<std::int32_t> nodes;     ///< per element its nodes, as indices into `vertices`
    std::size_t seeds = 0;               ///< the first `seeds` elements are the worst ones, worst first
    std::size_t triangles = 0;           ///< triangles of all the elements' faces (a quad counts two)
    int rings_complete = 0;              ///< rings taken whole
    bool truncated = false;              ///< the last ring was cut to the triangle budget (the nearest kept)
};

/// Triangles of an element's faces: triangle 1, quad 2, tetrahedron 4,
/// pyramid 6, prism 8, hexahedron 12.
std::size_t face_triangles(ElementType type);

/// The `seed_count` worst elements of `quality` (NaN counts as worst) and up
/// to `max_rings` rings around them, while their faces' triangles stay
/// within `max_triangles` (the worst element is always taken).
WorstRegion worst_region(const Mesh& mesh, const MeshFrame& frame, std::span<const double> quality, std::size_t seed_count,
                         int max_rings, std::size_t max_triangles);

}  // namespace dmo::cli
