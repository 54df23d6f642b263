#include "dmo/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "dmo/error.hpp"
#include "mesh/element_shapes.hpp"
#include "mesh/mesh_utils.hpp"
#include "mesh/topology.hpp"
#include "mesh/surface_orientation.hpp"
#include "mesh/vec.hpp"

namespace dmo {

QualityStats summarize(std::span<const double> q, int bins) {
    QualityStats s;
    s.count = q.size();
    s.histogram.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
    if (q.empty()) return s;
    // Min, max, mean, histogram and inverted count in one pass (input order).
    const double nbins = static_cast<double>(s.histogram.size());
    s.min = s.max = q.front();
    double sum = 0;
    for (double v : q) {
        s.min = std::min(s.min, v);
        s.max = std::max(s.max, v);
        sum += v;
        if (v <= 0) ++s.inverted;
        const double bin = std::floor(std::clamp(v, 0.0, 1.0) * nbins);
        ++s.histogram[std::min(static_cast<std::size_t>(bin), s.histogram.size() - 1)];
    }
    s.mean = sum / static_cast<double>(q.size());
    // Percentiles (nearest rank) without a sort: the values are counted into
    // fine buckets over [0, 1] (a bucket never decreases with the value; values
    // outside go to the end buckets), and each rank is selected among the
    // values of its bucket only.
    constexpr std::size_t kBuckets = 4096;
    const auto bucket_of = [](double v) -> std::size_t {
        if (!(v > 0)) return 0;  // also NaN
        if (v >= 1) return kBuckets - 1;
        return static_cast<std::size_t>(v * static_cast<double>(kBuckets - 1));
    };
    std::vector<std::size_t> below(kBuckets + 1, 0);  // below[b]: values in buckets < b
    for (double v : q) ++below[bucket_of(v) + 1];
    for (std::size_t b = 0; b < kBuckets; ++b) below[b + 1] += below[b];
    const int ps[] = {1, 5, 25, 50, 75, 95, 99};
    std::array<std::size_t, 7> rank{}, bucket{};
    std::array<std::vector<double>, 7> values;  // per percentile: the values of its bucket (shared buckets filled once)
    std::array<int, kBuckets> slot;
    slot.fill(-1);
    for (std::size_t i = 0; i < rank.size(); ++i) {
        rank[i] = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(ps[i] / 100.0 * static_cast<double>(q.size()))), 1,
                                          q.size()) - 1;
        bucket[i] = static_cast<std::size_t>(std::upper_bound(below.begin(), below.end(), rank[i]) - below.begin()) - 1;
        if (slot[bucket[i]] < 0) slot[bucket[i]] = static_cast<int>(i);
    }
    for (double v : q)
        if (const int k = slot[bucket_of(v)]; k >= 0) values[static_cast<std::size_t>(k)].push_back(v);
    for (std::size_t i = 0; i < rank.size(); ++i) {
        std::vector<double>& in = values[static_cast<std::size_t>(slot[bucket[i]])];
        const std::size_t r = rank[i] - below[bucket[i]];
        std::nth_element(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(r), in.end());
        s.percentiles.emplace_back(ps[i], in[r]);
    }
    return s;
}


void require_metric_defined(Metric metric, const MeshFrame& frame) {
    for (ElementType t : kElementTypes)
        if (frame.has(t) && !metric_supports(metric, t))
            throw OptionError(std::string("metric ") + metric_name(metric) + " is not defined for " + element_type_name(t) +
                              " elements");
}

std::vector<double> element_qualities(const Mesh& mesh, Metric metric) {
    return element_qualities(mesh, detect_frame(mesh), metric);
}

