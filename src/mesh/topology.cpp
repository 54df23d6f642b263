#include "mesh/topology.hpp"

#include <algorithm>
#include <array>
#include <omp.h>
#include <cstdint>
#include <utility>

#include "mesh/keep_if_new.hpp"
#include "parallel/vertex_chunks.hpp"

namespace dmo {

Csr vertex_incidence(const std::vector<std::int32_t>& elements, int nodes, std::size_t vertex_count) {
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

namespace {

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
    t.vertex_elements = vertex_incidence(t.elements, t.nodes, vertex_count);
    t.on_boundary.assign(vertex_count, 0);
    t.non_manifold.assign(vertex_count, 0);

    // One pass over each vertex's elements finds its neighbours (sorted) and
    // its facets. Facets are grouped by their vertex set; groups of 1 are
    // boundary, > 2 non-manifold. Each facet is visited once, from its smallest
    // vertex v, and matched within v's small list by a 64-bit key of its other
    // vertices: no mesh-sized temporaries, and the same order as one global
    // sort of the sorted vertex triples.
    const int facet_nodes = type == ElementType::Tetrahedron ? 3 : 2;
    struct Entry {
        std::uint64_t key;  ///< the facet's other vertices (sorted)
        std::uint32_t element;
        std::uint8_t facet;
        bool operator<(const Entry& o) const { return key < o.key; }
    };
    struct Found {
        std::vector<std::int32_t> neighbors;     ///< the chunk's neighbour lists, concatenated
        std::vector<std::int32_t> boundary;      ///< oriented boundary facets
        std::vector<std::int32_t> non_manifold;  ///< vertices of facets shared by more than two elements
        std::size_t non_manifold_facets = 0;
    };
    // Small meshes in one chunk: a parallel region costs more than the work.
    const int chunk_count = vertex_count < 1024 ? 1 : std::max(1, omp_get_max_threads());
    std::vector<Found> found(static_cast<std::size_t>(chunk_count));
    std::vector<std::int32_t> neighbor_count(vertex_count, 0);
    // The chunks' buffers are sized here, on the calling thread, before the
    // parallel pass: fresh memory costs page faults (on virtual machines
    // milliseconds per megabyte), and a list that grows by doubling touches
    // twice its size. The first chunk's list holds room for every list, so it
    // becomes the result without a copy.
    struct Marks {
        std::vector<std::int32_t> seen, slot;
    };
    std::vector<Marks> marks(found.size());
    // A vertex writes all corners of its elements before keeping the new ones.
    std::size_t widest = 0;
    for (std::size_t v = 0; v < vertex_count; ++v) widest = std::max(widest, t.vertex_elements.row(v).size());
    const auto nodes = static_cast<std::size_t>(t.nodes);
    // The lists hold every edge twice (quads: their diagonals too). Euler's
    // formula puts the edges of a mesh of a ball, disc or closed surface near
    // vertices + elements; measured on the shared meshes, the lists hold
    // 2.0-2.4 (tets), 2.0 (triangles) and 3.9 (quads) times vertices +
    // elements. The room asked for is that with some to spare: a bound by
    // nodes - 1 per incidence would be five times too large, and its untouched
    // tail still spreads the set-up's memory over more (2 MiB) pages. Other
    // meshes grow the list.
    const std::size_t all_incidences = t.vertex_elements.items.size();
    const double per_item = type == ElementType::Tetrahedron ? 2.75 : type == ElementType::Quad ? 4.5 : 2.25;
    const auto expected = static_cast<std::size_t>(per_item * static_cast<double>(vertex_count + t.element_count())) + 64;
    for (int c = 0; c < chunk_count; ++c) {
        // The chunks of for_vertex_chunks below; chunk 0 holds room for all.
        const std::size_t begin = chunk_begin(vertex_count, c, chunk_count),
                          end = c == 0 ? vertex_count : chunk_begin(vertex_count, c + 1, chunk_count);
        const auto incidences = static_cast<std::size_t>(t.vertex_elements.offsets[end] - t.vertex_elements.offsets[begin]);
        const std::size_t share = all_incidences ? static_cast<std::size_t>(static_cast<double>(expected) *
                                                                             static_cast<double>(incidences) /
                                                                             static_cast<double>(all_incidences))
                                                 : 0;
        found[static_cast<std::size_t>(c)].neighbors.reserve(std::min((nodes - 1) * incidences, share) + nodes * widest);
        marks[static_cast<std::size_t>(c)].seen.assign(vertex_count, -1);
        marks[static_cast<std::size_t>(c)].slot.assign(vertex_count, 0);
    }
    const int chunks = for_vertex_chunks(vertex_count, chunk_count, [&](std::size_t begin, std::size_t end, int chunk) {
        Found& out = found[static_cast<std::size_t>(chunk)];
        std::array<std::array<std::int32_t, 3>, 4> local{};
        std::vector<Entry> bucket, single;
        std::vector<std::int32_t>& seen = marks[static_cast<std::size_t>(chunk)].seen;  // seen[w] == v: w already listed for v
        std::vector<std::int32_t>& slot = marks[static_cast<std::size_t>(chunk)].slot;  // slot[w]: w's place in v's sorted one-ring
        std::vector<std::uint8_t> uses;                     // per pair of ring places: elements with that facet (up to 3)
        for (std::size_t v = begin; v < end; ++v) {
            const auto vi = static_cast<std::int32_t>(v);
            bucket.clear();
            const std::size_t first = out.neighbors.size();
            out.neighbors.resize(first + t.vertex_elements.row(v).size() * static_cast<std::size_t>(t.nodes));
            std::int32_t* dst = out.neighbors.data() + first;
            std::size_t kept = 0;
            seen[v] = vi;  // v is not its own neighbour
            for (std::int32_t e : t.vertex_elements.row(v)) {
                const std::int32_t* el = &t.elements[static_cast<std::size_t>(e) * t.nodes];
                for (int j = 0; j < t.nodes; ++j) keep_if_new(el[j], vi, seen, dst, kept);
                if (type == ElementType::Tetrahedron) {
                    // Facet f leaves out vertex f; v lists those of its facets where it
                    // is the smallest: all three when it is the element's smallest
                    // vertex, the one leaving out the only smaller vertex, else none.
                    int p = 0, smaller = 0, q = -1;
                    for (int j = 0; j < 4; ++j) {
                        if (el[j] == vi) p = j;
                        else if (el[j] < vi) ++smaller, q = j;
                    }
                    if (smaller >= 2) continue;
                    for (int f = 0; f < 4; ++f) {
                        if (f == p || (smaller == 1 && f != q)) continue;
                        std::int32_t a = -1, b = -1;
                        for (int j = 0; j < 4; ++j)
                            if (j != p && j != f) (a < 0 ? a : b) = el[j];
                        if (a > b) std::swap(a, b);
                        const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
                        bucket.push_back({key, static_cast<std::uint32_t>(e), static_cast<std::uint8_t>(f)});
                    }
                    continue;
                }
                const int count = element_facets(type, el, local);
                for (int f = 0; f < count; ++f) {
                    std::array<std::int32_t, 3> k = local[f];
                    std::sort(k.begin(), k.begin() + facet_nodes);
                    if (k[0] != vi) continue;  // listed from its smallest vertex only
                    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k[1])) << 32) |
                                              (facet_nodes == 3 ? static_cast<std::uint32_t>(k[2]) : 0u);
                    bucket.push_back({key, static_cast<std::uint32_t>(e), static_cast<std::uint8_t>(f)});
                }
            }
            out.neighbors.resize(first + kept);
            std::sort(out.neighbors.begin() + static_cast<std::ptrdiff_t>(first), out.neighbors.end());
            neighbor_count[v] = static_cast<std::int32_t>(out.neighbors.size() - first);
            // Facets counted by the ring places of their other vertices (no sort of
            // the whole list): those used once are boundary, listed in key order as
            // the sort below would; a vertex with a facet used more often takes the sort.
            const std::size_t degree = kept;
            const std::size_t cells = facet_nodes == 3 ? degree * degree : degree;
            if (uses.size() < cells) uses.resize(cells, 0);
            for (std::size_t i = 0; i < degree; ++i) slot[static_cast<std::size_t>(dst[i])] = static_cast<std::int32_t>(i);
            const auto cell = [&](const Entry& x) {
                const auto a = static_cast<std::size_t>(slot[static_cast<std::size_t>(x.key >> 32)]);
                return facet_nodes == 3 ? a * degree + static_cast<std::size_t>(slot[static_cast<std::size_t>(x.key & 0xffffffffu)]) : a;
            };
            bool shared_more = false;
            for (const Entry& x : bucket) {
                std::uint8_t& u = uses[cell(x)];
                u = static_cast<std::uint8_t>(u + (u < 3));
                shared_more = shared_more || u > 2;
            }
            if (!shared_more) {
                single.clear();
                for (const Entry& x : bucket)
                    if (uses[cell(x)] == 1) single.push_back(x);
                for (const Entry& x : bucket) uses[cell(x)] = 0;
                std::sort(single.begin(), single.end());
                for (const Entry& x : single) {
                    element_facets(type, &t.elements[static_cast<std::size_t>(x.element) * t.nodes], local);
                    const auto& oriented = local[x.facet];
                    out.boundary.insert(out.boundary.end(), oriented.begin(), oriented.begin() + facet_nodes);
                }
                continue;
            }
            for (const Entry& x : bucket) uses[cell(x)] = 0;
            std::sort(bucket.begin(), bucket.end());
            for (std::size_t i = 0; i < bucket.size();) {
                std::size_t j = i + 1;
                while (j < bucket.size() && bucket[j].key == bucket[i].key) ++j;
                element_facets(type, &t.elements[static_cast<std::size_t>(bucket[i].element) * t.nodes], local);
                const auto& oriented = local[bucket[i].facet];
                if (j - i == 1) {
                    out.boundary.insert(out.boundary.end(), oriented.begin(), oriented.begin() + facet_nodes);
                } else if (j - i > 2) {
                    ++out.non_manifold_facets;
                    out.non_manifold.insert(out.non_manifold.end(), oriented.begin(), oriented.begin() + facet_nodes);
                }
                i = j;
            }
        }
    });
    t.vertex_neighbors.offsets.assign(vertex_count + 1, 0);
    for (std::size_t v = 0; v < vertex_count; ++v)
        t.vertex_neighbors.offsets[v + 1] = t.vertex_neighbors.offsets[v] + neighbor_count[v];
    t.vertex_neighbors.items = std::move(found[0].neighbors);
    for (int c = 0; c < chunks; ++c) {
        const Found& f = found[static_cast<std::size_t>(c)];
        if (c > 0) t.vertex_neighbors.items.insert(t.vertex_neighbors.items.end(), f.neighbors.begin(), f.neighbors.end());
        t.boundary_facets.insert(t.boundary_facets.end(), f.boundary.begin(), f.boundary.end());
        for (std::int32_t v : f.boundary) t.on_boundary[v] = 1;
        for (std::int32_t v : f.non_manifold) t.non_manifold[v] = 1;
        t.non_manifold_facets += f.non_manifold_facets;
    }
    return t;
}

std::vector<std::int32_t> surface_triangles(const Topology& topology) {
    if (topology.type == ElementType::Tetrahedron) return topology.boundary_facets;
    if (topology.type != ElementType::Quad) return topology.elements;
    std::vector<std::int32_t> triangles;
    triangles.reserve(6 * topology.element_count());
    for (std::size_t e = 0; e < topology.element_count(); ++e) {
        const std::int32_t* q = &topology.elements[4 * e];
        triangles.insert(triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    }
    return triangles;
}

}  // namespace dmo
