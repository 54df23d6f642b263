#include "optimizer/flat_faces.hpp"

#include <cmath>

#include "mesh/vec.hpp"

namespace dmo {
namespace {

constexpr double kFlatness = 1e-9;  // of the edge scale: coplanar to rounding, not "nearly flat"

// The plane normal of vertex v's faces, or zero when they are not coplanar.
Vec3 flat_normal(const SurfaceModel& model, std::int32_t v) {
    const auto faces = model.topology().vertex_faces.row(static_cast<std::size_t>(v));
    if (faces.empty()) return {};
    const std::vector<std::int32_t>& t = model.triangles();
    const std::vector<Vec3>& x = model.points();
    const Vec3& o = x[static_cast<std::size_t>(v)];
    Vec3 sum{};
    for (std::int32_t f : faces) {
        const Vec3 n = model.face_normal(f);
        sum = sum + (model.face_reoriented(f) ? -1.0 : 1.0) * n;
    }
    if (!(norm(sum) > 0)) return {};
    Vec3 n = normalized(sum);
    // An axis-aligned plane: every corner shares one coordinate with v exactly.
    for (int c = 0; c < 3; ++c) {
        bool same = true;
        for (std::int32_t f : faces)
            for (int i = 0; i < 3 && same; ++i) same = x[static_cast<std::size_t>(t[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(i)])][c] == o[c];
        if (same) {
            Vec3 axis{};
            axis[c] = n[c] < 0 ? -1.0 : 1.0;
            return axis;
        }
    }
    const double limit = kFlatness * model.edge_scale(v);
    for (std::int32_t f : faces)
        for (int i = 0; i < 3; ++i)
            if (std::abs(dot(x[static_cast<std::size_t>(t[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(i)])] - o, n)) > limit)
                return {};
    return n;
}

}  // namespace

FlatVertices find_flat_vertices(const SurfaceModel& model, const VertexRoles& roles) {
    FlatVertices flat;
    for (std::size_t v = 0; v < roles.role.size(); ++v) {
        if (roles.role[v] != VertexRole::Surface) continue;
        const Vec3 n = flat_normal(model, static_cast<std::int32_t>(v));
        if (!(norm2(n) > 0)) continue;
        if (flat.slot.empty()) flat.slot.assign(roles.role.size(), -1);
        flat.slot[v] = static_cast<std::int32_t>(flat.normal.size());
        // Oriented as the frames, so that surface meshes measure folds against it.
        flat.normal.push_back(dot(n, model.frame(static_cast<std::int32_t>(v)).normal) < 0 ? -1.0 * n : n);
    }
    return flat;
}

}  // namespace dmo
