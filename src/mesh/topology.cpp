#include "mesh/topology.hpp"

#include <algorithm>
#include <array>

namespace dmo {
namespace {

Csr invert(const std::vector<std::int32_t>& elements, int nodes, std::size_t vertex_count) {
    Csr csr;
    csr.offsets.assign(vertex_count + 1, 0);
    for (std::int32_t v : elements) ++csr.offsets[v + 1];
    for (std::size_t i = 0; i < vertex_count; ++i) csr.offsets[i + 1] += csr.offsets[i];
    csr.items.resize(elements.size());
    std::vector<std::int32_t> fill(csr.offsets.begin(), csr.offsets.end() - 1);
    for (std::size_t i = 0; i < elements.size(); ++i)
        csr.items[fill[elements[i]]++] = static_cast<std::int32_t>(i / static_cast<std::size_t>(nodes));
    return csr;
}

Csr neighbors(const Topology& t, std::size_t vertex_count) {
    Csr csr;
    csr.offsets.assign(vertex_count + 1, 0);
    csr.items.reserve(t.elements.size() * 2);
    std::vector<std::int32_t> seen(vertex_count, -1);  // seen[w] == v: w already listed for v
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const auto vi = static_cast<std::int32_t>(v);
        const std::size_t begin = csr.items.size();
        for (std::int32_t e : t.vertex_elements.row(v))
            for (int j = 0; j < t.nodes; ++j) {
                const std::int32_t w = t.elements[static_cast<std::size_t>(e) * t.nodes + j];
                if (w != vi && seen[w] != vi) {
                    seen[w] = vi;
                    csr.items.push_back(w);
                }
            }
        std::sort(csr.items.begin() + static_cast<std::ptrdiff_t>(begin), csr.items.end());
        csr.offsets[v + 1] = static_cast<std::int32_t>(csr.items.size());
    }
    return csr;
}

// Facets of one element, each oriented so that it faces outward for a
// positively oriented element.
int element_facets(ElementType type, const std::int32_t* e, std::array<std::array<std::int32_t, 3>, 4>& out) {
    switch (type) {
        case ElementType::Tetrahedron:
            out[0] = {e[1], e[2], e[3]};
            out[1] = {e[0], e[3], e[2]};
            out[2] = {e[0], e[1], e[3]};
            out[3] = {e[0], e[2], e[1]};
            return 4;
        case ElementType::Triangle:
            out[0] = {e[0], e[1], -1};
            out[1] = {e[1], e[2], -1};
            out[2] = {e[2], e[0], -1};
            return 3;
        case ElementType::Quad:
            for (int i = 0; i < 4; ++i) out[i] = {e[i], e[(i + 1) % 4], -1};
            return 4;
        default: return 0;
    }
}

struct FacetKey {
    std::array<std::int32_t, 3> sorted;
    std::array<std::int32_t, 3> oriented;
    bool operator<(const FacetKey& o) const { return sorted < o.sorted; }
};

}  // namespace

Topology build_topology(ElementType type, std::vector<std::int32_t> elements, std::size_t vertex_count) {
    Topology t;
    t.type = type;
    t.nodes = nodes_per_element(type);
    t.elements = std::move(elements);
    t.vertex_elements = invert(t.elements, t.nodes, vertex_count);
    t.vertex_neighbors = neighbors(t, vertex_count);
    t.on_boundary.assign(vertex_count, 0);
    t.non_manifold.assign(vertex_count, 0);

    // Sort all facets by their vertex set; runs of length 1 are boundary, > 2 non-manifold.
    const int facet_nodes = type == ElementType::Tetrahedron ? 3 : 2;
    std::vector<FacetKey> facets;
    facets.reserve(t.element_count() * 4);
    std::array<std::array<std::int32_t, 3>, 4> local{};
    for (std::size_t e = 0; e < t.element_count(); ++e) {
        const int count = element_facets(type, &t.elements[e * t.nodes], local);
        for (int f = 0; f < count; ++f) {
            FacetKey key{local[f], local[f]};
            std::sort(key.sorted.begin(), key.sorted.begin() + facet_nodes);
            facets.push_back(key);
        }
    }
    // Counting sort by the smallest vertex, then small sorts per bucket: the
    // same order as one global sort, in near-linear time.
    {
        std::vector<std::size_t> start(vertex_count + 1, 0);
        for (const FacetKey& f : facets) ++start[static_cast<std::size_t>(f.sorted[0]) + 1];
        for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
        std::vector<FacetKey> bucketed(facets.size());
        std::vector<std::size_t> fill(start.begin(), start.end() - 1);
        for (const FacetKey& f : facets) bucketed[fill[static_cast<std::size_t>(f.sorted[0])]++] = f;
        for (std::size_t v = 0; v < vertex_count; ++v)
            std::sort(bucketed.begin() + static_cast<std::ptrdiff_t>(start[v]), bucketed.begin() + static_cast<std::ptrdiff_t>(start[v + 1]));
        facets = std::move(bucketed);
    }
    for (std::size_t i = 0; i < facets.size();) {
        std::size_t j = i + 1;
        while (j < facets.size() && facets[j].sorted == facets[i].sorted) ++j;
        const std::size_t run = j - i;
        if (run == 1) {
            for (int k = 0; k < facet_nodes; ++k) {
                t.boundary_facets.push_back(facets[i].oriented[k]);
                t.on_boundary[facets[i].oriented[k]] = 1;
            }
        } else if (run > 2) {
            ++t.non_manifold_facets;
            for (int k = 0; k < facet_nodes; ++k) t.non_manifold[facets[i].sorted[k]] = 1;
        }
        i = j;
    }
    return t;
}

}  // namespace dmo
