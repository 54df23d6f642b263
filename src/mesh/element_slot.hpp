#pragma once
// Where a vertex stands among an element's corners.
#include <cstdint>

namespace dmo {

/// The first place of vertex v among the N corners of `el` (N - 1 when it is
/// none of the first N - 1). Without a branch: in a one-ring the vertex stands
/// anywhere, and a search loop mispredicts on most elements. An element that
/// names v twice gives its first place, never an index past the corners.
template <int N>
int first_slot(const std::int32_t* el, std::int32_t v) {
    static_assert(N == 3 || N == 4);
    if constexpr (N == 4) return (el[0] != v) * (1 + (el[1] != v) * (1 + (el[2] != v)));
    else return (el[0] != v) * (1 + (el[1] != v));
}

}  // namespace dmo
