#include "parallel/coloring.hpp"

#include <algorithm>

namespace dmo {

std::vector<std::vector<std::int32_t>> color_vertices(const Csr& neighbors, const std::vector<std::uint8_t>& movable) {
    const std::size_t n = movable.size();
    std::vector<std::int32_t> color(n, -1);
    std::vector<std::int32_t> seen_at;  // seen_at[c] == v: colour c is taken by a neighbour of v
    std::vector<std::vector<std::int32_t>> classes;
    for (std::size_t v = 0; v < n; ++v) {
        if (!movable[v]) continue;
        for (std::int32_t w : neighbors.row(v))
            if (color[w] >= 0) seen_at[static_cast<std::size_t>(color[w])] = static_cast<std::int32_t>(v);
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
