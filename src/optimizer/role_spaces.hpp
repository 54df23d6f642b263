#pragma once
// The candidate space of each vertex role, built from the problem at the
// vertex's current one-ring: the grid spans the one-ring's extent along each
// axis, capped at kReach times the input one-ring's reach.
#include <algorithm>
#include <cmath>

#include "mesh/vec.hpp"
#include "optimizer/candidate_spaces.hpp"
#include "optimizer/problem.hpp"

namespace dmo {

inline double capped(const Problem& p, std::int32_t v, double extent) {
    return std::min(extent, kReach * p.input_reach[static_cast<std::size_t>(v)]);
}

/// The largest |<w - origin, axes[k]>| over the one-ring w of v, capped, per axis.
template <std::size_t D>
std::array<double, D> ring_extents(const Problem& p, std::int32_t v, const Vec3& origin, const std::array<Vec3, D>& axes) {
    std::array<double, D> extents{};
    for (std::int32_t w : p.topology.vertex_neighbors.row(v)) {
        const Vec3 d = p.mesh.points[w] - origin;
        for (std::size_t k = 0; k < D; ++k) extents[k] = std::max(extents[k], std::abs(dot(d, axes[k])));
    }
    for (std::size_t k = 0; k < D; ++k) extents[k] = capped(p, v, extents[k]);
    return extents;
}

/// Tet interiors: the axis-aligned box around the vertex.
inline VolumeSpace volume_space(const Problem& p, std::int32_t v) {
    VolumeSpace space;
    space.origin = p.mesh.points[v];
    for (std::int32_t w : p.topology.vertex_neighbors.row(v))
        for (int k = 0; k < 3; ++k) space.extents[k] = std::max(space.extents[k], std::abs(p.mesh.points[w][k] - space.origin[k]));
    for (int k = 0; k < 3; ++k) space.extents[k] = capped(p, v, space.extents[k]);
    return space;
}

/// Planar interiors: the mesh's plane.
inline FlatSpace<2> flat_space(const Problem& p, std::int32_t v) {
    FlatSpace<2> space;
    space.origin = p.mesh.points[v];
    space.axes = p.axes2;
    space.extents = ring_extents<2>(p, v, space.origin, p.axes2);
    return space;
}

/// Planar interiors of a z = const plane (the usual case): the same grid without multiplications.
inline PlaneXYSpace plane_xy_space(const Problem& p, std::int32_t v) {
    const FlatSpace<2> flat = flat_space(p, v);
    PlaneXYSpace space;
    space.origin = flat.origin;
    space.sign = p.axes2[1][1];
    space.extents = flat.extents;
    return space;
}

/// Surface meshes with a given surface: the tangent plane (normal `n` at the vertex) mapped onto it.
inline GivenSurfaceSpace given_surface_space(const Problem& p, std::int32_t v, const Vec3& n) {
    GivenSurfaceSpace space;
    space.surface = p.options.surface.get();
    space.origin = p.mesh.points[v];
    space.axes = plane_axes(n);
    space.extents = ring_extents<2>(p, v, space.origin, space.axes);
    return space;
}

/// The estimated surface around the vertex's nearest original vertex; `fan`
/// is prepared for v at its current position.
inline EstimatedSurfaceSpace estimated_surface_space(const Problem& p, std::int32_t v, const SurfaceGuard::Fan& fan) {
    EstimatedSurfaceSpace space;
    space.model = p.model.get();
    space.guard = p.guard.get();
    space.fan = &fan;
    space.vertex = v;
    space.k = p.nearest[v];
    space.p0 = p.model->parameters(space.k, p.mesh.points[v]);
    const Frame& f = p.model->frame(space.k);
    const std::array<double, 2> extents = ring_extents<2>(p, v, p.mesh.points[v], std::array<Vec3, 2>{f.t1, f.t2});
    space.extents = extents;
    return space;
}

/// Tet boundaries: the line along the estimated surface's normal, within the guard's band.
inline NormalLineSpace normal_line_space(const Problem& p, std::int32_t v, const SurfaceGuard::Fan& fan) {
    NormalLineSpace line;
    line.guard = p.guard.get();
    line.fan = &fan;
    line.vertex = v;
    line.k = p.nearest[v];
    line.origin = p.mesh.points[v];
    const auto uv = p.model->parameters(line.k, line.origin);
    line.normal = p.model->surface_normal(line.k, uv[0], uv[1]);
    line.reach = p.guard->limit(line.k) * 2.0;  // with the default initial scale 0.5, the first grid spans the guard's band
    return line;
}

/// Planar boundaries and surface feature lines: arc length along the input polyline.
inline CurveSpace curve_space(const Problem& p, std::int32_t v) {
    const CurvePosition& pos = p.roles.curves.position[v];
    CurveSpace space;
    space.curve = &p.roles.curves.curves[static_cast<std::size_t>(pos.curve)];
    space.s = pos.s;
    for (std::int32_t w : p.topology.vertex_neighbors.row(v))
        space.reach = std::max(space.reach, norm(p.mesh.points[w] - p.mesh.points[v]));
    space.reach = capped(p, v, space.reach);
    return space;
}

/// Surface feature lines: the polyline, with the surface guard.
inline GuardedCurveSpace guarded_curve_space(const Problem& p, std::int32_t v, const SurfaceGuard::Fan& fan) {
    GuardedCurveSpace space;
    static_cast<CurveSpace&>(space) = curve_space(p, v);
    space.guard = p.guard.get();
    space.fan = &fan;
    space.vertex = v;
    return space;
}

}  // namespace dmo
