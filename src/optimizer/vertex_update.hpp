#pragma once
// One vertex update: the candidate space of the vertex's role, the search
// (Algorithm 1) with the sweep's evaluator, and the move when it improves.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "mesh/vec.hpp"
#include "optimizer/fast_mean_ratio.hpp"
#include "optimizer/polish_evaluator.hpp"
#include "optimizer/polish_search.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/role_spaces.hpp"
#include "optimizer/untangling_evaluator.hpp"
#include "optimizer/vertex_search.hpp"

namespace dmo {

/// Per-thread buffers of a vertex update.
struct UpdateScratch {
    SearchScratch search;
    SurfaceGuard::Fan fan;
};

inline const std::vector<Vec3>* element_normals(const Problem& p) {
    return p.element_normal.empty() ? nullptr : &p.element_normal;
}

/// Whether a search result is worth the move (options.min_improvement).
template <int D, class Evaluator>
bool worth_moving(const Problem& p, const SearchResult<D>& r, const Evaluator& eval) {
    if constexpr (std::is_same_v<Evaluator, UntanglingEvaluator<ResultBox>>) return r.improved;  // scores, not qualities
    if constexpr (DescentEvaluator<Evaluator>)  // polish scores: a gain above rounding
        return r.improved && r.quality - r.start_quality > 1e-9 * std::abs(r.start_quality);
    return r.improved && (p.options.min_improvement <= 0 ||
                          eval.to_quality(r.quality) - eval.to_quality(r.start_quality) > p.options.min_improvement);
}

/// Moves v to an improving search result inside the result box; returns the
/// move relative to the local edge length (0 when the vertex stays).
template <int D, class Evaluator>
double accept(Problem& p, std::int32_t v, const SearchResult<D>& r, const Evaluator& eval) {
    if (!worth_moving(p, r, eval) || !p.box.contains(r.position)) return 0.0;
    const double move = norm(r.position - p.mesh.points[v]) / p.local_length[v];
    p.mesh.points[v] = r.position;
    return move;
}

/// On the estimated surface; tet boundary vertices below `offset_below` are
/// then also searched along the normal, within the guard's band (flat boundary
/// tets improve only if a vertex may leave the surface a little).
template <class Evaluator>
double update_on_estimated_surface(Problem& p, std::int32_t v, Evaluator& eval, UpdateScratch& u, double offset_below) {
    // The fast volume evaluators do not use the reference normal (no need to estimate one for them).
    constexpr bool normal_free = std::is_same_v<Evaluator, MeanRatioTerms<3, false>> || std::is_same_v<Evaluator, MeanRatioTerms<3, true>>;
    p.guard->prepare(v, p.mesh.points, u.fan);
    const EstimatedSurfaceSpace space = estimated_surface_space(p, v, u.fan);
    eval.gather(p.topology, p.mesh.points, v,
                normal_free ? p.frame.normal : p.model->surface_normal(space.k, space.p0[0], space.p0[1]), element_normals(p));
    const auto r = search_vertex(space, eval, p.search, u.search);
    const bool moved = worth_moving(p, r, eval);
    if (moved) p.nearest[v] = p.model->nearest_original(r.position, space.k);
    double move = accept(p, v, r, eval);
    if (p.topology.dimension != 3 || !p.options.boundary_offset || !(eval.to_quality(r.quality) < offset_below))
        return move;
    if (moved) p.guard->prepare(v, p.mesh.points, u.fan);  // v has moved
    const NormalLineSpace line = normal_line_space(p, v, u.fan);
    // Unmoved, the fast volume evaluator's one-ring still holds.
    if (moved || !normal_free) eval.gather(p.topology, p.mesh.points, v, line.normal, element_normals(p));
    move += accept(p, v, search_vertex(line, eval, p.search, u.search), eval);
    return move;
}

/// On a flat face of the input: in its plane (axis-aligned planes keep their coordinate exactly).
template <class Evaluator>
double update_in_plane(Problem& p, std::int32_t v, Evaluator& eval, UpdateScratch& u) {
    const Vec3& n = p.flat.normal_of(v);
    FlatSpace<2> space;
    space.origin = p.mesh.points[v];
    space.axes = plane_axes(n);
    space.extents = ring_extents<2>(p, v, space.origin, space.axes);
    eval.gather(p.topology, p.mesh.points, v, n, element_normals(p));
    return accept(p, v, search_vertex(space, eval, p.search, u.search), eval);
}

/// On a given surface; folding is measured against each element's input normal.
template <class Evaluator>
double update_on_given_surface(Problem& p, std::int32_t v, Evaluator& eval, UpdateScratch& u) {
    const Vec3 normal = p.options.surface->normal(p.mesh.points[v]);  // once: a projector may pay per call
    eval.gather(p.topology, p.mesh.points, v, normal, element_normals(p));
    return accept(p, v, search_vertex(given_surface_space(p, v, normal), eval, p.search, u.search), eval);
}

/// On an input polyline (planar boundaries, surface feature lines): the vertex
/// stays exactly on it; on surfaces the guard also keeps its new faces near
/// the input surface.
template <class Evaluator>
double update_on_curve(Problem& p, std::int32_t v, Evaluator& eval, UpdateScratch& u, bool surface_feature) {
    SearchResult<1> r;
    if (surface_feature) {
        p.guard->prepare(v, p.mesh.points, u.fan);
        eval.gather(p.topology, p.mesh.points, v, p.model->frame(v).normal, element_normals(p));
        r = search_vertex(guarded_curve_space(p, v, u.fan), eval, p.search, u.search);
    } else {
        eval.gather(p.topology, p.mesh.points, v, p.frame.normal);
        r = search_vertex(curve_space(p, v), eval, p.search, u.search);
    }
    if (worth_moving(p, r, eval)) p.roles.curves.position[v].s = r.param[0];
    return accept(p, v, r, eval);
}

/// In the volume (tets) or the plane (planar meshes).
template <class Evaluator>
double update_interior(Problem& p, std::int32_t v, Evaluator& eval, UpdateScratch& u) {
    eval.gather(p.topology, p.mesh.points, v, p.frame.normal);
    if (p.topology.dimension == 3) return accept(p, v, search_vertex(volume_space(p, v), eval, p.search, u.search), eval);
    if (p.frame.normal[0] == 0 && p.frame.normal[1] == 0)
        return accept(p, v, search_vertex(plane_xy_space(p, v), eval, p.search, u.search), eval);
    return accept(p, v, search_vertex(flat_space(p, v), eval, p.search, u.search), eval);
}

/// Optimises one movable vertex in the candidate space of its role; returns
/// its move relative to the local edge length. `offset_below`: see
/// update_on_estimated_surface (the focus band's top; infinity without focus).
template <class Evaluator>
double update_vertex(Problem& p, std::int32_t v, Evaluator& eval, UpdateScratch& u, double offset_below) {
    switch (p.roles.role[v]) {
        case VertexRole::Surface:
            if (p.options.surface) return update_on_given_surface(p, v, eval, u);
            if (p.flat.flat(v) && !(p.options.boundary_offset && p.topology.dimension == 3))
                return update_in_plane(p, v, eval, u);
            return update_on_estimated_surface(p, v, eval, u, offset_below);
        case VertexRole::Feature: return update_on_curve(p, v, eval, u, true);
        case VertexRole::Curve: return update_on_curve(p, v, eval, u, false);
        default: return update_interior(p, v, eval, u);
    }
}

}  // namespace dmo
