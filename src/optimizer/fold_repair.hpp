#pragma once
// Surfaces: the optimizer judges folds against the input's orientation, but
// the output is measured (dmo quality, the CLI) against its own. Where a move
// leaves an element folded or below the input's minimum by that measure, the
// element's vertices (and, when they are already back, its neighbours) go
// back to their input positions, until none is.
#include <cstddef>
#include <vector>

#include "optimizer/problem.hpp"

namespace dmo {

struct FoldRepair {
    std::vector<double> qualities;  ///< the output's element qualities by its own measure (the problem's element order)
    std::size_t restored = 0;       ///< vertices put back at their input positions
    std::size_t inverted_before = 0;  ///< the input's inverted elements by that measure
};

FoldRepair repair_new_folds(Problem& p, const std::vector<Vec3>& input_points);

}  // namespace dmo
