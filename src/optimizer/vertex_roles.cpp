#include "optimizer/vertex_roles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <span>
#include <vector>

#include "mesh/vec.hpp"

namespace dmo {
namespace {

// Vertices of lower-dimensional elements are constraints. On planar meshes a
// boundary edge stored as a Line element only names the boundary (it slides
// with it), but a Line elsewhere, a Point, or the meeting point of two Lines
// with different references (two geometric curves) must stay. On volume
// meshes, stored triangles and quads that are boundary or internal facets
// (internal_surfaces.hpp) and edges on those surfaces name the model's surfaces
// and their feature lines (the surface model slides them); anything else
// inside the volume stays. On surface meshes, Lines are feature lines of the
// surface model.
void mark_constraints(const Mesh& mesh, const Topology& topology, bool planar, std::vector<std::uint8_t>& fixed) {
    const int primary_dim = topology.dimension;
    if (primary_dim == 2 && !planar) {
        for (const ElementBlock& block : mesh.blocks)
            if (block.type == ElementType::Point)
                for (std::int32_t v : block.nodes) fixed[v] = 1;
        return;
    }
    if (primary_dim == 3) {
        // The boundary facets as sorted tuples, only when stored triangles or quads are to be looked up.
        std::vector<std::array<std::int32_t, 4>> faces;
        const auto sorted_face = [](std::span<const std::int32_t> nodes) {
            std::array<std::int32_t, 4> f{-1, -1, -1, -1};
            std::copy(nodes.begin(), nodes.end(), f.begin());
            std::sort(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(nodes.size()));
            return f;
        };
        const bool stored_faces = std::any_of(mesh.blocks.begin(), mesh.blocks.end(), [](const ElementBlock& b) {
            return topological_dimension(b.type) == 2 && b.size() > 0;
        });
        if (stored_faces) {
            faces.reserve(topology.facet_count() + topology.internal_count());
            for (std::size_t i = 0; i < topology.facet_count(); ++i) faces.push_back(sorted_face(topology.facet(i)));
            for (std::size_t i = 0; i < topology.internal_count(); ++i) faces.push_back(sorted_face(topology.internal_facet(i)));
            std::sort(faces.begin(), faces.end());
        }
        for (const ElementBlock& block : mesh.blocks) {
            if (topological_dimension(block.type) == 3) continue;
            const int k = nodes_per_element(block.type);
            for (std::size_t e = 0; e < block.size(); ++e) {
                const std::int32_t* nodes = &block.nodes[e * k];
                bool on_boundary = block.type != ElementType::Point;
                if (topological_dimension(block.type) == 2) {
                    const auto f = sorted_face({nodes, static_cast<std::size_t>(k)});
                    on_boundary = std::binary_search(faces.begin(), faces.end(), f);
                } else if (block.type == ElementType::Line) {
                    on_boundary = topology.on_model_surface(nodes[0]) && topology.on_model_surface(nodes[1]);
                }
                if (!on_boundary)
                    for (int j = 0; j < k; ++j) fixed[nodes[j]] = 1;
            }
        }
        return;
    }
    std::map<std::pair<std::int32_t, std::int32_t>, bool> boundary_edges;
    if (primary_dim == 2)
        for (std::size_t i = 0; i < topology.facet_count(); ++i) {
            const auto a = topology.facet(i)[0], b = topology.facet(i)[1];
            boundary_edges[{std::min(a, b), std::max(a, b)}] = true;
        }
    std::vector<std::int32_t> line_ref(mesh.points.size(), -1);
    for (const ElementBlock& block : mesh.blocks) {
        if (topological_dimension(block.type) >= primary_dim) continue;
        const int k = nodes_per_element(block.type);
        for (std::size_t e = 0; e < block.size(); ++e) {
            const std::int32_t* nodes = &block.nodes[e * k];
            const bool boundary_line = block.type == ElementType::Line &&
                                       boundary_edges.count({std::min(nodes[0], nodes[1]), std::max(nodes[0], nodes[1])});
            if (!boundary_line) {
                for (int j = 0; j < k; ++j) fixed[nodes[j]] = 1;
                continue;
            }
            const std::int32_t ref = block.ref.empty() ? 0 : block.ref[e];
            for (int j = 0; j < 2; ++j) {
                if (line_ref[nodes[j]] >= 0 && line_ref[nodes[j]] != ref) fixed[nodes[j]] = 1;
                line_ref[nodes[j]] = ref;
            }
        }
    }
}

// Boundary neighbours of each vertex on a 2D mesh (from the boundary edges).
std::vector<std::vector<std::int32_t>> boundary_neighbors(const Topology& topology, std::size_t n) {
    std::vector<std::vector<std::int32_t>> adj(n);
    if (n == 0 || topology.dimension != 2) return adj;
    for (std::size_t i = 0; i < topology.facet_count(); ++i) {
        const auto edge = topology.facet(i);
        adj[edge[0]].push_back(edge[1]);
        adj[edge[1]].push_back(edge[0]);
    }
    return adj;
}

double turn_angle_degrees(const Vec3& a, const Vec3& v, const Vec3& b) {
    const Vec3 d1 = v - a, d2 = b - v;
    const double c = dot(d1, d2) / std::sqrt(norm2(d1) * norm2(d2));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

VertexRoles assign_roles(const Mesh& mesh, const Topology& topology, const MeshFrame& frame,
                         const OptimizeOptions& options) {
    const std::size_t n = mesh.points.size();
    VertexRoles roles;
    roles.role.assign(n, VertexRole::Interior);
    roles.fixed_reason.assign(n, FixedReason::Free);
    std::vector<std::uint8_t> user_fixed(n, 0), constraint(n, 0), used(n, 0);
    for (std::int32_t v : mesh.corners) user_fixed[v] = 1;
    for (std::int32_t v : mesh.required_vertices) user_fixed[v] = 1;
    mark_constraints(mesh, topology, frame.planar, constraint);
    for (std::int32_t v : topology.elements) used[v] = 1;
    // The model the file names: its points stay; a vertex inside the volume on a
    // model curve or surface whose faces the mesh does not show stays too.
    std::size_t embedded = 0;
    for (std::size_t v = 0; v < mesh.vertex_places.size(); ++v) {
        const int dim = mesh.vertex_places[v].dim;
        if (dim == 0) user_fixed[v] = 1;
        if (topology.dimension == 3 && used[v] && dim >= 0 && dim < 3 && !topology.on_model_surface(v) && !constraint[v])
            constraint[v] = 1, ++embedded;
    }

    const bool planar_2d = topology.dimension == 2 && frame.planar;
    std::vector<std::uint8_t> slides(n, 0);
    const auto adj = boundary_neighbors(topology, planar_2d ? n : 0);
    std::size_t bow_ties = 0;
    for (std::size_t v = 0; v < n; ++v) {
        VertexRole& r = roles.role[v];
        FixedReason& why = roles.fixed_reason[v];
        if (!used[v]) {
            r = VertexRole::Fixed;  // isolated vertex: kept as it is
            why = FixedReason::Isolated;
            continue;
        }
        if (user_fixed[v] || constraint[v]) {
            r = VertexRole::Fixed;
            why = FixedReason::User;
            continue;
        }
        const bool bow_tie = planar_2d && topology.on_boundary[v] && adj[v].size() != 2;
        if (topology.non_manifold[v] || bow_tie) {
            r = VertexRole::Fixed;
            why = FixedReason::NonManifold;
            bow_ties += bow_tie;
            continue;
        }
        if (!topology.on_boundary[v]) {
            if (topology.dimension == 2 && !frame.planar) r = VertexRole::Surface;
            continue;
        }
        r = VertexRole::Fixed;
        why = FixedReason::Boundary;
        if (planar_2d && options.boundary == BoundaryMode::Slide) {
            if (turn_angle_degrees(mesh.points[adj[v][0]], mesh.points[v], mesh.points[adj[v][1]]) <= options.feature_angle)
                slides[v] = 1;
            else
                why = FixedReason::Corner;
        }
    }
    if (planar_2d) {
        std::vector<std::int32_t> edges(topology.boundary_facets.begin(), topology.boundary_facets.end());
        roles.curves = build_boundary_curves(mesh.points, edges, slides);
        for (std::size_t v = 0; v < n; ++v)
            if (slides[v] && roles.curves.position[v].curve >= 0) {
                roles.role[v] = VertexRole::Curve;
                roles.fixed_reason[v] = FixedReason::Free;
            }
    }
    recount_roles(roles);
    if (topology.non_manifold_facets > 0)
        roles.warnings.push_back(std::to_string(topology.non_manifold_facets) +
                                 " non-manifold facets (shared by more than two elements): their vertices are held fixed");
    if (embedded > 0)
        roles.warnings.push_back(std::to_string(embedded) + " vertices inside the volume lie on model curves or surfaces "
                                 "whose faces the mesh does not store: held fixed");
    if (bow_ties > 0)
        roles.warnings.push_back(std::to_string(bow_ties) + " non-manifold boundary vertices held fixed");
    return roles;
}

void recount_roles(VertexRoles& roles) {
    VertexCounts c;
    for (std::size_t v = 0; v < roles.role.size(); ++v) {
        switch (roles.role[v]) {
            case VertexRole::Interior: ++c.interior; break;
            case VertexRole::Curve: ++c.boundary_sliding; break;
            case VertexRole::Surface: ++c.surface; break;
            case VertexRole::Feature: ++c.feature; break;
            case VertexRole::Fixed:
                switch (roles.fixed_reason[v]) {
                    case FixedReason::Corner: ++c.corners; break;
                    case FixedReason::NonManifold: ++c.non_manifold; break;
                    case FixedReason::User: ++c.user_fixed; break;
                    default: ++c.fixed; break;
                }
                break;
        }
    }
    roles.counts = c;
}

}  // namespace dmo
