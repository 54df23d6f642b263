#include "optimizer/result_guard.hpp"

#include <cmath>
#include <tuple>

#include "mesh/mesh_utils.hpp"
#include "mesh/vec.hpp"

namespace dmo {

ResultBox result_box(const std::vector<Vec3>& points) {
    ResultBox box;
    std::tie(box.lo, box.hi) = bounding_box(points);
    const double margin = 0.01 * norm(box.hi - box.lo);
    for (int k = 0; k < 3; ++k) box.lo[k] -= margin, box.hi[k] += margin;
    return box;
}

std::string guard_violation(const std::vector<Vec3>& points, const std::vector<std::vector<MoveRecord>>& logs,
                            const ResultBox& box, std::size_t inverted, std::size_t inverted_before, double min,
                            double min_before) {
    for (const auto& log : logs)
        for (const MoveRecord& r : log)
            if (!box.contains(points[static_cast<std::size_t>(r.vertex)])) return "a vertex left the input's bounding box";
    if (inverted > inverted_before) return "the number of inverted elements rose";
    // Rounding: the evaluators and the element metric may differ in the last bits.
    if (!(min >= min_before - 1e-12 * (1.0 + std::abs(min_before)))) return "the minimum quality fell";
    return {};
}

}  // namespace dmo
