#pragma once
// The quality plots of `dmo optimize --plot` and `dmo quality --plot`, drawn
// as one SVG: quality histograms, sorted-quality curves, the per-sweep
// minimum and mean, and a table of the worst elements.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dmo/optimize.hpp"

namespace dmo::cli {

/// One distribution of element qualities ("before", "after", or "current").
struct QualitySeries {
    std::string name;
    std::vector<double> qualities;  ///< one per optimised element (element_qualities order)
};

/// A row of the worst-elements table.
struct WorstElement {
    std::string kind;
    std::int64_t id = 0;               ///< file id (Gmsh tag, else 1-based place in the file)
    std::optional<std::int32_t> tag;   ///< reference / physical tag
    double quality = 0;
    std::optional<double> before;      ///< the quality at the input positions (optimize)
};

struct PlotData {
    std::string title;     ///< e.g. "dmo optimize: part.msh"
    std::string metric;    ///< the metric's name
    std::string elements;  ///< e.g. "9799 tetrahedron elements"
    std::vector<QualitySeries> series;   ///< before and after, or the current one alone
    std::vector<SweepRecord> history;    ///< per sweep (optimize); the sweeps chart is drawn when series has two
    std::vector<WorstElement> worst;     ///< the worst elements, worst first
    std::size_t worst_total = 0;         ///< rows asked for (the table says when it shows fewer)
    int bins = 20;                       ///< histogram bins over [0, 1]
};

/// The colour of quality `q` on the plots' scale (0 red, 0.5 yellow, 1 blue-violet; <= 0 black), "#rrggbb".
std::string quality_colour(double q);
/// The scale's stops (quality, "#rrggbb"), for the 3D view's legend and colours.
const std::vector<std::pair<double, std::string>>& quality_colour_stops();
/// The colour of inverted elements (quality <= 0).
const char* inverted_colour();

/// The plots as one SVG document (with its XML declaration), or, with
/// `inline_in_html`, as an <svg> element for an HTML page that also holds a
/// linear-scale histogram (hidden; the page switches between the two).
std::string quality_plots_svg(const PlotData& data, bool inline_in_html = false);

}  // namespace dmo::cli
