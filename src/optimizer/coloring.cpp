#include "optimizer/coloring.hpp"

#include <algorithm>

namespace dmo {

std::vector<std::vector<std::int32_t>> color_vertices(const Csr& neighbors, const std::vector<std::uint8_t>& movable,
                                                      const std::vector<std::uint8_t>& reads_two_ring) {
    const std::size_t n = movable.size();
    const bool two_ring = !reads_two_ring.empty();
    // near[w]: w or one of its neighbours reads its two-ring (only through such w can a two-ring conflict arise).
    std::vector<std::uint8_t> near;
    if (two_ring) {
        near.assign(n, 0);
        for (std::size_t v = 0; v < n; ++v)
            if (reads_two_ring[v]) {
                near[v] = 1;
                for (std::int32_t w : neighbors.row(v)) near[static_cast<std::size_t>(w)] = 1;
            }
    }
    std::vector<std::int32_t> color(n, -1);
    std::vector<std::int32_t> seen_at;  // seen_at[c] == v: colour c is taken by a vertex v conflicts with
    std::vector<std::vector<std::int32_t>> classes;
    for (std::size_t v = 0; v < n; ++v) {
        if (!movable[v]) continue;
        const auto taken = [&](std::int32_t w) {
            if (color[static_cast<std::size_t>(w)] >= 0) seen_at[static_cast<std::size_t>(color[static_cast<std::size_t>(w)])] = static_cast<std::int32_t>(v);
        };
        for (std::int32_t w : neighbors.row(v)) {
            taken(w);
            if (!two_ring || !near[static_cast<std::size_t>(w)]) continue;
            for (std::int32_t x : neighbors.row(static_cast<std::size_t>(w)))
                if (reads_two_ring[v] || reads_two_ring[static_cast<std::size_t>(x)]) taken(x);
        }
        std::int32_t c = 0;
        while (c < static_cast<std::int32_t>(seen_at.size()) && seen_at[static_cast<std::size_t>(c)] == static_cast<std::int32_t>(v)) ++c;
        if (c == static_cast<std::int32_t>(seen_at.size())) {
            seen_at.push_back(-1);
            classes.emplace_back();
        }
        color[v] = c;
        classes[static_cast<std::size_t>(c)].push_back(static_cast<std::int32_t>(v));
    }
    return classes;
}

}  // namespace dmo
