#include "worst_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dmo::cli {
namespace {

// An optimised element: where its nodes are.
struct ElementRef {
    ElementType type;
    const std::int32_t* nodes;
    int count;
};

// The optimised elements in element_qualities order, without a copy per element (meshes may be large).
class OptimisedElements {
public:
    OptimisedElements(const Mesh& mesh, const MeshFrame& frame) {
        for (const ElementBlock& block : mesh.blocks)
            if (frame.optimised(block.type) && block.size() > 0) blocks_.push_back(&block), starts_.push_back(size_), size_ += block.size();
    }
    std::size_t size() const { return size_; }
    ElementRef operator[](std::size_t i) const {
        const auto b = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), i) - starts_.begin()) - 1;
        return ref(*blocks_[b], i - starts_[b]);
    }
    template <class F>
    void for_each(F&& f) const {
        std::size_t i = 0;
        for (const ElementBlock* block : blocks_)
            for (std::size_t e = 0; e < block->size(); ++e) f(i++, ref(*block, e));
    }

private:
    static ElementRef ref(const ElementBlock& block, std::size_t e) {
        const int k = nodes_per_element(block.type);
        return {block.type, block.nodes.data() + e * static_cast<std::size_t>(k), k};
    }
    std::vector<const ElementBlock*> blocks_;
    std::vector<std::size_t> starts_;
    std::size_t size_ = 0;
};

double sort_key(double q) { return std::isnan(q) ? -std::numeric_limits<double>::infinity() : q; }

Vec3 centroid(const Mesh& mesh, const ElementRef& e) {
    Vec3 c{0, 0, 0};
    for (int j = 0; j < e.count; ++j)
        for (int a = 0; a < 3; ++a) c[static_cast<std::size_t>(a)] += mesh.points[static_cast<std::size_t>(e.nodes[j])][static_cast<std::size_t>(a)];
    for (double& x : c) x /= e.count;
    return c;
}

double distance2(const Vec3& a, const Vec3& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}

}  // namespace

std::size_t face_triangles(ElementType type) {
    switch (type) {
        case ElementType::Triangle: return 1;
        case ElementType::Quad: return 2;
        case ElementType::Tetrahedron: return 4;
        case ElementType::Pyramid: return 6;
        case ElementType::Prism: return 8;
        case ElementType::Hexahedron: return 12;
        default: return 0;
    }
}

WorstRegion worst_region(const Mesh& mesh, const MeshFrame& frame, std::span<const double> quality, std::size_t seed_count,
                         int max_rings, std::size_t max_triangles) {
    const OptimisedElements elements(mesh, frame);
    WorstRegion region;
    const std::size_t n = std::min(elements.size(), quality.size());
    if (n == 0) return region;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::size_t seeds = std::min(std::max<std::size_t>(seed_count, 1), n);
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(seeds), order.end(), [&](std::size_t i, std::size_t j) {
        return sort_key(quality[i]) < sort_key(quality[j]) || (sort_key(quality[i]) == sort_key(quality[j]) && i < j);
    });

    std::vector<std::int8_t> ring_of(n, -1);
    std::vector<char> marked(mesh.points.size(), 0);  // vertices of the elements taken so far
    const auto take = [&](std::size_t e, int ring) {
        ring_of[e] = static_cast<std::int8_t>(ring);
        region.elements.push_back(e);
        region.rings.push_back(ring);
        region.triangles += face_triangles(elements[e].type);
    };
    std::vector<Vec3> seed_centres;
    for (std::size_t i = 0; i < seeds; ++i) {
        const std::size_t e = order[i];
        if (i > 0 && region.triangles + face_triangles(elements[e].type) > max_triangles) break;
        take(e, 0);
        seed_centres.push_back(centroid(mesh, elements[e]));
    }
    region.seeds = region.elements.size();
    const auto mark = [&](std::size_t from) {
        for (std::size_t i = from; i < region.elements.size(); ++i) {
            const ElementRef e = elements[region.elements[i]];
            for (int j = 0; j < e.count; ++j) marked[static_cast<std::size_t>(e.nodes[j])] = 1;
        }
    };
    mark(0);
    for (int ring = 1; ring <= std::min(max_rings, 100); ++ring) {
        std::vector<std::size_t> next;
        std::size_t triangles = 0;
        elements.for_each([&](std::size_t e, const ElementRef& r) {
            if (e >= n || ring_of[e] >= 0) return;
            for (int j = 0; j < r.count; ++j)
                if (marked[static_cast<std::size_t>(r.nodes[j])]) {
                    next.push_back(e);
                    triangles += face_triangles(r.type);
                    return;
                }
        });
        if (next.empty()) break;
        const std::size_t from = region.elements.size();
        if (region.triangles + triangles > max_triangles) {
            // The part of the ring nearest to the worst elements.
            std::vector<std::pair<double, std::size_t>> by_distance;
            for (std::size_t e : next) {
                const Vec3 c = centroid(mesh, elements[e]);
                double d = std::numeric_limits<double>::infinity();
                for (const Vec3& s : seed_centres) d = std::min(d, distance2(c, s));
                by_distance.emplace_back(d, e);
            }
            std::sort(by_distance.begin(), by_distance.end());
            for (const auto& [d, e] : by_distance) {
                if (region.triangles + face_triangles(elements[e].type) > max_triangles) break;
                take(e, ring);
            }
            region.truncated = true;
            break;
        }
        for (std::size_t e : next) take(e, ring);
        region.rings_complete = ring;
        mark(from);
    }

    // The vertices used, renumbered.
    std::vector<std::int32_t> local(mesh.points.size(), -1);
    for (std::size_t e : region.elements) {
        const ElementRef r = elements[e];
        for (int j = 0; j < r.count; ++j) local[static_cast<std::size_t>(r.nodes[j])] = 0;
    }
    for (std::size_t v = 0; v < local.size(); ++v)
        if (local[v] == 0) {
            local[v] = static_cast<std::int32_t>(region.vertices.size());
            region.vertices.push_back(static_cast<std::int32_t>(v));
        }
    for (std::size_t e : region.elements) {
        const ElementRef r = elements[e];
        region.types.push_back(r.type);
        for (int j = 0; j < r.count; ++j) region.nodes.push_back(local[static_cast<std::size_t>(r.nodes[j])]);
    }
    return region;
}

}  // namespace dmo::cli
