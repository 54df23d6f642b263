#pragma once
#include <omp.h>

namespace dmo {

/// Worker threads for `requested` (0 = all hardware threads).
inline int resolve_threads(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

}  // namespace dmo