// Surfaces: the normal each element (in file order and winding) is measured
// along: its own, negated when it is folded over its neighbours.
std::vector<Vec3> surface_reference_normals(const Mesh& mesh, const MeshFrame& frame) {
    ElementList list = oriented_elements(mesh, frame);  // 2D kinds are never mirrored: the file's winding
    const std::vector<std::uint8_t> flip = winding_flips(list.view(), mesh.points.size());
    const ElementSpan view = list.view();
    for (std::size_t e = 0; e < flip.size(); ++e)
        if (flip[e]) {
            const auto first = static_cast<std::ptrdiff_t>(view[e].data() - list.nodes.data());
            std::reverse(list.nodes.begin() + first, list.nodes.begin() + first + static_cast<std::ptrdiff_t>(view[e].size()));
        }
    std::vector<Vec3> n = fold_aware_normals(list.view(), mesh.points);
    for (std::size_t e = 0; e < flip.size(); ++e)
        if (flip[e]) n[e] = -1.0 * n[e];
    return n;
}

std::vector<double> element_qualities(const Mesh& mesh, const MeshFrame& frame, Metric metric) {
    // Checked before the parallel loop, where an exception could not leave.
    if (frame.dimension < 2 || frame.kinds == 0)
        throw OptionError(std::string("no quality metric for ") + element_type_name(frame.type) + " elements");
    require_metric_defined(metric, frame);
    std::vector<double> out(optimised_element_count(mesh, frame));
    const bool surface = !frame.planar && !frame.volume();
    const std::vector<Vec3> surface_normal = surface ? surface_reference_normals(mesh, frame) : std::vector<Vec3>{};
    // Block by block (no copy of the connectivity); elements are independent,
    // so the parallel loop gives the serial result.
    std::size_t first = 0;
    for (const ElementBlock& block : mesh.blocks) {
        if (!frame.optimised(block.type)) continue;
        const ElementType type = block.type;
        const int k = nodes_per_element(type);
        const std::int32_t* cells = block.nodes.data();
        const auto count = static_cast<std::int64_t>(block.size());
        const bool mirrored = frame.mirrored(type);
        const auto perm = shape::mirror_permutation(type);
#pragma omp parallel for schedule(static) if (count >= 8192)
        for (std::int64_t e = 0; e < count; ++e) {
            Vec3 p[8];
            for (int j = 0; j < k; ++j)
                p[j] = mesh.points[static_cast<std::size_t>(cells[e * k + (mirrored ? perm[static_cast<std::size_t>(j)] : j)])];
            const Vec3 n = surface ? surface_normal[first + static_cast<std::size_t>(e)] : frame.normal;
            out[first + static_cast<std::size_t>(e)] =
                element_quality(metric, type, std::span<const Vec3>(p, static_cast<std::size_t>(k)), n);
        }
        first += block.size();
    }
    return out;
}

std::vector<double> all_element_qualities(const Mesh& mesh, const MeshFrame& frame, Metric metric,
                                          std::span<const double> optimised) {
    std::vector<double> out;
    std::size_t next = 0;
    for (const ElementBlock& block : mesh.blocks) {
        if (frame.optimised(block.type)) {
            const std::size_t n = std::min(block.size(), optimised.size() - std::min(next, optimised.size()));
            out.insert(out.end(), optimised.begin() + static_cast<std::ptrdiff_t>(next),
                       optimised.begin() + static_cast<std::ptrdiff_t>(next + n));
            out.insert(out.end(), block.size() - n, std::numeric_limits<double>::quiet_NaN());
            next += block.size();
            continue;
        }
        const bool measured = topological_dimension(block.type) == 2 && metric_supports(metric, block.type);
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        for (std::size_t e = 0; e < block.size(); ++e) {
            if (!measured) {
                out.push_back(std::numeric_limits<double>::quiet_NaN());
                continue;
            }
            Vec3 p[4];
            for (std::size_t j = 0; j < k; ++j) p[j] = mesh.points[static_cast<std::size_t>(block.nodes[k * e + j])];
            const Vec3 n = cross(p[1] - p[0], p[k - 1] - p[0]);  // its own normal: positive unless degenerate
            out.push_back(norm2(n) > 0 ? element_quality(metric, block.type, std::span<const Vec3>(p, k), normalized(n)) : 0.0);
        }
    }
    return out;
}

}  // namespace dmo
