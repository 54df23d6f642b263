#pragma once
// Branch-free collection of distinct items (one-rings, two-rings): each item
// is written at the end of the list and kept (the end advances) only when it
// is not yet marked with the list's tag. The marks are as likely set as not,
// so a branch on them would mispredict half the time.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dmo {

/// Writes `item` at out[kept], advances `kept` when mark[item] != tag, and
/// marks it. `out` must have room for every item offered (one past the last kept).
inline void keep_if_new(std::int32_t item, std::int32_t tag, std::vector<std::int32_t>& mark, std::int32_t* out,
                        std::size_t& kept) {
    out[kept] = item;
    kept += mark[static_cast<std::size_t>(item)] != tag;
    mark[static_cast<std::size_t>(item)] = tag;
}

}  // namespace dmo
