#include "optimizer/surface_roles.hpp"

#include <algorithm>
#include <set>
#include <cmath>
#include <array>
#include <numbers>
#include <cstdint>
#include <vector>

#include "dmo/metrics.hpp"
#include "mesh/vec.hpp"
#include "optimizer/model_places.hpp"

namespace dmo {

namespace {

// Edges shared by stored triangles or quads with different references (or entities).
std::vector<std::int32_t> reference_seams(const Mesh& mesh) {
    // (edge, reference) of every stored triangle edge; a seam is an edge seen
    // with two different references. One reference overall: no seams (common).
    struct EdgeRef {
        std::uint64_t edge;  ///< (smaller vertex << 32) | larger
        std::int64_t ref;
    };
    const auto reference = [](const ElementBlock& block, std::size_t e) {
        return (block.ref.empty() ? 0 : static_cast<std::int64_t>(block.ref[e]) << 32) + (block.entity.empty() ? 0 : block.entity[e]);
    };
    const auto tagged = [](const ElementBlock& block) {
        return topological_dimension(block.type) == 2 && !(block.ref.empty() && block.entity.empty());
    };
    // First only whether two references occur (no list for the common case).
    bool mixed = false, any = false;
    std::int64_t first = 0;
    std::size_t edges = 0;
    for (const ElementBlock& block : mesh.blocks) {
        if (!tagged(block)) continue;
        edges += block.nodes.size();
        for (std::size_t e = 0; e < block.size() && !mixed; ++e) {
            const std::int64_t ref = reference(block, e);
            if (!any) first = ref, any = true;
            mixed = ref != first;
        }
    }
    std::vector<std::int32_t> out;
    if (!mixed) return out;
    std::vector<EdgeRef> all;
    all.reserve(edges);
    for (const ElementBlock& block : mesh.blocks) {
        if (!tagged(block)) continue;
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        for (std::size_t e = 0; e < block.size(); ++e) {
            const std::int64_t ref = reference(block, e);
            for (std::size_t j = 0; j < k; ++j) {
                std::int32_t a = block.nodes[k * e + j], b = block.nodes[k * e + (j + 1) % k];
                if (a > b) std::swap(a, b);
                all.push_back({(static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b), ref});
            }
        }
    }
    std::sort(all.begin(), all.end(), [](const EdgeRef& x, const EdgeRef& y) { return x.edge < y.edge || (x.edge == y.edge && x.ref < y.ref); });
    for (std::size_t i = 0; i < all.size();) {
        std::size_t j = i + 1;
        while (j < all.size() && all[j].edge == all[i].edge) ++j;
        if (all[j - 1].ref != all[i].ref)  // sorted by reference within the edge: first != last means two differ
            out.insert(out.end(), {static_cast<std::int32_t>(all[i].edge >> 32), static_cast<std::int32_t>(all[i].edge & 0xffffffffu)});
        i = j;
    }
    return out;
}

// Angle in degrees between the (consistently oriented) normals of the two faces
// of feature edge (a, b); edges without exactly two faces get 180. Edges next to
// a sliver face (mean ratio < 0.3: its normal says little about the surface)
// are marked.
struct Dihedral {
    double angle = 180.0;
    bool sliver = false;
};
Dihedral dihedral_angle(const SurfaceModel& model, std::int32_t a, std::int32_t b) {
    const auto fs = model.edge_faces(a, b);
    if (fs.size() != 2) return {};
    const std::vector<std::int32_t>& t = model.triangles();
    const auto& p = model.points();
    Vec3 n[2];
    bool sliver = false;
    for (int i = 0; i < 2; ++i) {
        n[i] = model.face_normal(fs[i]);
        const std::int32_t* f = &t[3 * static_cast<std::size_t>(fs[i])];
        sliver = sliver || triangle_quality(Metric::MeanRatio, p[f[0]], p[f[1]], p[f[2]], n[i]) < 0.3;
        if (model.face_reoriented(fs[i])) n[i] = -1.0 * n[i];
    }
    return {std::acos(std::clamp(dot(n[0], n[1]), -1.0, 1.0)) * 180.0 / std::numbers::pi, sliver};
}

// Feature edges of connected feature groups that are significant; plus every
// user edge. See the rules below.
struct SignificantFeatures {
    std::vector<std::int32_t> edges;    ///< kept feature edges (pairs)
    std::vector<std::int32_t> corners;  ///< vertices of a CAD-like model that stay corners whatever their creases
};
SignificantFeatures significant_features(const SurfaceModel& model, const std::vector<std::int32_t>& user_edges,
                                         int min_edges, double strong_angle, double corner_angle) {
    const std::vector<std::int32_t>& edges = model.feature_edges();
    // Union-find over the feature vertices (arrays over all vertices: no maps).
    std::vector<std::int32_t> parent(model.vertex_count(), -1);
    auto find = [&](std::int32_t x) {
        while (parent[static_cast<std::size_t>(x)] != x)
            x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        return x;
    };
    for (std::int32_t v : edges) parent[static_cast<std::size_t>(v)] = v;
    for (std::size_t i = 0; i + 1 < edges.size(); i += 2) parent[static_cast<std::size_t>(find(edges[i]))] = find(edges[i + 1]);
    struct Group {
        int edges = 0, measured = 0;        ///< all edges; edges between well-shaped faces
        double angle_sum = 0;               ///< over the measured edges
        double lo = 360, hi = -1;           ///< angle range over all edges (next to slivers too)
        std::vector<double> steps;          ///< |angle change| at vertices joining two of its edges
        double mean() const { return measured > 0 ? angle_sum / measured : 0.0; }
        /// Median change of the dihedral angle from edge to edge along the line.
        double wander() {
            if (steps.empty()) return 180.0;
            std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
            return steps[steps.size() / 2];
        }
    };
    std::vector<Group> groups;
    std::vector<std::int32_t> group_of(model.vertex_count(), -1);  // per root vertex
    auto group = [&](std::int32_t v) -> Group& {
        std::int32_t& g = group_of[static_cast<std::size_t>(find(v))];
        if (g < 0) g = static_cast<std::int32_t>(groups.size()), groups.emplace_back();
        return groups[static_cast<std::size_t>(g)];
    };
    // Per feature vertex: how many feature edges, and the angles of the first two.
    std::vector<std::uint8_t> incident(model.vertex_count(), 0);
    std::vector<std::array<double, 2>> incident_angle(model.vertex_count());
    std::vector<std::array<std::int32_t, 2>> incident_end(model.vertex_count());
    for (std::size_t i = 0; i + 1 < edges.size(); i += 2) {
        Group& g = group(edges[i]);
        ++g.edges;
        const Dihedral d = dihedral_angle(model, edges[i], edges[i + 1]);
        if (!d.sliver) ++g.measured, g.angle_sum += d.angle;
        g.lo = std::min(g.lo, d.angle), g.hi = std::max(g.hi, d.angle);
        for (const std::int32_t end : {edges[i], edges[i + 1]}) {
            std::uint8_t& count = incident[static_cast<std::size_t>(end)];
            if (count < 2) {
                incident_angle[static_cast<std::size_t>(end)][count] = d.angle;
                incident_end[static_cast<std::size_t>(end)][count] = end == edges[i] ? edges[i + 1] : edges[i];
            }
            count = static_cast<std::uint8_t>(std::min(count + 1, 3));
        }
    }
    for (std::size_t v = 0; v < incident.size(); ++v)
        if (incident[v] == 2)
            group(static_cast<std::int32_t>(v)).steps.push_back(std::abs(incident_angle[v][0] - incident_angle[v][1]));
    // Is this a CAD-like model? It is if it has user edges or a long feature
    // line along which the dihedral angle changes smoothly (median change under
    // 2 degrees from edge to edge; the creases of a coarse organic model wander
    // by 7-12 degrees) or stays sharp.
    const auto sharp = [&](const Group& g) { return g.measured > 0 && g.mean() >= strong_angle; };
    bool cad = !user_edges.empty();
    for (Group& g : groups) cad = cad || (g.edges >= min_edges && (g.wander() < 2.0 || sharp(g)));
    // A group is a feature when it is sharp (on average between well-shaped
    // faces), or machined (4 or more edges with the same angle, which
    // tessellation noise does not produce), or, on a CAD-like model, long or
    // lined only by slivers (CAD tessellations put slivers along creases, where
    // the angle cannot be judged).
    // (At least 4 edges: the three edges around a sliver at a valence-3 vertex
    // can share an angle by chance.)
    const auto machined = [](const Group& g) { return g.edges >= 4 && g.hi - g.lo < 1.0; };
    std::vector<std::int32_t> kept;
    for (std::size_t i = 0; i + 1 < edges.size(); i += 2) {
        const Group& g = group(edges[i]);
        if (sharp(g) || machined(g) || (cad && (g.edges >= min_edges || g.measured == 0)))
            kept.insert(kept.end(), {edges[i], edges[i + 1]});
    }
    kept.insert(kept.end(), user_edges.begin(), user_edges.end());
    // A CAD-like model's corners stay, even where their creases are judged noise:
    // where three or more creases meet, or where a crease turns sharply.
    std::vector<std::int32_t> corners;
    if (cad) {
        const double cos_turn = std::cos(corner_angle * std::numbers::pi / 180.0);
        const auto& x = model.points();
        for (std::size_t v = 0; v < incident.size(); ++v) {
            bool corner = incident[v] >= 3;
            if (incident[v] == 2) {
                const Vec3 in = x[v] - x[static_cast<std::size_t>(incident_end[v][0])],
                           out = x[static_cast<std::size_t>(incident_end[v][1])] - x[v];
                corner = dot(in, out) < cos_turn * norm(in) * norm(out);
            }
            if (corner) corners.push_back(static_cast<std::int32_t>(v));
        }
    }
    return {std::move(kept), std::move(corners)};
}

}  // namespace

namespace {

// The detected feature edges (pairs) that are not final features, and their vertices on no final one and not corners.
FreedCreases freed_by(const std::vector<std::int32_t>& detected, const SurfaceModel& model) {
    const std::vector<std::int32_t>& kept = model.feature_edges();
    const std::size_t vertex_count = model.vertex_count();
    std::vector<std::uint8_t> on_kept(vertex_count, 0), counted(vertex_count, 0);
    for (std::int32_t v : kept) on_kept[static_cast<std::size_t>(v)] = 1;
    for (std::size_t v = 0; v < vertex_count; ++v) on_kept[v] |= model.kind(static_cast<std::int32_t>(v)) == SurfaceVertexKind::Corner;
    std::set<std::pair<std::int32_t, std::int32_t>> kept_edges;
    for (std::size_t i = 0; i + 1 < kept.size(); i += 2) kept_edges.insert(std::minmax(kept[i], kept[i + 1]));
    FreedCreases freed;
    for (std::size_t i = 0; i + 1 < detected.size(); i += 2) {
        if (kept_edges.count(std::minmax(detected[i], detected[i + 1]))) continue;
        ++freed.edges;
        for (std::int32_t v : {detected[i], detected[i + 1]})
            if (!on_kept[static_cast<std::size_t>(v)] && !counted[static_cast<std::size_t>(v)])
                counted[static_cast<std::size_t>(v)] = 1, ++freed.vertices;
    }
    return freed;
}

}  // namespace

std::unique_ptr<SurfaceModel> build_surface_model(const Mesh& mesh, const Topology& topology,
                                                  const OptimizeOptions& options, FreedCreases* freed) {
    std::vector<std::int32_t> triangles = model_triangles(topology);  // quads: fitted on their two triangles each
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
    so.threads = options.threads;
    if (!mesh.vertex_places.empty()) {
        // The file says where the model's curves and points are: no crease detection.
        const std::vector<std::int32_t> curves = model_curve_edges(mesh, triangles), points = model_point_vertices(mesh);
        user_edges.insert(user_edges.end(), curves.begin(), curves.end());
        corners.insert(corners.end(), points.begin(), points.end());
        so.feature_angle = 180.0;
        return std::make_unique<SurfaceModel>(mesh.points, std::move(triangles), so, user_edges, corners);
    }
    if (options.min_feature_edges <= 1) return std::make_unique<SurfaceModel>(mesh.points, triangles, so, user_edges, corners);
    // First a look at the creases only, then the model is finished with the significant ones.
    so.features_only = true;
    auto model = std::make_unique<SurfaceModel>(mesh.points, std::move(triangles), so, user_edges, corners);
    so.features_only = false;
    // Dihedral features are taken as found, except small, shallow connected
    // groups, which on scanned or coarse organic meshes are tessellation noise;
    // pinning them would freeze the worst elements. The surface guard keeps the
    // geometry where such a crease is then smoothed over.
    SignificantFeatures significant =
        significant_features(*model, user_edges, options.min_feature_edges, 2.0 * options.feature_angle, so.corner_angle);
    corners.insert(corners.end(), significant.corners.begin(), significant.corners.end());
    const std::vector<std::int32_t> detected = model->feature_edges();
    if (significant.edges.size() == model->feature_edges().size()) {
        model->complete(so, user_edges, corners);
    } else {
        so.feature_angle = 180.0;  // only the kept edges (and boundary/non-manifold ones) are features
        model->complete(so, significant.edges, corners);
    }
    if (freed) *freed = freed_by(detected, *model);
    return model;
}

void orient_like_model(Topology& topology, const SurfaceModel& model) {
    // The model's faces are the elements' triangles, a quad's two in a row.
    std::int32_t face = 0;
    for (std::size_t e = 0; e < topology.element_count(); ++e) {
        const std::size_t first = topology.first_node(e);
        const bool quad = topology.node_count(e) == 4;
        if (model.face_reoriented(face)) {
            if (quad) std::swap(topology.elements[first + 1], topology.elements[first + 3]);
            else std::swap(topology.elements[first + 1], topology.elements[first + 2]);
        }
        face += quad ? 2 : 1;
    }
}

void assign_surface_roles(const Topology& topology, const SurfaceModel& model, bool keep_boundary, VertexRoles& roles) {
    const bool tets = topology.dimension == 3;
    for (std::size_t v = 0; v < roles.role.size(); ++v) {
        VertexRole& r = roles.role[v];
        const bool on_surface = tets ? topology.on_model_surface(v) : !topology.vertex_elements.row(v).empty();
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
