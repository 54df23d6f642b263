#pragma once
// Candidate spaces: where a vertex may be. Each maps a D-dimensional
// parameter to a 3D position; the DMO grid lives in parameter space, so every
// candidate is already where the vertex is allowed to be (nothing is projected
// after the move).
//
// A space provides:
//   static constexpr int dims;                 parameter dimension D
//   Param start() const;                       parameter of the current position
//   Param extent() const;                      one-ring extent per axis (grid half-extent = scale * extent)
//   Vec3 map(const Param&) const;              parameter -> position
// and an affine space (map(xi) = origin + sum_k xi[k] * axis(k)) also
//   Vec3 origin; Vec3 axis(int k) const;
// which lets a fast evaluator generate the candidate grid itself.
#include <array>

#include "dmo/mesh.hpp"
#include "mesh/vec.hpp"
#include "dmo/given_surface.hpp"
#include "optimizer/boundary_curves.hpp"
#include "surface/surface_guard.hpp"
#include "surface/surface_model.hpp"

namespace dmo {

/// A flat D-dimensional grid through `origin` spanned by orthonormal `axes`:
/// D = 3 for tet interiors, D = 2 for planar meshes (the plane's axes).
template <int D>
struct FlatSpace {
    static constexpr int dims = D;
    using Param = std::array<double, D>;
    Vec3 origin{};
    std::array<Vec3, D> axes{};
    Param extents{};

    Param start() const { return Param{}; }
    Param extent() const { return extents; }
    Vec3 axis(int k) const { return axes[static_cast<std::size_t>(k)]; }
    Vec3 map(const Param& xi) const {
        // Zero axis components add exactly 0, so axis-aligned spaces keep the other coordinates exact.
        Vec3 p = origin;
        for (int k = 0; k < D; ++k)
            for (int c = 0; c < 3; ++c) p[c] += xi[k] * axes[k][c];
        return p;
    }
};

/// The volume around a tet-mesh vertex: the axis-aligned 3D grid (a FlatSpace
/// with the identity axes, without the multiplications by zero).
struct VolumeSpace {
    static constexpr int dims = 3;
    using Param = std::array<double, 3>;
    Vec3 origin{};
    Param extents{};

    Param start() const { return Param{}; }
    Param extent() const { return extents; }
    Vec3 axis(int k) const { return {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0}; }
    Vec3 map(const Param& xi) const { return {origin[0] + xi[0], origin[1] + xi[1], origin[2] + xi[2]}; }
};

/// The z = const plane (the usual planar mesh): origin + (u, sign * v, 0),
/// the axes of plane_axes() for a normal (0, 0, sign) without multiplications.
struct PlaneXYSpace {
    static constexpr int dims = 2;
    using Param = std::array<double, 2>;
    Vec3 origin{};
    double sign = 1.0;
    Param extents{};

    Param start() const { return Param{}; }
    Param extent() const { return extents; }
    Vec3 axis(int k) const { return k == 0 ? Vec3{1, 0, 0} : Vec3{0, sign, 0}; }
    Vec3 map(const Param& xi) const { return {origin[0] + xi[0], origin[1] + sign * xi[1], origin[2]}; }
};

/// Arc length along a frozen input polyline (planar boundaries).
struct CurveSpace {
    static constexpr int dims = 1;
    using Param = std::array<double, 1>;
    const PolylineCurve* curve = nullptr;
    double s = 0;
    double reach = 0;  ///< one-ring extent (largest distance to a neighbour)

    Param start() const { return {s}; }
    Param extent() const { return {reach}; }
    Vec3 map(const Param& xi) const { return curve->at(xi[0]); }
};

/// A polyline of input feature edges on a surface, with the surface guard.
struct GuardedCurveSpace : CurveSpace {
    const SurfaceGuard* guard = nullptr;
    const SurfaceGuard::Fan* fan = nullptr;  ///< prepared for this vertex
    std::int32_t vertex = 0;
    bool admissible(const Vec3& x) const { return guard->admissible(vertex, *fan, x); }
};

/// The tangent plane of a vertex on a given surface, mapped onto the surface
/// by its projector: candidates are generated on the surface itself.
struct GivenSurfaceSpace {
    static constexpr int dims = 2;
    using Param = std::array<double, 2>;
    const GivenSurface* surface = nullptr;
    Vec3 origin{};
    std::array<Vec3, 2> axes{};
    Param extents{};

