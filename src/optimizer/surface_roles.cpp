#include "optimizer/surface_roles.hpp"

#include <map>
#include <set>

namespace dmo {

namespace {

// Edges shared by stored triangles with different references (or entities).
std::vector<std::int32_t> reference_seams(const Mesh& mesh) {
    std::map<std::pair<std::int32_t, std::int32_t>, std::int64_t> first_ref;
    std::set<std::pair<std::int32_t, std::int32_t>> seams;
    for (const ElementBlock& block : mesh.blocks) {
        if (block.type != ElementType::Triangle || (block.ref.empty() && block.entity.empty())) continue;
        for (std::size_t e = 0; e < block.size(); ++e) {
            const std::int64_t ref = (block.ref.empty() ? 0 : static_cast<std::int64_t>(block.ref[e]) << 32) +
                                     (block.entity.empty() ? 0 : block.entity[e]);
            for (int j = 0; j < 3; ++j) {
                std::int32_t a = block.nodes[3 * e + j], b = block.nodes[3 * e + (j + 1) % 3];
                if (a > b) std::swap(a, b);
                const auto [it, fresh] = first_ref.emplace(std::make_pair(a, b), ref);
                if (!fresh && it->second != ref) seams.insert({a, b});
            }
        }
    }
    std::vector<std::int32_t> out;
    for (const auto& [a, b] : seams) out.insert(out.end(), {a, b});
    return out;
}

}  // namespace

std::unique_ptr<SurfaceModel> build_surface_model(const Mesh& mesh, const Topology& topology,
                                                  const OptimizeOptions& options) {
    std::vector<std::int32_t> triangles;
    if (topology.type == ElementType::Tetrahedron) {
        triangles = topology.boundary_facets;
    } else if (topology.type == ElementType::Triangle) {
        triangles = topology.elements;
    } else {  // quads: the model is fitted on their two triangles each
        for (std::size_t e = 0; e < topology.element_count(); ++e) {
            const std::int32_t* q = &topology.elements[4 * e];
            triangles.insert(triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        }
    }
    // Stored edges (Medit Edges/Ridges, Gmsh curves) are feature lines, and so
    // are the edges where stored triangles of different references meet.
    std::vector<std::int32_t> user_edges = mesh.elements_of(ElementType::Line);
    const std::vector<std::int32_t> seams = reference_seams(mesh);
    user_edges.insert(user_edges.end(), seams.begin(), seams.end());
    std::vector<std::int32_t> corners = mesh.corners;
    corners.insert(corners.end(), mesh.required_vertices.begin(), mesh.required_vertices.end());
    SurfaceModelOptions so;
    so.feature_angle = options.feature_angle;
    so.corner_angle = options.feature_angle;
    return std::make_unique<SurfaceModel>(mesh.points, std::move(triangles), so, std::move(user_edges),
                                          std::move(corners));
}

void orient_like_model(Topology& topology, const SurfaceModel& model) {
    if (topology.type != ElementType::Triangle) return;
    for (std::size_t f = 0; f < topology.element_count(); ++f)
        if (model.face_reoriented(static_cast<std::int32_t>(f))) std::swap(topology.elements[3 * f + 1], topology.elements[3 * f + 2]);
}

void assign_surface_roles(const Topology& topology, const SurfaceModel& model, bool keep_boundary, VertexRoles& roles) {
    const bool tets = topology.type == ElementType::Tetrahedron;
    for (std::size_t v = 0; v < roles.role.size(); ++v) {
        VertexRole& r = roles.role[v];
        const bool on_surface = tets ? topology.on_boundary[v] != 0 : !topology.vertex_elements.row(v).empty();
        if (!on_surface) continue;
        // Vertices held for a reason other than lying on the boundary stay held.
        if (r == VertexRole::Fixed && roles.fixed_reason[v] != FixedReason::Boundary) continue;
        if (keep_boundary && topology.on_boundary[v]) continue;
        roles.fixed_reason[v] = FixedReason::Free;
        switch (model.kind(static_cast<std::int32_t>(v))) {
            case SurfaceVertexKind::Smooth: r = VertexRole::Surface; break;
            case SurfaceVertexKind::Feature: r = VertexRole::Feature; break;
            case SurfaceVertexKind::Corner:
                r = VertexRole::Fixed;
                roles.fixed_reason[v] = FixedReason::Corner;
                break;
        }
    }
    recount_roles(roles);
}

void attach_feature_polylines(const Mesh& mesh, const SurfaceModel& model, VertexRoles& roles) {
    std::vector<std::uint8_t> slides(roles.role.size(), 0);
    for (std::size_t v = 0; v < slides.size(); ++v) slides[v] = roles.role[v] == VertexRole::Feature;
    roles.curves = build_boundary_curves(mesh.points, model.feature_edges(), slides);
    for (std::size_t v = 0; v < slides.size(); ++v)
        if (slides[v] && roles.curves.position[v].curve < 0) {
            roles.role[v] = VertexRole::Fixed;
            roles.fixed_reason[v] = FixedReason::Corner;
        }
    recount_roles(roles);
}

}  // namespace dmo
