// Set-up: orientation, topology, vertex roles, the estimated surface and its
// guard, local sizes and the colouring.
#include "optimizer/problem.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>

#include "dmo/error.hpp"
#include "mesh/internal_surfaces.hpp"
#include "mesh/mesh_utils.hpp"
#include "mesh/surface_orientation.hpp"
#include "mesh/vec.hpp"
#include "optimizer/model_places.hpp"
#include "optimizer/surface_roles.hpp"
#include "optimizer/coloring.hpp"

namespace dmo {
namespace {

void check_mesh(const MeshFrame& frame, const OptimizeOptions& o) {
    if (frame.dimension < 2 || frame.kinds == 0)
        throw InputError(std::string("nothing to optimise: the mesh has no 2D or volume elements (only ") +
                         element_type_name(frame.type) + " elements)");
    if (!o.user_metric) require_metric_defined(o.metric, frame);
    if (o.surface && (frame.volume() || frame.planar))
        throw OptionError("a given surface applies to surface meshes only (this mesh is " +
                          std::string(frame.planar ? "planar" : "a volume mesh") + ")");
}

// The estimated surface, its guard and the roles of the vertices on it
// (surface meshes without a given surface, sliding tet boundaries).
void add_estimated_surface(Problem& p, PhaseClock& clock) {
    const OptimizeOptions& options = p.options;
    Mesh& mesh = p.mesh;
    const bool sliding_tets = !p.surface_mesh;
    FreedCreases freed;
    p.model = build_surface_model(mesh, p.topology, options, &freed);
    clock.lap("surface_model");
    if (freed.vertices > 0)
        p.roles.warnings.push_back(std::to_string(freed.vertices) + " crease vertices (on " + std::to_string(freed.edges) +
                                   " short, shallow feature edges) treated as tessellation noise and free to move; "
                                   "--min-feature-edges 1 keeps every crease above the feature angle");
    const double tolerance = sliding_tets ? options.boundary_tolerance : options.surface_tolerance;
    const double diagonal = sliding_tets ? options.boundary_tolerance_diagonal : options.surface_tolerance_diagonal;
    // The guard checks sample points (vertices, edge midpoints, centroids, input vertices); points
    // between them deviate further (up to about 2.7 times where a flat triangle spans a shallow crease), so it checks against
    // part of the bound: the whole surfaces, densely measured, stay within the tolerance.
    double absolute = diagonal * bounding_diagonal(mesh.points);
    if (options.hausdorff > 0) absolute = std::min(absolute, options.hausdorff);
    p.guard = std::make_unique<SurfaceGuard>(mesh.points, p.model->triangles(), p.model->topology(), kGuardBudget * tolerance,
                                             kGuardBudget * absolute, options.threads);
    clock.lap("surface_guard");
    if (p.surface_mesh) orient_like_model(p.topology, *p.model);
    assign_surface_roles(p.topology, *p.model, options.boundary == BoundaryMode::Fixed, p.roles);
    attach_feature_polylines(mesh, *p.model, p.roles);
    p.flat = find_flat_vertices(*p.model, p.roles);
    p.nearest.resize(mesh.points.size());
    std::iota(p.nearest.begin(), p.nearest.end(), 0);
    if (p.model->counts().reoriented_faces > 0)
        p.roles.warnings.push_back(std::to_string(p.model->counts().reoriented_faces) +
                                   " triangles are oriented against their neighbours; measured as reoriented");
    clock.lap("surface_roles");
}

// Movable vertices, their mean and largest distance to the one-ring.
void measure_vertices(Problem& p) {
    const auto& points = p.mesh.points;
    p.movable.assign(points.size(), 0);
    p.local_length.assign(points.size(), 1.0);
    p.input_reach.assign(points.size(), 0.0);
    for (std::size_t v = 0; v < points.size(); ++v) {
        p.movable[v] = p.roles.role[v] != VertexRole::Fixed;
        const auto ring = p.topology.vertex_neighbors.row(v);
        double sum = 0, reach = 0;
        for (std::int32_t w : ring) {
            const double d = norm(points[w] - points[v]);
            sum += d;
            reach = std::max(reach, d);
        }
        if (!ring.empty() && sum > 0) p.local_length[v] = sum / static_cast<double>(ring.size());
        p.input_reach[v] = reach;
    }
}

// The surface guard reads a guarded vertex's two-ring: no vertex there may move at the same time.
std::vector<std::vector<std::int32_t>> colors_of(const Problem& p) {
    std::vector<std::uint8_t> reads_two_ring;
    if (p.guard) {
        reads_two_ring.assign(p.mesh.points.size(), 0);
        for (std::size_t v = 0; v < reads_two_ring.size(); ++v)
            reads_two_ring[v] = p.movable[v] && ((p.roles.role[v] == VertexRole::Surface && !p.options.surface) ||
                                                 p.roles.role[v] == VertexRole::Feature);
    }
    return color_vertices(p.topology.vertex_neighbors, p.movable, reads_two_ring);
}

}  // namespace

std::array<Vec3, 2> plane_axes(const Vec3& n) {
    if (n[0] == 0 && n[1] == 0) return {Vec3{1, 0, 0}, Vec3{0, n[2] > 0 ? 1.0 : -1.0, 0}};
    const Vec3 helper = std::abs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 e1 = normalized(cross(helper, n));
    return {e1, cross(n, e1)};
}

Problem build_problem(Mesh& mesh, const OptimizeOptions& options, const std::vector<std::int32_t>& input_vertex,
                      PhaseClock& clock) {
    Problem p{mesh, options, detect_frame(mesh)};
    check_mesh(p.frame, options);
    std::vector<std::int32_t> regions = element_regions(mesh, p.frame);  // before the elements are taken
    p.topology = build_topology(take_oriented_elements(mesh, p.frame), mesh.points.size());
    add_internal_surfaces(p.topology, mesh, regions);
    const std::optional<std::string> misplaced = places_mismatch(mesh, p.topology, p.frame.planar);
    if (misplaced) mesh.vertex_places.clear();  // the crease detection decides instead
    p.surface_triangles = dmo::surface_triangles(p.topology);
    for (std::int32_t& v : p.surface_triangles) v = input_vertex[static_cast<std::size_t>(v)];
    clock.lap("topology");
    p.roles = assign_roles(mesh, p.topology, p.frame, options);
    if (misplaced)
        p.roles.warnings.push_back("the file's model entities of the vertices are not used: " + *misplaced);
    clock.lap("roles");
    p.surface_mesh = !p.frame.volume() && !p.frame.planar;
    const bool sliding_tets = p.frame.volume() && options.boundary == BoundaryMode::Slide;
    // Material interfaces and embedded surfaces are estimated surfaces too, also with fixed boundaries.
    if ((p.surface_mesh && !options.surface) || sliding_tets || p.topology.internal_count() > 0) add_estimated_surface(p, clock);
    // Folded-over elements are measured against their neighbours' orientation: inverted, to be untangled.
    if (p.surface_mesh) p.element_normal = fold_aware_normals(p.topology.view(), mesh.points);
    p.axes2 = plane_axes(p.frame.normal);
    p.search = {options.grid, options.depth, options.initial_scale, options.max_recenters};
    measure_vertices(p);
    clock.lap("local_lengths");
    p.colors = colors_of(p);
    clock.lap("coloring");
    p.box = result_box(mesh.points);
    return p;
}

}  // namespace dmo
