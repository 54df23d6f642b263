#include "mesh/spatial_order.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

#include "mesh/internal_surfaces.hpp"

namespace dmo {
namespace {

// Spreads the low 21 bits of x to every third bit.
std::uint64_t spread3(std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

}  // namespace

std::vector<std::int32_t> spatial_order(const std::vector<Vec3>& points) {
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    if (!points.empty()) lo = hi = points[0];
    for (const Vec3& p : points)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double scale = extent > 0 ? static_cast<double>((1 << 21) - 1) / extent : 0.0;
    std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::uint64_t code = 0;
        for (int k = 0; k < 3; ++k)
            code |= spread3(static_cast<std::uint64_t>((points[i][k] - lo[k]) * scale)) << k;
        keyed[i] = {code, static_cast<std::int32_t>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::int32_t> order(points.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    return order;
}

Mesh renumbered(const Mesh& mesh, const std::vector<std::int32_t>& order, std::vector<std::int32_t>* element_order) {
    if (element_order) element_order->clear();
    std::size_t primary_before = 0;  // optimised elements of the blocks before this one
    std::vector<std::int32_t> rank(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) rank[static_cast<std::size_t>(order[i])] = static_cast<std::int32_t>(i);
    Mesh out;
    out.dimension = mesh.dimension;
    out.points.resize(mesh.points.size());
    for (std::size_t i = 0; i < order.size(); ++i) out.points[i] = mesh.points[static_cast<std::size_t>(order[i])];
    if (!mesh.point_ref.empty()) {
        out.point_ref.resize(mesh.point_ref.size());
        for (std::size_t i = 0; i < order.size(); ++i) out.point_ref[i] = mesh.point_ref[static_cast<std::size_t>(order[i])];
    }
    if (!mesh.vertex_places.empty()) {
        out.vertex_places.resize(mesh.vertex_places.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            out.vertex_places[i] = mesh.vertex_places[static_cast<std::size_t>(order[i])];
    }
    out.model_curves = mesh.model_curves;
    const auto remap = [&](std::vector<std::int32_t> ids) {
        for (std::int32_t& v : ids) v = rank[static_cast<std::size_t>(v)];
        return ids;
    };
    out.corners = remap(mesh.corners);
    out.required_vertices = remap(mesh.required_vertices);
    out.ridges = mesh.ridges;
    // The optimised elements (all kinds of the highest dimension) are sorted.
    const int dimension = topological_dimension(mesh.primary_type());
    out.blocks.reserve(mesh.blocks.size());
    // Material arrays follow their elements (they tell the regions apart); other cell data is not needed.
    std::vector<const DataArray*> materials;
    std::size_t element_total = 0;
    for (const ElementBlock& b : mesh.blocks) element_total += b.size();
    for (const DataArray& a : mesh.cell_data)
        if (names_material(a.name) && a.components == 1 && a.tuples() == element_total) materials.push_back(&a);
    std::vector<std::size_t> old_element;  // per element of out, over all blocks: its index in mesh
    if (!materials.empty()) old_element.reserve(element_total);
    std::size_t old_begin = 0;
    for (const ElementBlock& b : mesh.blocks) {
        ElementBlock nb;
        nb.type = b.type;
        nb.nodes = remap(b.nodes);
        if (topological_dimension(b.type) != dimension || dimension < 2) {
            nb.ref = b.ref, nb.entity = b.entity;
            if (!materials.empty())
                for (std::size_t e = 0; e < b.size(); ++e) old_element.push_back(old_begin + e);
            old_begin += b.size();
            out.blocks.push_back(std::move(nb));
            continue;
        }
        // Elements by their smallest new vertex: incident elements of nearby
        // vertices are then near each other too.
        // A counting sort on that vertex keeps equal keys in input order.
        const std::size_t k = static_cast<std::size_t>(nodes_per_element(b.type)), m = b.size();
        std::vector<std::int32_t> key(m), start(order.size() + 1, 0);
        for (std::size_t e = 0; e < m; ++e) {
            key[e] = *std::min_element(nb.nodes.begin() + static_cast<std::ptrdiff_t>(e * k),
                                       nb.nodes.begin() + static_cast<std::ptrdiff_t>((e + 1) * k));
            ++start[static_cast<std::size_t>(key[e]) + 1];
        }
        for (std::size_t v = 0; v < order.size(); ++v) start[v + 1] += start[v];
        std::vector<std::uint32_t> by_key(m);
        for (std::size_t e = 0; e < m; ++e) by_key[static_cast<std::size_t>(start[static_cast<std::size_t>(key[e])]++)] = static_cast<std::uint32_t>(e);
        ElementBlock sorted;
        sorted.type = b.type;
        sorted.nodes.resize(nb.nodes.size());
        if (!b.ref.empty()) sorted.ref.resize(m);
        if (!b.entity.empty()) sorted.entity.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            const std::size_t e = by_key[i];
            std::copy_n(nb.nodes.begin() + static_cast<std::ptrdiff_t>(e * k), k, sorted.nodes.begin() + static_cast<std::ptrdiff_t>(i * k));
            if (!b.ref.empty()) sorted.ref[i] = b.ref[e];
            if (!b.entity.empty()) sorted.entity[i] = b.entity[e];
        }
        if (element_order)
            for (std::size_t i = 0; i < m; ++i) element_order->push_back(static_cast<std::int32_t>(primary_before + by_key[i]));
        if (!materials.empty())
            for (std::size_t i = 0; i < m; ++i) old_element.push_back(old_begin + by_key[i]);
        primary_before += m;
        old_begin += m;
        out.blocks.push_back(std::move(sorted));
    }
    for (const DataArray* a : materials) {
        DataArray& moved = out.cell_data.emplace_back();
        moved.name = a->name, moved.type = a->type, moved.components = 1;
        const bool integers = is_integer(a->type);
        for (std::size_t e : old_element) {
            if (integers) moved.integers.push_back(a->integers[e]);
            else moved.reals.push_back(a->reals[e]);
        }
    }
    return out;
}

}  // namespace dmo
