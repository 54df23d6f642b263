#pragma once
// Boundary polylines of planar meshes: chains of boundary edges between
// corners, frozen at their input positions. A sliding boundary vertex is
// represented by its arc length on its chain, so it stays exactly on the input
// boundary (straight segments stay straight) and never passes a corner.
#include <cstdint>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

struct PolylineCurve {
    std::vector<Vec3> points;   ///< input positions along the chain (first == last point when closed)
    std::vector<double> arc;    ///< cumulative arc length, arc[0] = 0
    bool closed = false;

    double length() const { return arc.back(); }
    /// Point at arc length s (wrapped for closed curves, clamped for open ones).
    Vec3 at(double s) const;
};

struct CurvePosition {
    std::int32_t curve = -1;  ///< index into the curve list, -1 when the vertex does not slide
    double s = 0;             ///< arc length of the vertex on its curve
};

struct BoundaryCurves {
    std::vector<PolylineCurve> curves;
    std::vector<CurvePosition> position;  ///< per vertex
};

/// Chains the boundary edges `edges` (pairs) through the vertices flagged in
/// `slides`; every other boundary vertex ends a chain.
BoundaryCurves build_boundary_curves(const std::vector<Vec3>& points, const std::vector<std::int32_t>& edges,
                                     const std::vector<std::uint8_t>& slides);

}  // namespace dmo