    Param start() const { return Param{}; }
    Param extent() const { return extents; }
    Vec3 map(const Param& xi) const { return surface->project(origin + xi[0] * axes[0] + xi[1] * axes[1]); }
    /// map() of xi[0..m) at once: one projector call where the surface projects many points.
    void map_many(const Param* xi, int m, Vec3* out) const {
        for (int i = 0; i < m; ++i) out[i] = origin + xi[i][0] * axes[0] + xi[i][1] * axes[1];
        if (surface->project_many) {
            surface->project_many(out, static_cast<std::size_t>(m), out);
        } else {
            for (int i = 0; i < m; ++i) out[i] = surface->project(out[i]);
        }
    }
    /// A level's grid (last axis fastest) at once: one projector call where the surface projects many points.
    void map_grid(const std::array<std::array<double, 64>, 2>& axis, int n, Vec3* out) const {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                out[i * n + j] = origin + axis[0][static_cast<std::size_t>(i)] * axes[0] + axis[1][static_cast<std::size_t>(j)] * axes[1];
        const auto count = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
        if (surface->project_many) {
            surface->project_many(out, count, out);
        } else {
            for (std::size_t k = 0; k < count; ++k) out[k] = surface->project(out[k]);
        }
    }
};

/// A line through the vertex along the surface normal, within the guard: lets
/// a tet-boundary vertex leave the estimated surface by up to the tolerance
/// where that improves its tets (flat boundary tets need it).
struct NormalLineSpace {
    static constexpr int dims = 1;
    using Param = std::array<double, 1>;
    const SurfaceGuard* guard = nullptr;
    const SurfaceGuard::Fan* fan = nullptr;  ///< prepared for this vertex at its current position
    std::int32_t vertex = 0, k = 0;
    Vec3 origin{}, normal{};
    double reach = 0;

    Param start() const { return {0.0}; }
    Param extent() const { return {reach}; }
    Vec3 map(const Param& xi) const { return origin + xi[0] * normal; }
    bool admissible(const Vec3& x) const { return guard->admissible(k, *fan, x); }
};

/// The estimated surface: parameters (u, v) in the tangent frame of the
/// vertex's nearest original vertex k, mapped by the blended patches (eq. 13).
struct EstimatedSurfaceSpace {
    static constexpr int dims = 2;
    using Param = std::array<double, 2>;
    const SurfaceModel* model = nullptr;
    const SurfaceGuard* guard = nullptr;
    const SurfaceGuard::Fan* fan = nullptr;  ///< prepared for this vertex (current positions around it)
    std::int32_t vertex = 0;
    std::int32_t k = 0;
    Param p0{};
    Param extents{};

    Param start() const { return p0; }
    Param extent() const { return extents; }
    Vec3 map(const Param& xi) const { return model->surface_point(k, xi[0], xi[1]); }
    /// map() of params[0..m) into out[0..m) (m <= 16), the blend shared across them.
    void map_many(const Param* params, int m, Vec3* out) const {
        double us[16], vs[16];
        for (int i = 0; i < m; ++i) us[i] = params[i][0], vs[i] = params[i][1];
        model->surface_points(k, us, vs, m, out);
    }
    /// k's own patch, without the blend: screens the candidates (the best few are then mapped by `map`).
    Vec3 map_screen(const Param& xi) const { return model->patch_surface_point(k, xi[0], xi[1]); }
    /// map_screen over the grid axis[0] x axis[1] (last axis fastest).
    void map_screen_grid(const std::array<std::array<double, 64>, 2>& axis, int n, Vec3* out) const {
        model->patch_surface_grid(k, axis[0].data(), n, axis[1].data(), n, out);
    }
    bool admissible(const Vec3& x) const { return guard->admissible(k, *fan, x); }
};

}  // namespace dmo
