#include "mesh/topology.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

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

    // Group facets by their vertex set; groups of 1 are boundary, > 2
    // non-manifold. Each facet is visited once, from its smallest vertex v,
    // through v's elements, and matched within v's small list by a 64-bit key
    // of its other vertices: no mesh-sized temporaries, and the same order as
    // one global sort of the sorted vertex triples.
    const int facet_nodes = type == ElementType::Tetrahedron ? 3 : 2;
    std::array<std::array<std::int32_t, 3>, 4> local{};
    struct Entry {
        std::uint64_t key;  ///< the facet's other vertices (sorted)
        std::uint32_t element;
        std::uint8_t facet;
        bool operator<(const Entry& o) const { return key < o.key; }
    };
    std::vector<Entry> bucket;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const auto vi = static_cast<std::int32_t>(v);
        bucket.clear();
        for (std::int32_t e : t.vertex_elements.row(v)) {
            const int count = element_facets(type, &t.elements[static_cast<std::size_t>(e) * t.nodes], local);
            for (int f = 0; f < count; ++f) {
                std::array<std::int32_t, 3> k = local[f];
                std::sort(k.begin(), k.begin() + facet_nodes);
                if (k[0] != vi) continue;  // listed from its smallest vertex only
                const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k[1])) << 32) |
                                          (facet_nodes == 3 ? static_cast<std::uint32_t>(k[2]) : 0u);
                bucket.push_back({key, static_cast<std::uint32_t>(e), static_cast<std::uint8_t>(f)});
            }
        }
        std::sort(bucket.begin(), bucket.end());
        for (std::size_t i = 0; i < bucket.size();) {
            std::size_t j = i + 1;
            while (j < bucket.size() && bucket[j].key == bucket[i].key) ++j;
            element_facets(type, &t.elements[static_cast<std::size_t>(bucket[i].element) * t.nodes], local);
            const auto& oriented = local[bucket[i].facet];
            if (j - i == 1) {
                for (int k = 0; k < facet_nodes; ++k) {
                    t.boundary_facets.push_back(oriented[k]);
                    t.on_boundary[oriented[k]] = 1;
                }
            } else if (j - i > 2) {
                ++t.non_manifold_facets;
                for (int k = 0; k < facet_nodes; ++k) t.non_manifold[oriented[k]] = 1;
            }
            i = j;
        }
    }
    return t;
}

}  // namespace dmo
