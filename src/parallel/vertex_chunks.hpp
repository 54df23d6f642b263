#pragma once
// Deterministic parallel passes over vertex ranges.
#include <omp.h>

#include <algorithm>
#include <cstddef>

namespace dmo {

/// First index of chunk c of `chunks` contiguous ranges of [0, count) (c = chunks: count).
inline std::size_t chunk_begin(std::size_t count, int c, int chunks) {
    return count * static_cast<std::size_t>(c) / static_cast<std::size_t>(chunks);
}

/// Runs work(begin, end, chunk) over `chunks` contiguous ranges of
/// [0, count), in parallel; callers keep per-chunk results and concatenate
/// them in chunk order, which gives the output of one serial pass for any
/// number of chunks. Returns the number of chunks (at least 1).
template <class Work>
int for_vertex_chunks(std::size_t count, int chunks, Work&& work) {
    chunks = std::max(1, chunks);
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
    for (int c = 0; c < chunks; ++c)
        work(chunk_begin(count, c, chunks), chunk_begin(count, c + 1, chunks), c);
    return chunks;
}

}  // namespace dmo
