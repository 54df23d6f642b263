#pragma once
// The result guard: every vertex stays finite and inside the input's bounding
// box (enlarged by a margin); a move outside is refused, and a sweep that
// still raises the inverted count, lowers the minimum or leaves the box is
// undone from its move log.
#include <cstdint>
#include <string>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

struct ResultBox {
    Vec3 lo{}, hi{};
    bool contains(const Vec3& p) const {
        for (int k = 0; k < 3; ++k)
            if (!(p[k] >= lo[k] && p[k] <= hi[k])) return false;  // NaN fails too
        return true;
    }
};

/// The bounding box of `points` enlarged by 1 % of its diagonal.
ResultBox result_box(const std::vector<Vec3>& points);

/// A vertex's state before its move in a sweep (position, curve parameter, nearest original vertex).
struct MoveRecord {
    std::int32_t vertex;
    Vec3 position;
    double curve_s;
    std::int32_t nearest;
};

/// Why a sweep's result must be undone (empty when it may stand): `logs` hold
/// the sweep's moves, `inverted`/`min` the state after it, the others before.
std::string guard_violation(const std::vector<Vec3>& points, const std::vector<std::vector<MoveRecord>>& logs,
                            const ResultBox& box, std::size_t inverted, std::size_t inverted_before, double min,
                            double min_before);

}  // namespace dmo
