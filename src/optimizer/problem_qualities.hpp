#pragma once
// Element qualities of the problem's working mesh (in its internal element
// order and orientation), and the per-sweep summary the stopping rule reads.
#include <cstdint>
#include <limits>
#include <vector>

#include "optimizer/problem.hpp"

namespace dmo {

/// Every element's quality at the current positions.
std::vector<double> qualities(const Problem& p);
/// Evaluates every element into q (sized to the element count), in place.
void update_all_qualities(const Problem& p, std::vector<double>& q);
/// Recomputes the listed elements.
void update_qualities(const Problem& p, std::vector<double>& q, const std::vector<std::int32_t>& elements);

/// The minimum and mean quality of all elements and the minimum of those a
/// move can change (`changeable`), in one pass.
struct SweepQuality {
    double min = 0, mean = 0, changeable_min = std::numeric_limits<double>::infinity();
    /// The minimum over valid (quality > 0) elements a move can change: the
    /// focus band's base while inverted elements remain.
    double changeable_valid_min = std::numeric_limits<double>::infinity();
    std::size_t inverted = 0;  ///< elements with quality <= 0 (or NaN)
};
SweepQuality sweep_quality(const std::vector<double>& q, const std::vector<std::uint8_t>& changeable);

/// Elements with quality <= 0 (or NaN).
std::size_t count_inverted(const std::vector<double>& q);

}  // namespace dmo
