#include "mesh/topology.hpp"

#include <algorithm>
#include <array>
#include <omp.h>
#include <cstdint>
#include <utility>

#include "mesh/element_shapes.hpp"
#include "mesh/keep_if_new.hpp"
#include "parallel/vertex_chunks.hpp"

namespace dmo {

Csr vertex_incidence(const ElementSpan& elements, std::size_t vertex_count) {
    Csr csr;
    csr.offsets.assign(vertex_count + 1, 0);
    for (std::int32_t v : elements.nodes) ++csr.offsets[v + 1];
    for (std::size_t i = 0; i < vertex_count; ++i) csr.offsets[i + 1] += csr.offsets[i];
    csr.items.resize(elements.nodes.size());
    std::vector<std::int32_t> fill(csr.offsets.begin(), csr.offsets.end() - 1);
    for (std::size_t e = 0, count = elements.count(); e < count; ++e)
        for (std::int32_t v : elements[e]) csr.items[fill[v]++] = static_cast<std::int32_t>(e);
    return csr;
}

Csr vertex_incidence(const std::vector<std::int32_t>& elements, int nodes, std::size_t vertex_count) {
    return vertex_incidence(ElementSpan{elements, {}, nodes}, vertex_count);
}

namespace {

// A facet's nodes, oriented outward for a positively oriented element.
struct ElementFacet {
    int size = 0;
    std::array<std::int32_t, 4> nodes{};
};
using ElementFacets = std::array<ElementFacet, 6>;

int element_facets(ElementType type, const std::int32_t* e, ElementFacets& out) {
    const auto list = shape::facets(type);
    for (std::size_t f = 0; f < list.size(); ++f) {
        out[f].size = list[f].size;
        for (int j = 0; j < list[f].size; ++j) out[f].nodes[static_cast<std::size_t>(j)] = e[list[f].nodes[static_cast<std::size_t>(j)]];
    }
    return static_cast<int>(list.size());
}

}  // namespace

namespace {

// One pass over each vertex's elements finds its neighbours (sorted) and its
// facets. Facets are grouped by their vertex set; groups of 1 are boundary,
// > 2 non-manifold. Each facet is visited once, from its smallest vertex v,
// and matched within v's small list by a 64-bit key of its next two vertices
// (and a quad's fourth): no mesh-sized temporaries, and the same order as one
// global sort of the sorted vertex tuples.
struct FacetEntry {
    std::uint64_t key;          ///< the facet's next two vertices (sorted; an edge's other vertex and 0)
    std::int32_t fourth = -1;   ///< a quad facet's largest vertex; -1 for edges and triangles
    std::uint32_t element;
    std::uint8_t facet;
    bool operator<(const FacetEntry& o) const { return key != o.key ? key < o.key : fourth < o.fourth; }
    bool same_facet(const FacetEntry& o) const { return key == o.key && fourth == o.fourth; }
};

// What one chunk of vertices finds.
struct ChunkResult {
    std::vector<std::int32_t> neighbors;     ///< the chunk's neighbour lists, concatenated
    std::vector<std::int32_t> boundary;      ///< oriented boundary facets, concatenated
    std::vector<std::uint8_t> boundary_sizes;  ///< their node counts
    std::vector<std::int32_t> non_manifold;  ///< vertices of facets shared by more than two elements
    std::size_t non_manifold_facets = 0;
    std::vector<std::int32_t> seen, slot;    ///< per vertex: listed for which v; its place in v's sorted one-ring
};

std::uint64_t pair_key(std::int32_t a, std::int32_t b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// The chunks' buffers are sized on the calling thread, before the parallel
// pass: fresh memory costs page faults (on virtual machines milliseconds per
// megabyte), and a list that grows by doubling touches twice its size. The
// first chunk's list holds room for every list, so it becomes the result
// without a copy.
std::vector<ChunkResult> reserve_chunks(const Topology& t, std::size_t vertex_count, int chunk_count) {
    std::vector<ChunkResult> found(static_cast<std::size_t>(chunk_count));
    // A vertex writes all corners of its elements before keeping the new ones.
    std::size_t widest = 0;
    for (std::size_t v = 0; v < vertex_count; ++v) widest = std::max(widest, t.vertex_elements.row(v).size());
    const auto nodes = static_cast<std::size_t>(t.mixed() ? 8 : t.nodes);
    // The lists hold every edge twice (quads: their diagonals too). Euler's
    // formula puts the edges of a mesh of a ball, disc or closed surface near
    // vertices + elements; measured on the shared meshes, the lists hold
    // 2.0-2.4 (tets), 2.0 (triangles) and 3.9 (quads) times vertices +
    // elements. The room asked for is that with some to spare: a bound by
    // nodes - 1 per incidence would be five times too large, and its untouched
    // tail still spreads the set-up's memory over more (2 MiB) pages. Other
    // meshes grow the list.
    const std::size_t all_incidences = t.vertex_elements.items.size();
    // Hexahedra list 26 neighbours per interior vertex, prisms and pyramids about 20.
    const double per_item = t.has(ElementType::Hexahedron)                                      ? 13.0
                            : t.has(ElementType::Prism) || t.has(ElementType::Pyramid)          ? 7.0
                            : t.has(ElementType::Tetrahedron)                                   ? 2.75
                            : t.has(ElementType::Quad)                                          ? 4.5
                                                                                                : 2.25;
    const auto expected = static_cast<std::size_t>(per_item * static_cast<double>(vertex_count + t.element_count())) + 64;
    for (int c = 0; c < chunk_count; ++c) {
        // The chunks of for_vertex_chunks; chunk 0 holds room for all.
        const std::size_t begin = chunk_begin(vertex_count, c, chunk_count),
                          end = c == 0 ? vertex_count : chunk_begin(vertex_count, c + 1, chunk_count);
        const auto incidences = static_cast<std::size_t>(t.vertex_elements.offsets[end] - t.vertex_elements.offsets[begin]);
        const std::size_t share = all_incidences ? static_cast<std::size_t>(static_cast<double>(expected) *
                                                                             static_cast<double>(incidences) /
                                                                             static_cast<double>(all_incidences))
                                                 : 0;
        ChunkResult& r = found[static_cast<std::size_t>(c)];
        r.neighbors.reserve(std::min((nodes - 1) * incidences, share) + nodes * widest);
        r.seen.assign(vertex_count, -1);
        r.slot.assign(vertex_count, 0);
    }
    return found;
}

// Scans the vertices of one chunk.
class VertexScan {
public:
    VertexScan(const Topology& t, ChunkResult& out)
        : t_(t), out_(out), tets_(t.only(ElementType::Tetrahedron)), facet_nodes_(t.dimension == 3 ? 3 : 2),
          counted_(t.dimension == 2 || tets_) {}

    /// Appends v's sorted one-ring to out.neighbors (returns its size) and
    /// its boundary and non-manifold facets to out.
    std::size_t scan(std::size_t v) {
        const auto vi = static_cast<std::int32_t>(v);
        bucket_.clear();
        const std::size_t first = out_.neighbors.size();
        const std::size_t widest = static_cast<std::size_t>(t_.mixed() ? 8 : t_.nodes);
        out_.neighbors.resize(first + t_.vertex_elements.row(v).size() * widest);
        std::int32_t* dst = out_.neighbors.data() + first;
        std::size_t kept = 0;
        out_.seen[v] = vi;  // v is not its own neighbour
        for (std::int32_t e : t_.vertex_elements.row(v)) {
            const auto ei = static_cast<std::size_t>(e);
            const std::int32_t* el = t_.elements.data() + t_.first_node(ei);
            const int k = t_.node_count(ei);
            for (int j = 0; j < k; ++j) keep_if_new(el[j], vi, out_.seen, dst, kept);
            if (tets_) list_tet_facets(el, e, vi);
            else list_facets(t_.type_of(ei), el, e, vi);
        }
        out_.neighbors.resize(first + kept);
        std::sort(out_.neighbors.begin() + static_cast<std::ptrdiff_t>(first), out_.neighbors.end());
        classify_facets(out_.neighbors.data() + first, kept);
        return kept;
    }

private:
    // Facet f leaves out vertex f; v lists those of its facets where it is the
    // smallest: all three when it is the element's smallest vertex, the one
    // leaving out the only smaller vertex, else none.
    void list_tet_facets(const std::int32_t* el, std::int32_t e, std::int32_t vi) {
        int p = 0, smaller = 0, q = -1;
        for (int j = 0; j < 4; ++j) {
            if (el[j] == vi) p = j;
            else if (el[j] < vi) ++smaller, q = j;
        }
        if (smaller >= 2) return;
        for (int f = 0; f < 4; ++f) {
            if (f == p || (smaller == 1 && f != q)) continue;
            std::int32_t a = -1, b = -1;
            for (int j = 0; j < 4; ++j)
                if (j != p && j != f) (a < 0 ? a : b) = el[j];
            if (a > b) std::swap(a, b);
            bucket_.push_back({pair_key(a, b), -1, static_cast<std::uint32_t>(e), static_cast<std::uint8_t>(f)});
        }
    }

    // Facets of any kind (edges of 2D elements, triangles and quads of
    // volume elements), listed from their smallest vertex only.
    void list_facets(ElementType type, const std::int32_t* el, std::int32_t e, std::int32_t vi) {
        const int count = element_facets(type, el, local_);
        for (int f = 0; f < count; ++f) {
            std::array<std::int32_t, 4> k = local_[static_cast<std::size_t>(f)].nodes;
            const int size = local_[static_cast<std::size_t>(f)].size;
            std::sort(k.begin(), k.begin() + size);
            if (k[0] != vi) continue;
            const std::uint64_t key = size == 2 ? pair_key(k[1], 0) : pair_key(k[1], k[2]);
            bucket_.push_back({key, size == 4 ? k[3] : -1, static_cast<std::uint32_t>(e), static_cast<std::uint8_t>(f)});
        }
    }

    void emit(const FacetEntry& x, std::vector<std::int32_t>& to, std::vector<std::uint8_t>* sizes = nullptr) {
        const auto e = static_cast<std::size_t>(x.element);
        element_facets(t_.type_of(e), t_.elements.data() + t_.first_node(e), local_);
        const ElementFacet& oriented = local_[x.facet];
        to.insert(to.end(), oriented.nodes.begin(), oriented.nodes.begin() + oriented.size);
        if (sizes) sizes->push_back(static_cast<std::uint8_t>(oriented.size));
    }

    // Facets counted by the ring places of their other vertices (no sort of
    // the whole list): those used once are boundary, listed in key order as
    // the sort below would; a vertex with a facet used more often takes the sort.
    void classify_facets(const std::int32_t* ring, std::size_t degree) {
        if (!counted_) return classify_by_sort();
        const std::size_t cells = facet_nodes_ == 3 ? degree * degree : degree;
        if (uses_.size() < cells) uses_.resize(cells, 0);
        for (std::size_t i = 0; i < degree; ++i) out_.slot[static_cast<std::size_t>(ring[i])] = static_cast<std::int32_t>(i);
        const auto cell = [&](const FacetEntry& x) {
            const auto a = static_cast<std::size_t>(out_.slot[static_cast<std::size_t>(x.key >> 32)]);
            return facet_nodes_ == 3 ? a * degree + static_cast<std::size_t>(out_.slot[static_cast<std::size_t>(x.key & 0xffffffffu)]) : a;
        };
        bool shared_more = false;
        for (const FacetEntry& x : bucket_) {
            std::uint8_t& u = uses_[cell(x)];
            u = static_cast<std::uint8_t>(u + (u < 3));
            shared_more = shared_more || u > 2;
        }
        if (!shared_more) {
            single_.clear();
            for (const FacetEntry& x : bucket_)
                if (uses_[cell(x)] == 1) single_.push_back(x);
            for (const FacetEntry& x : bucket_) uses_[cell(x)] = 0;
            std::sort(single_.begin(), single_.end());
            for (const FacetEntry& x : single_) emit(x, out_.boundary, &out_.boundary_sizes);
            return;
        }
        for (const FacetEntry& x : bucket_) uses_[cell(x)] = 0;
        classify_by_sort();
    }

    // Facets grouped by a sort of their keys (quad facets, facets shared by more than two elements).
    void classify_by_sort() {
        std::sort(bucket_.begin(), bucket_.end());
        for (std::size_t i = 0; i < bucket_.size();) {
            std::size_t j = i + 1;
            while (j < bucket_.size() && bucket_[j].same_facet(bucket_[i])) ++j;
            if (j - i == 1) {
                emit(bucket_[i], out_.boundary, &out_.boundary_sizes);
            } else if (j - i > 2) {
                ++out_.non_manifold_facets;
                emit(bucket_[i], out_.non_manifold);
            }
            i = j;
        }
    }

    const Topology& t_;
    ChunkResult& out_;
    const bool tets_;         ///< tetrahedra only: their facets are listed by list_tet_facets
    const int facet_nodes_;   ///< nodes of a facet where all have as many (edges, tet faces)
    /// Facets matched by counting over ring places (edges of 2D elements,
    /// faces of tets); else (quad facets, several kinds) by a sort.
    const bool counted_;
    ElementFacets local_{};
    std::vector<FacetEntry> bucket_, single_;
    std::vector<std::uint8_t> uses_;  ///< per pair of ring places: elements with that facet (up to 3)
};

// The chunks' results in vertex order.
void merge_chunks(Topology& t, std::vector<ChunkResult>& found, int chunks, const std::vector<std::int32_t>& neighbor_count) {
    const std::size_t vertex_count = neighbor_count.size();
    t.vertex_neighbors.offsets.assign(vertex_count + 1, 0);
    for (std::size_t v = 0; v < vertex_count; ++v)
        t.vertex_neighbors.offsets[v + 1] = t.vertex_neighbors.offsets[v] + neighbor_count[v];
    t.vertex_neighbors.items = std::move(found[0].neighbors);
    for (int c = 0; c < chunks; ++c) {
        const ChunkResult& f = found[static_cast<std::size_t>(c)];
        if (c > 0) t.vertex_neighbors.items.insert(t.vertex_neighbors.items.end(), f.neighbors.begin(), f.neighbors.end());
        t.boundary_facets.insert(t.boundary_facets.end(), f.boundary.begin(), f.boundary.end());
        for (std::uint8_t size : f.boundary_sizes) t.facet_offsets.push_back(t.facet_offsets.back() + size);
        for (std::int32_t v : f.boundary) t.on_boundary[v] = 1;
        for (std::int32_t v : f.non_manifold) t.non_manifold[v] = 1;
        t.non_manifold_facets += f.non_manifold_facets;
    }
}

}  // namespace

Topology build_topology(ElementType type, std::vector<std::int32_t> elements, std::size_t vertex_count) {
    ElementList list;
    list.type = type;
    list.nodes = std::move(elements);
    return build_topology(std::move(list), vertex_count);
}

Topology build_topology(ElementList list, std::size_t vertex_count) {
    Topology t;
    t.type = list.mixed() ? list.types.front() : list.type;
    t.dimension = topological_dimension(t.type);
    t.elements = std::move(list.nodes);
    if (list.mixed()) {
        t.nodes = 0;
        t.offsets = std::move(list.offsets);
        t.types = std::move(list.types);
        for (ElementType k : t.types) t.kinds = static_cast<std::uint8_t>(t.kinds | (1u << static_cast<int>(k)));
    } else {
        t.nodes = nodes_per_element(t.type);
        if (!t.elements.empty()) t.kinds = static_cast<std::uint8_t>(1u << static_cast<int>(t.type));
    }
    t.vertex_elements = vertex_incidence(t.view(), vertex_count);
    t.on_boundary.assign(vertex_count, 0);
    t.non_manifold.assign(vertex_count, 0);
    // Small meshes in one chunk: a parallel region costs more than the work.
    const int chunk_count = vertex_count < 1024 ? 1 : std::max(1, omp_get_max_threads());
    std::vector<ChunkResult> found = reserve_chunks(t, vertex_count, chunk_count);
    std::vector<std::int32_t> neighbor_count(vertex_count, 0);
    const int chunks = for_vertex_chunks(vertex_count, chunk_count, [&](std::size_t begin, std::size_t end, int chunk) {
        VertexScan scan(t, found[static_cast<std::size_t>(chunk)]);
        for (std::size_t v = begin; v < end; ++v) neighbor_count[v] = static_cast<std::int32_t>(scan.scan(v));
    });
    merge_chunks(t, found, chunks, neighbor_count);
    return t;
}

std::vector<std::int32_t> surface_triangles(const Topology& topology) {
    if (topology.only(ElementType::Tetrahedron) || (topology.dimension == 3 && topology.facet_count() * 3 == topology.boundary_facets.size()))
        return topology.boundary_facets;
    if (topology.only(ElementType::Triangle)) return topology.elements;
    const bool volume = topology.dimension == 3;
    const std::size_t count = volume ? topology.facet_count() : topology.element_count();
    std::vector<std::int32_t> triangles;
    triangles.reserve(6 * count);
    for (std::size_t i = 0; i < count; ++i) {
        const std::span<const std::int32_t> q = volume ? topology.facet(i) : topology.element(i);
        if (q.size() == 3) triangles.insert(triangles.end(), q.begin(), q.end());
        else if (q.size() == 4) triangles.insert(triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    }
    return triangles;
}

std::vector<std::int32_t> model_triangles(const Topology& topology) {
    std::vector<std::int32_t> triangles = surface_triangles(topology);
    for (std::size_t i = 0; i < topology.internal_count(); ++i) {
        const std::span<const std::int32_t> q = topology.internal_facet(i);
        if (q.size() == 3) triangles.insert(triangles.end(), q.begin(), q.end());
        else if (q.size() == 4) triangles.insert(triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    }
    return triangles;
}

}  // namespace dmo
