#include "optimizer/model_places.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace dmo {

std::optional<std::string> places_mismatch(const Mesh& mesh, const Topology& topology, bool planar) {
    if (mesh.vertex_places.empty()) return std::nullopt;
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        if (topology.vertex_elements.row(v).empty()) continue;  // unused vertices are kept as they are
        const ModelPlace& place = mesh.vertex_places[v];
        const std::string where = "vertex " + std::to_string(v + 1) + " ";
        if (place.dim < 0) return where + "has no place on the model";
        if (topology.dimension == 3 && topology.on_model_surface(v) && place.dim == 3)
            return where + "lies on a boundary or interface but the file places it inside volume " + std::to_string(place.tag);
        if (topology.dimension == 2 && !planar && place.dim == 3) return where + "of a surface mesh is placed inside a volume";
        if (topology.dimension == 2 && planar && topology.on_boundary[v] && place.dim >= 2)
            return where + "lies on the boundary but the file places it inside surface " + std::to_string(place.tag);
    }
    return std::nullopt;
}

std::vector<std::int32_t> model_point_vertices(const Mesh& mesh) {
    std::vector<std::int32_t> out;
    for (std::size_t v = 0; v < mesh.vertex_places.size(); ++v)
        if (mesh.vertex_places[v].dim == 0) out.push_back(static_cast<std::int32_t>(v));
    return out;
}

std::vector<std::int32_t> model_curve_edges(const Mesh& mesh, const std::vector<std::int32_t>& triangles) {
    const std::vector<ModelPlace>& place = mesh.vertex_places;
    if (place.empty()) return {};
    const auto curve = [&](std::int32_t tag) -> const ModelCurve* {
        const auto it = std::lower_bound(mesh.model_curves.begin(), mesh.model_curves.end(), tag,
                                         [](const ModelCurve& c, std::int32_t t) { return c.tag < t; });
        return it != mesh.model_curves.end() && it->tag == tag ? &*it : nullptr;
    };
    // Curves meshed by one edge: their two points (a point pair of a curve with vertices of its own is a chord).
    std::set<std::int32_t> curves_with_vertices;
    for (const ModelPlace& p : place)
        if (p.dim == 1) curves_with_vertices.insert(p.tag);
    std::set<std::pair<std::int32_t, std::int32_t>> single_edge_curves;
    for (const ModelCurve& c : mesh.model_curves)
        if (c.points.size() == 2 && !curves_with_vertices.count(c.tag))
            single_edge_curves.insert(std::minmax(c.points[0], c.points[1]));
    const auto bounds = [&](std::int32_t curve_tag, std::int32_t point_tag) {
        const ModelCurve* c = curve(curve_tag);
        return !c || std::find(c->points.begin(), c->points.end(), point_tag) != c->points.end();  // unknown curve: trust the file
    };
    std::vector<std::pair<std::int32_t, std::int32_t>> edges;
    for (std::size_t f = 0; f + 2 < triangles.size(); f += 3)
        for (int i = 0; i < 3; ++i) {
            std::int32_t a = triangles[f + static_cast<std::size_t>(i)], b = triangles[f + static_cast<std::size_t>((i + 1) % 3)];
            if (a == b) continue;
            const ModelPlace &pa = place[static_cast<std::size_t>(a)], &pb = place[static_cast<std::size_t>(b)];
            if (pa.dim < 0 || pb.dim < 0 || pa.dim > 1 || pb.dim > 1) continue;
            bool on_curve = false;
            if (pa.dim == 1 && pb.dim == 1) on_curve = pa.tag == pb.tag;
            else if (pa.dim == 1) on_curve = bounds(pa.tag, pb.tag);
            else if (pb.dim == 1) on_curve = bounds(pb.tag, pa.tag);
            else on_curve = single_edge_curves.count(std::minmax(pa.tag, pb.tag)) > 0;
            if (on_curve) edges.push_back(std::minmax(a, b));
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<std::int32_t> out;
    out.reserve(2 * edges.size());
    for (const auto& [a, b] : edges) out.insert(out.end(), {a, b});
    return out;
}

}  // namespace dmo
