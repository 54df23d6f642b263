#include "plot_output.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numeric>

#include "dmo/error.hpp"
#include "dmo/io.hpp"
#include "paths.hpp"

namespace dmo::cli {
namespace {

bool ends_with(const std::string& path, const std::string& suffix) {
    if (path.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), path.rbegin(),
                      [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

bool is_html(const std::string& plot) { return ends_with(plot, ".html"); }

}  // namespace

void check_plot_path(const std::string& plot, const std::string& input, const std::vector<std::string>& others) {
    if (!ends_with(plot, ".svg") && !is_html(plot))
        throw OptionError("--plot '" + plot + "': name a file ending in .svg (the plots) or .html (the plots and a 3D view)");
    if (same_file(plot, input)) throw OptionError("--plot '" + plot + "' is the input file; dmo never overwrites its input");
    for (const std::string& other : others)
        if (!other.empty() && other != "-" && same_file(plot, other))
            throw OptionError("--plot '" + plot + "' is also written as '" + other + "'");
    check_writable_file("--plot", plot);
}

std::vector<WorstElement> worst_elements(const Mesh& mesh, const MeshFrame& frame, std::span<const double> quality,
                                         std::span<const double> before, std::size_t count) {
    const auto key = [](double q) { return std::isnan(q) ? -std::numeric_limits<double>::infinity() : q; };
    std::vector<std::size_t> order(quality.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    count = std::min(count, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), order.end(), [&](std::size_t i, std::size_t j) {
        return key(quality[i]) < key(quality[j]) || (key(quality[i]) == key(quality[j]) && i < j);
    });
    std::vector<WorstElement> out;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t e = order[i];
        const ElementLabel label = optimised_element_label(mesh, frame, e);
        WorstElement row{element_type_name(label.type), label.id, std::nullopt, quality[e], std::nullopt};
        if (label.has_ref) row.tag = label.ref;
        if (e < before.size()) row.before = before[e];
        out.push_back(row);
    }
    return out;
}

void write_plot(const std::string& plot, const PlotData& data, const ViewInput& view) {
    write_text_atomically(plot, is_html(plot) ? html_report(data, view) : quality_plots_svg(data));
}

}  // namespace dmo::cli
