#include "quality_plots.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "dmo/quality.hpp"
#include "xml_writer.hpp"

namespace dmo::cli {
namespace {

constexpr double kWidth = 980, kPanelWidth = 470, kPanelHeight = 300, kHeaderHeight = 84, kRowHeight = 15;

const char* series_colour(const std::string& name) { return name == "before" ? "#e6842a" : "#2c7bb6"; }

// One axis: data values onto pixels, linear or logarithmic (base 10).
struct Axis {
    double lo = 0, hi = 1;
    bool log = false;
    double from = 0, to = 1;  ///< pixels of lo and hi

    double operator()(double v) const {
        const double t = log ? (std::log10(std::max(v, lo)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                             : (v - lo) / (hi - lo);
        return from + std::clamp(t, -0.02, 1.02) * (to - from);
    }
};

double nice_step(double raw) {
    if (!(raw > 0)) return 1;
    const double scale = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / scale;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * scale;
}

// About `count` round values within [lo, hi], and their labels.
std::vector<std::pair<double, std::string>> linear_ticks(double lo, double hi, int count = 5) {
    const double step = nice_step((hi - lo) / count);
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    std::vector<std::pair<double, std::string>> out;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
        out.emplace_back(v, fmt::format("{:.{}f}", std::abs(v) < step * 1e-9 ? 0.0 : v, decimals));
    return out;
}

std::string power_of_ten(int e) { return e <= 4 ? fmt::format("{:.0f}", std::pow(10.0, e)) : fmt::format("1e{}", e); }

// Powers of ten within [lo, hi], thinned to at most about 7.
std::vector<std::pair<double, std::string>> log_ticks(double lo, double hi) {
    const int first = static_cast<int>(std::ceil(std::log10(lo) - 1e-9)), last = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
    const int every = std::max(1, (last - first + 6) / 7);
    std::vector<std::pair<double, std::string>> out;
    for (int e = first; e <= last; e += every) out.emplace_back(std::pow(10.0, e), power_of_ten(e));
    return out;
}

// The plot area of a panel whose top left corner is (x, y).
struct Area {
    double left, top, right, bottom;
};
Area plot_area(double x, double y, double width = kPanelWidth, double height = kPanelHeight) {
    return {x + 58, y + 30, x + width - 14, y + height - 42};
}

void panel_title(XmlWriter& w, double x, double y, const std::string& title) {
    w.leaf("text", {{"x", coord(x + 4)}, {"y", coord(y + 16)}, {"font-size", "14"}, {"font-weight", "bold"}}, title);
}

// Frame, grid lines, ticks and captions of a chart.
void axes(XmlWriter& w, const Area& a, const Axis& x, const Axis& y, const std::vector<std::pair<double, std::string>>& xticks,
          const std::vector<std::pair<double, std::string>>& yticks, const std::string& xcaption, const std::string& ycaption) {
    w.open("g", {{"class", "axes"}, {"font-size", "11"}, {"fill", "#333"}});
    for (const auto& [v, label] : yticks) {
        const std::string py = coord(y(v));
        w.leaf("line", {{"x1", coord(a.left)}, {"x2", coord(a.right)}, {"y1", py}, {"y2", py}, {"stroke", "#e4e4e4"}});
        w.leaf("text", {{"x", coord(a.left - 5)}, {"y", coord(y(v) + 4)}, {"text-anchor", "end"}}, label);
    }
    for (const auto& [v, label] : xticks) {
        const std::string px = coord(x(v));
        w.leaf("line", {{"x1", px}, {"x2", px}, {"y1", coord(a.bottom)}, {"y2", coord(a.bottom + 4)}, {"stroke", "#555"}});
        w.leaf("text", {{"x", px}, {"y", coord(a.bottom + 16)}, {"text-anchor", "middle"}}, label);
    }
    w.leaf("rect", {{"x", coord(a.left)}, {"y", coord(a.top)}, {"width", coord(a.right - a.left)}, {"height", coord(a.bottom - a.top)},
                    {"fill", "none"}, {"stroke", "#555"}});
    w.leaf("text", {{"x", coord((a.left + a.right) / 2)}, {"y", coord(a.bottom + 32)}, {"text-anchor", "middle"}}, xcaption);
    const std::string cy = coord((a.top + a.bottom) / 2), cx = coord(a.left - 44);
    w.leaf("text", {{"x", cx}, {"y", cy}, {"text-anchor", "middle"}, {"transform", "rotate(-90 " + cx + " " + cy + ")"}}, ycaption);
    w.close();
}

// The legend: one entry per line, in the panel's title row, right-aligned above the plot area.
void legend(XmlWriter& w, const Area& a, const std::vector<std::pair<std::string, std::string>>& entries, bool dashed_second = false) {
    w.open("g", {{"class", "legend"}, {"font-size", "11"}});
    // Text about 6.5 pixels a character wide at this size.
    const auto width = [](const std::string& text) { return 34 + 6.5 * static_cast<double>(text.size()); };
    double x = a.right;
    for (const auto& entry : entries) x -= width(entry.first);
    const double y = a.top - 12;
    for (std::size_t i = 0; i < entries.size(); x += width(entries[i].first), ++i) {
        w.leaf("line", {{"x1", coord(x)}, {"x2", coord(x + 18)}, {"y1", coord(y - 4)}, {"y2", coord(y - 4)}, {"stroke", entries[i].second},
                        {"stroke-width", "3"}, {"stroke-dasharray", dashed_second && i == 1 ? "5 3" : "none"}});
        w.leaf("text", {{"x", coord(x + 22)}, {"y", coord(y)}}, entries[i].first);
    }
    w.close();
}

std::vector<std::pair<std::string, std::string>> series_legend(const PlotData& d) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const QualitySeries& s : d.series) out.emplace_back(s.name, series_colour(s.name));
    return out;
}

void histogram_chart(XmlWriter& w, const PlotData& d, const std::vector<QualityStats>& stats, double x0, double y0, bool log,
                     bool hidden) {
    w.open("g", {{"id", log ? "histogram" : "histogram-linear"}, {"class", "chart"}, {"display", hidden ? "none" : "inline"}});
    panel_title(w, x0, y0, std::string("Quality histogram") + (log ? " (log scale)" : ""));
    const Area a = plot_area(x0, y0);
    std::size_t peak = 1;
    for (const QualityStats& s : stats)
        for (std::size_t c : s.histogram) peak = std::max(peak, c);
    Axis x{0, 1, false, a.left, a.right};
    Axis y = log ? Axis{0.5, std::max(10.0, std::pow(10.0, std::ceil(std::log10(static_cast<double>(peak))))), true, a.bottom, a.top}
                 : Axis{0, 0, false, a.bottom, a.top};
    std::vector<std::pair<double, std::string>> yticks;
    if (log) {
        yticks = log_ticks(1, y.hi);
    } else {
        yticks = linear_ticks(0, static_cast<double>(peak) * 1.05);
        y.hi = std::max(static_cast<double>(peak) * 1.05, yticks.back().first);
    }
    bool any_inverted = false;
    for (const QualityStats& s : stats) any_inverted = any_inverted || s.inverted > 0;
    axes(w, a, x, y, linear_ticks(0, 1), yticks, any_inverted ? "quality (values <= 0 in the first bin)" : "quality", "elements");
    const std::size_t bins = stats.front().histogram.size();
    const double bin_width = (a.right - a.left) / static_cast<double>(bins);
    const double bar = bin_width * 0.84 / static_cast<double>(stats.size());
    for (std::size_t k = 0; k < stats.size(); ++k) {
        const std::string& name = d.series[k].name;
        w.open("g", {{"class", name}, {"fill", series_colour(name)}});
        for (std::size_t b = 0; b < bins; ++b) {
            const std::size_t count = stats[k].histogram[b];
            if (count == 0) continue;
            const double top = y(static_cast<double>(count)), left = a.left + bin_width * (static_cast<double>(b) + 0.08) + bar * static_cast<double>(k);
            const double lo = static_cast<double>(b) / static_cast<double>(bins), hi = static_cast<double>(b + 1) / static_cast<double>(bins);
            w.open("rect", {{"x", coord(left)}, {"y", coord(top)}, {"width", coord(bar)}, {"height", coord(std::max(a.bottom - top, 0.5))}});
            w.leaf("title", {}, fmt::format("{}: {} elements of quality in [{:.3f}, {:.3f}{}", name, count, lo, hi, b + 1 == bins ? "]" : ")"));
            w.close();
        }
        w.close();
    }
    legend(w, a, series_legend(d));
    w.close();
}

std::vector<double> sorted_finite(const std::vector<double>& q) {
    std::vector<double> out;
    out.reserve(q.size());
    for (double v : q)
        if (std::isfinite(v)) out.push_back(v);
    std::sort(out.begin(), out.end());
    return out;
}

// The 1-based ranks drawn of n sorted values: all of the first 200, then steps of 1.5 %.
std::vector<std::size_t> curve_ranks(std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t k = 1; k <= n; k = k < 200 ? k + 1 : std::max(k + 1, static_cast<std::size_t>(static_cast<double>(k) * 1.015)))
        out.push_back(k);
    if (!out.empty() && out.back() != n) out.push_back(n);
    return out;
}

void sorted_chart(XmlWriter& w, const PlotData& d, double x0, double y0) {
    w.open("g", {{"id", "sorted-quality"}, {"class", "chart"}});
    panel_title(w, x0, y0, "Sorted quality");
    const Area a = plot_area(x0, y0);
    std::vector<std::vector<double>> sorted;
    double lo = 0, hi = 1;
    std::size_t n = 1;
    for (const QualitySeries& s : d.series) {
        sorted.push_back(sorted_finite(s.qualities));
        if (!sorted.back().empty()) lo = std::min(lo, sorted.back().front()), hi = std::max(hi, sorted.back().back());
        n = std::max(n, sorted.back().size());
    }
    const auto yticks = linear_ticks(lo, hi);
    const Axis x{1, std::max(10.0, static_cast<double>(n)), true, a.left, a.right}, y{lo, hi, false, a.bottom, a.top};
    axes(w, a, x, y, log_ticks(1, x.hi), yticks, "k (log scale)", "quality of the k-th worst");
    if (lo < 0) {
        const std::string zero = coord(y(0));
        w.leaf("line", {{"x1", coord(a.left)}, {"x2", coord(a.right)}, {"y1", zero}, {"y2", zero}, {"stroke", "#a33"}, {"stroke-dasharray", "4 3"}});
    }
    for (std::size_t k = 0; k < sorted.size(); ++k) {
        std::string points;
        for (std::size_t rank : curve_ranks(sorted[k].size()))
            points += coord(x(static_cast<double>(rank))) + "," + coord(y(sorted[k][rank - 1])) + " ";
        if (points.empty()) continue;
        points.pop_back();
        w.leaf("polyline", {{"class", d.series[k].name}, {"points", points}, {"fill", "none"}, {"stroke", series_colour(d.series[k].name)},
                            {"stroke-width", "2"}});
    }
    legend(w, a, series_legend(d));
    w.close();
}

void sweeps_chart(XmlWriter& w, const PlotData& d, const QualityStats& start, double x0, double y0) {
    w.open("g", {{"id", "sweeps"}, {"class", "chart"}});
    panel_title(w, x0, y0, "Quality per sweep");
    const Area a = plot_area(x0, y0);
    // Sweep 0: the input.
    std::vector<std::array<double, 3>> rows{{0.0, start.min, start.mean}};
    for (const SweepRecord& s : d.history) rows.push_back({static_cast<double>(s.sweep), s.min_quality, s.mean_quality});
    double lo = rows[0][1], hi = rows[0][2];
    for (const auto& r : rows) lo = std::min({lo, r[1], r[2]}), hi = std::max({hi, r[1], r[2]});
    const double pad = std::max(0.05 * (hi - lo), 1e-3);
    lo -= pad, hi += pad;
    const double last = std::max(1.0, rows.back()[0]);
    const auto xticks = linear_ticks(0, last, std::min(6, static_cast<int>(last)));
    const Axis x{0, last, false, a.left, a.right}, y{lo, hi, false, a.bottom, a.top};
    axes(w, a, x, y, xticks, linear_ticks(lo, hi), "sweep (0 = input)", "quality");
    const char* colours[] = {"#c0392b", "#2c7bb6"};
    const char* names[] = {"minimum", "mean"};
    for (int k = 0; k < 2; ++k) {
        std::string points;
        for (const auto& r : rows) points += coord(x(r[0])) + "," + coord(y(r[static_cast<std::size_t>(k) + 1])) + " ";
        points.pop_back();
        w.leaf("polyline", {{"class", names[k]}, {"points", points}, {"fill", "none"}, {"stroke", colours[k]}, {"stroke-width", "2"},
                            {"stroke-dasharray", k == 1 ? "5 3" : "none"}});
        if (rows.size() <= 60) {
            w.open("g", {{"class", std::string(names[k]) + "-points"}, {"fill", colours[k]}});
            for (const auto& r : rows) {
                w.open("circle", {{"cx", coord(x(r[0]))}, {"cy", coord(y(r[static_cast<std::size_t>(k) + 1]))}, {"r", "2.5"}});
                w.leaf("title", {}, fmt::format("sweep {}: {} {:.6f}", r[0], names[k], r[static_cast<std::size_t>(k) + 1]));
                w.close();
            }
            w.close();
        }
    }
    if (d.history.empty())
        w.leaf("text", {{"x", coord((a.left + a.right) / 2)}, {"y", coord((a.top + a.bottom) / 2)}, {"text-anchor", "middle"}}, "no sweep was run");
    legend(w, a, {{"minimum", colours[0]}, {"mean", colours[1]}}, true);
    w.close();
}

// Height of the worst-elements table.
double table_height(const PlotData& d) { return 58 + kRowHeight * static_cast<double>(std::max<std::size_t>(d.worst.size(), 1)); }

void worst_table(XmlWriter& w, const PlotData& d, double x0, double y0) {
    w.open("g", {{"id", "worst-elements"}, {"class", "table"}, {"font-size", "12"}});
    std::string title = "Worst elements";
    if (d.worst_total > d.worst.size()) title += fmt::format(" (the first {} of {})", d.worst.size(), d.worst_total);
    panel_title(w, x0, y0, title);
    const bool before = !d.worst.empty() && d.worst.front().before.has_value();
    const double columns[] = {x0 + 8, x0 + 40, x0 + 150, x0 + 250, x0 + 320, x0 + 400};
    std::vector<std::string> heads = {"#", "kind", "file id", "tag", before ? d.series.back().name : "quality"};
    if (before) heads.push_back("before");
    double y = y0 + 40;
    w.open("g", {{"class", "head"}, {"font-weight", "bold"}});
    for (std::size_t c = 0; c < heads.size(); ++c) w.leaf("text", {{"x", coord(columns[c])}, {"y", coord(y)}}, heads[c]);
    w.close();
    w.leaf("line", {{"x1", coord(x0 + 4)}, {"x2", coord(x0 + kPanelWidth - 14)}, {"y1", coord(y + 4)}, {"y2", coord(y + 4)}, {"stroke", "#555"}});
    if (d.worst.empty()) w.leaf("text", {{"x", coord(columns[0])}, {"y", coord(y + kRowHeight)}}, "no elements");
    for (std::size_t i = 0; i < d.worst.size(); ++i) {
        const WorstElement& e = d.worst[i];
        y += kRowHeight;
        w.open("g", {{"class", "row"}});
        w.leaf("text", {{"x", coord(columns[0])}, {"y", coord(y)}}, std::to_string(i + 1));
        w.leaf("text", {{"x", coord(columns[1])}, {"y", coord(y)}}, e.kind);
        w.leaf("text", {{"x", coord(columns[2])}, {"y", coord(y)}}, std::to_string(e.id));
        w.leaf("text", {{"x", coord(columns[3])}, {"y", coord(y)}}, e.tag ? std::to_string(*e.tag) : "-");
        w.leaf("rect", {{"x", coord(columns[4] - 14)}, {"y", coord(y - 9)}, {"width", "10"}, {"height", "10"}, {"fill", quality_colour(e.quality)}});
        w.leaf("text", {{"x", coord(columns[4])}, {"y", coord(y)}}, fmt::format("{:.6f}", e.quality));
        if (e.before) w.leaf("text", {{"x", coord(columns[5])}, {"y", coord(y)}}, fmt::format("{:.6f}", *e.before));
        w.close();
    }
    w.close();
}

// The title (left out where the page around has it), the metric, the element counts and each series' figures.
void summary(XmlWriter& w, const PlotData& d, const std::vector<QualityStats>& stats, bool title) {
    w.open("g", {{"id", "summary"}});
    double y = 24;
    if (title) w.leaf("text", {{"x", "14"}, {"y", coord(y)}, {"font-size", "17"}, {"font-weight", "bold"}}, d.title), y += 20;
    w.leaf("text", {{"x", "14"}, {"y", coord(y)}, {"font-size", "12"}}, "metric " + d.metric + ", " + d.elements);
    y += 18;
    for (std::size_t k = 0; k < stats.size(); ++k, y += 16) {
        const QualityStats& s = stats[k];
        w.leaf("text", {{"x", "14"}, {"y", coord(y)}, {"font-size", "12"}, {"fill", series_colour(d.series[k].name)}},
               fmt::format("{}: min {:.4f}  mean {:.4f}  max {:.4f}  inverted {}  ({} elements)", d.series[k].name, s.min, s.mean, s.max,
                           s.inverted, s.count));
    }
    w.close();
}

struct Rgb {
    double r, g, b;
};
Rgb parse(const std::string& hex) {
    const auto part = [&](std::size_t i) { return static_cast<double>(std::stoi(hex.substr(i, 2), nullptr, 16)); };
    return {part(1), part(3), part(5)};
}

}  // namespace

