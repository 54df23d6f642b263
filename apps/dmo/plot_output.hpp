#pragma once
// --plot FILE: the quality plots as SVG, or as an HTML page with a 3D view
// of the worst region (quality_plots.hpp, html_report.hpp).
#include <span>
#include <string>
#include <vector>

#include "html_report.hpp"
#include "quality_plots.hpp"

namespace dmo::cli {

/// Before any work: `plot` ends in .svg or .html (any case), is none of
/// `others` (the input, the output mesh, the report; empty ones are
/// skipped) and can be written. Throws OptionError naming --plot.
void check_plot_path(const std::string& plot, const std::string& input, const std::vector<std::string>& others = {});

/// The `count` worst elements of `quality` (NaN first), worst first, with
/// their quality in `before` when given.
std::vector<WorstElement> worst_elements(const Mesh& mesh, const MeshFrame& frame, std::span<const double> quality,
                                         std::span<const double> before, std::size_t count);

/// Writes the SVG or the HTML page (by the extension) atomically. Throws OutputError.
void write_plot(const std::string& plot, const PlotData& data, const ViewInput& view);

}  // namespace dmo::cli
