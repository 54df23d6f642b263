#pragma once
// Mesh-wide quality: per-element values and their summary statistics.
#include <cstddef>
#include <span>
#include <vector>

#include "dmo/metrics.hpp"
#include "dmo/mesh.hpp"

namespace dmo {

struct QualityStats {
    std::size_t count = 0;      ///< number of elements
    double min = 0, max = 0, mean = 0;
    std::size_t inverted = 0;   ///< elements with quality <= 0
    /// Percentiles 1, 5, 25, 50, 75, 95, 99 (nearest-rank).
    std::vector<std::pair<int, double>> percentiles;
    /// Histogram of `histogram.size()` equal bins over [0, 1]; values <= 0 go
    /// to the first bin, values >= 1 to the last.
    std::vector<std::size_t> histogram;
};

/// Statistics of the given qualities with `bins` histogram bins.
QualityStats summarize(std::span<const double> qualities, int bins = 10);

/// Quality of every optimised element (MeshFrame: of the highest dimension
/// present, of every kind), blocks in file order. Surface
/// elements (non-planar) are measured along their own normal, negated when
/// they are folded over: when, in a consistent winding of their connected
/// part, their normal points against the mean of their corners' normals.
/// Throws OptionError "metric M is not defined for K elements" for the first
/// kind K of `frame` that `metric` does not support.
void require_metric_defined(Metric metric, const MeshFrame& frame);

std::vector<double> element_qualities(const Mesh& mesh, Metric metric);
std::vector<double> element_qualities(const Mesh& mesh, const MeshFrame& frame, Metric metric);

/// Every element's own quality, over all blocks in file order (the cell
/// order of VTK and Gmsh data): the optimised elements' from `optimised`
/// (numbered as element_qualities() numbers them), the other 2D elements (a
/// volume mesh's boundary triangles) along their own normal, NaN where the
/// metric does not apply (points, lines, kinds it does not define).
std::vector<double> all_element_qualities(const Mesh& mesh, const MeshFrame& frame, Metric metric,
                                          std::span<const double> optimised);

}  // namespace dmo
