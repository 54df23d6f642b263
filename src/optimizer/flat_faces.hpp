#pragma once
// Surface vertices whose input faces all lie in one plane (a CAD model's flat
// faces, a flat material interface): they move in that plane, exactly, not on
// the estimated surface, whose frames may tilt where a fit reaches past the
// flat face. An axis-aligned plane (every vertex of those faces with the same
// coordinate, bit for bit) keeps that coordinate bit-identical.
#include <cstdint>
#include <vector>

#include "dmo/mesh.hpp"
#include "optimizer/vertex_roles.hpp"
#include "surface/surface_model.hpp"

namespace dmo {

struct FlatVertices {
    std::vector<std::int32_t> slot;  ///< per vertex: index into `normal`, -1 when not flat (empty: none)
    std::vector<Vec3> normal;        ///< unit plane normals, oriented as the model's frame normals
    bool flat(std::int32_t v) const { return !slot.empty() && slot[static_cast<std::size_t>(v)] >= 0; }
    const Vec3& normal_of(std::int32_t v) const {
        return normal[static_cast<std::size_t>(slot[static_cast<std::size_t>(v)])];
    }
};

/// The Surface-role vertices of `roles` whose faces in `model` are coplanar:
/// every corner of them within 1e-9 of the vertex's edge scale of the plane.
FlatVertices find_flat_vertices(const SurfaceModel& model, const VertexRoles& roles);

}  // namespace dmo
