#pragma once
// Room for a known number of values about to be appended to a vector that may
// already hold some (a reader filling one block or array piece by piece).
#include <algorithm>
#include <cstddef>

namespace dmo::io {

/// Capacity for `extra` more values; at least doubling when it must grow, so
/// that many small pieces still cost amortised constant time per value.
template <class Vector>
void reserve_more(Vector& v, std::size_t extra) {
    const std::size_t need = v.size() + extra;
    if (need > v.capacity()) v.reserve(std::max(need, 2 * v.capacity()));
}

}  // namespace dmo::io