const std::vector<std::pair<double, std::string>>& quality_colour_stops() {
    static const std::vector<std::pair<double, std::string>> stops = {
        {0.0, "#b2182b"}, {0.25, "#f46d43"}, {0.5, "#fee08b"}, {0.7, "#66c2a5"}, {0.85, "#3288bd"}, {1.0, "#5e4fa2"}};
    return stops;
}

const char* inverted_colour() { return "#1a1a1a"; }

std::string quality_colour(double q) {
    if (!(q > 0)) return inverted_colour();
    const auto& stops = quality_colour_stops();
    q = std::min(q, 1.0);
    std::size_t i = 1;
    while (i + 1 < stops.size() && q > stops[i].first) ++i;
    const double t = (q - stops[i - 1].first) / (stops[i].first - stops[i - 1].first);
    const Rgb a = parse(stops[i - 1].second), b = parse(stops[i].second);
    const auto mix = [&](double u, double v) { return static_cast<int>(std::lround(u + t * (v - u))); };
    return fmt::format("#{:02x}{:02x}{:02x}", mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b));
}

std::string quality_plots_svg(const PlotData& d, bool inline_in_html) {
    std::vector<QualityStats> stats;
    for (const QualitySeries& s : d.series) stats.push_back(summarize(s.qualities, std::max(d.bins, 1)));
    const bool sweeps = d.series.size() > 1;
    const double top = inline_in_html ? kHeaderHeight - 20 : kHeaderHeight, row2 = top + kPanelHeight + 10;
    const double height = row2 + std::max(sweeps ? kPanelHeight : 0.0, table_height(d)) + 10;
    XmlWriter w;
    w.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"}, {"width", coord(kWidth)}, {"height", coord(height)},
                   {"viewBox", "0 0 " + coord(kWidth) + " " + coord(height)}, {"font-family", "DejaVu Sans, Arial, sans-serif"},
                   {"id", "dmo-quality-plots"}});
    w.leaf("title", {}, d.title);
    w.leaf("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    summary(w, d, stats, !inline_in_html);
    histogram_chart(w, d, stats, 0, top, true, false);
    if (inline_in_html) histogram_chart(w, d, stats, 0, top, false, true);
    sorted_chart(w, d, kPanelWidth + 20, top);
    if (sweeps) sweeps_chart(w, d, stats.front(), 0, row2);
    worst_table(w, d, sweeps ? kPanelWidth + 20 : 0, row2);
    w.close();
    return inline_in_html ? w.str() : "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + w.str();
}

}  // namespace dmo::cli
