// The orientation a mesh's quality is measured in (dmo/mesh.hpp: MeshFrame).
#include <cmath>

#include "dmo/mesh.hpp"
#include "mesh/mesh_utils.hpp"
#include "mesh/vec.hpp"

namespace dmo {

namespace {

Vec3 newell_normal(const Mesh& mesh, ElementType type) {
    const auto k = static_cast<std::size_t>(nodes_per_element(type));
    Vec3 sum{0, 0, 0};
    for (const ElementBlock& block : mesh.blocks) {  // in file order, without a copy of the connectivity
        if (block.type != type) continue;
        const std::vector<std::int32_t>& cells = block.nodes;
        for (std::size_t e = 0; e + k <= cells.size(); e += k) {
            const Vec3& a = mesh.points[cells[e]];
            for (std::size_t j = 1; j + 1 < k; ++j) sum = sum + cross(mesh.points[cells[e + j]] - a, mesh.points[cells[e + j + 1]] - a);
        }
    }
    return sum;
}

bool all_in_plane(const Mesh& mesh, const Vec3& n) {
    if (mesh.points.empty()) return true;
    const double diag = bounding_diagonal(mesh.points);
    const double d0 = dot(mesh.points[0], n);
    for (const Vec3& p : mesh.points)
        if (std::abs(dot(p, n) - d0) > 1e-12 * diag) return false;
    return true;
}

}  // namespace

MeshFrame detect_frame(const Mesh& mesh) {
    MeshFrame frame;
    frame.type = mesh.primary_type();
    if (frame.type == ElementType::Tetrahedron) {
        double total = 0;  // block by block, in file order (no copy of the connectivity)
        for (const ElementBlock& block : mesh.blocks) {
            if (block.type != frame.type) continue;
            const std::vector<std::int32_t>& cells = block.nodes;
            for (std::size_t e = 0; e + 4 <= cells.size(); e += 4) {
                const Vec3& a = mesh.points[cells[e]];
                total += det3(mesh.points[cells[e + 1]] - a, mesh.points[cells[e + 2]] - a, mesh.points[cells[e + 3]] - a);
            }
        }
        frame.mirrored = total < 0;
        return frame;
    }
    // Exactly axis-aligned planes keep an exact normal (no rounding of z = 0 meshes).
    bool flat_z = true;
    for (const Vec3& p : mesh.points) flat_z = flat_z && p[2] == mesh.points[0][2];
    const Vec3 newell = newell_normal(mesh, frame.type);
    if (flat_z || mesh.dimension == 2) {
        frame.planar = true;
        frame.normal = {0, 0, newell[2] < 0 ? -1.0 : 1.0};
        return frame;
    }
    const Vec3 n = normalized(newell);
    if (norm2(n) > 0 && all_in_plane(mesh, n)) {
        frame.planar = true;
        frame.normal = n;
    }
    return frame;
}

}  // namespace dmo
