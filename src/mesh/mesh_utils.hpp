#pragma once
// Small derived quantities of a mesh that several modules need.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "dmo/mesh.hpp"
#include "mesh/vec.hpp"

namespace dmo {

/// Lowest and highest corner of the axis-aligned bounding box (zeros for no points).
inline std::pair<Vec3, Vec3> bounding_box(const std::vector<Vec3>& points) {
    if (points.empty()) return {};
    Vec3 lo = points.front(), hi = lo;
    for (const Vec3& p : points)
        for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    return {lo, hi};
}

/// Length of the diagonal of the axis-aligned bounding box (0 for no points).
inline double bounding_diagonal(const std::vector<Vec3>& points) {
    const auto [lo, hi] = bounding_box(points);
    return norm(hi - lo);
}

/// The elements of the frame's type with left-handed tets normalised to the
/// right-handed convention; the connectivity stored in the mesh is untouched.
inline std::vector<std::int32_t> oriented(std::vector<std::int32_t> cells, const MeshFrame& frame) {
    if (frame.mirrored)
        for (std::size_t e = 0; e + 4 <= cells.size(); e += 4) std::swap(cells[e + 1], cells[e + 2]);
    return cells;
}
inline std::vector<std::int32_t> oriented_elements(const Mesh& mesh, const MeshFrame& frame) {
    return oriented(mesh.elements_of(frame.type), frame);
}

/// oriented_elements() of a mesh that is a working copy: a tet mesh's single
/// tet block is moved out instead of copied (nothing reads a working copy's
/// tets once its topology holds them; triangle blocks keep their references,
/// which the surface roles read).
inline std::vector<std::int32_t> take_oriented_elements(Mesh& mesh, const MeshFrame& frame) {
    if (frame.type == ElementType::Tetrahedron &&
        std::count_if(mesh.blocks.begin(), mesh.blocks.end(), [](const ElementBlock& b) { return b.type == ElementType::Tetrahedron; }) == 1)
        for (ElementBlock& block : mesh.blocks)
            if (block.type == ElementType::Tetrahedron) return oriented(std::exchange(block.nodes, {}), frame);
    return oriented_elements(mesh, frame);
}

}  // namespace dmo
