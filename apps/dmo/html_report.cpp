#include "html_report.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "worst_region.hpp"
#include "xml_writer.hpp"

namespace dmo::cli {
namespace {

const char* kStyle = R"CSS(
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 16px auto; max-width: 1000px; color: #222; }
h1 { font-size: 20px; margin: 4px 0 12px; }
h2 { font-size: 16px; margin: 20px 0 6px; }
p.note { font-size: 13px; color: #444; margin: 4px 0 8px; }
.controls { font-size: 13px; display: flex; flex-wrap: wrap; gap: 6px 18px; align-items: center; margin: 6px 0; }
.viewer { position: relative; border: 1px solid #bbb; background: #fafafa; }
#dmo-canvas { display: block; width: 100%; height: 560px; cursor: grab; touch-action: none; }
#dmo-tooltip { position: absolute; pointer-events: none; background: rgba(255,255,255,0.92); border: 1px solid #888;
  font-size: 12px; padding: 2px 6px; display: none; white-space: nowrap; }
#render-status { font-size: 13px; color: #a00; }
)CSS";

// Element types by enum value, for the script.
nlohmann::json kind_names() {
    nlohmann::json names = nlohmann::json::array();
    for (ElementType t : kElementTypes) names.push_back(element_type_name(t));
    return names;
}

// JSON text that may stand inside <script>: no "<" (no "</script>", no "<!--").
std::string script_safe(const std::string& json) {
    std::string out;
    out.reserve(json.size());
    for (char c : json) {
        if (c == '<')
            out += "\\u003c";
        else
            out += c;
    }
    return out;
}

// Numbers with 7 significant digits (the view needs no more), null for non-finite ones.
template <class Range, class Value>
void append_numbers(std::string& out, const Range& values, Value value) {
    out += '[';
    bool first = true;
    for (const auto& v : values) {
        if (!first) out += ',';
        first = false;
        const double x = value(v);
        if (std::isfinite(x))
            fmt::format_to(std::back_inserter(out), "{:.7g}", x);
        else
            out += "null";
    }
    out += ']';
}

std::string region_json(const PlotData& plots, const ViewInput& in, const WorstRegion& region) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::int32_t v : region.vertices)
        for (std::size_t a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], in.mesh.points[static_cast<std::size_t>(v)][a]);
            hi[a] = std::max(hi[a], in.mesh.points[static_cast<std::size_t>(v)][a]);
        }
    Vec3 centre{0, 0, 0};
    if (!region.vertices.empty())
        for (std::size_t a = 0; a < 3; ++a) centre[a] = 0.5 * (lo[a] + hi[a]);
    nlohmann::json head = {{"title", plots.title},
                           {"metric", plots.metric},
                           {"kinds", kind_names()},
                           {"volume", in.frame.volume()},
                           {"planar", in.frame.planar},
                           {"normal", in.frame.normal},
                           {"centre", centre},
                           {"stops", quality_colour_stops()},
                           {"inverted_colour", inverted_colour()},
                           {"seeds", region.seeds},
                           {"rings", region.rings.empty() ? 0 : region.rings.back()},
                           {"rings_complete", region.rings_complete},
                           {"truncated", region.truncated},
                           {"triangles", region.triangles},
                           {"max_triangles", kViewTriangles},
                           {"elements_total", in.quality.size()},
                           {"before", !in.points_before.empty()}};
    std::string out = head.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    out.pop_back();  // the closing brace: the arrays follow
    const auto points = [&](std::span<const Vec3> p) {
        std::vector<double> flat;
        flat.reserve(3 * region.vertices.size());
        for (std::int32_t v : region.vertices)
            for (std::size_t a = 0; a < 3; ++a) flat.push_back(p[static_cast<std::size_t>(v)][a] - centre[a]);
        return flat;
    };
    const auto same = [](double x) { return x; };
    out += ",\"points\":";
    append_numbers(out, points(in.mesh.points), same);
    if (!in.points_before.empty()) {
        out += ",\"points_before\":";
        append_numbers(out, points(in.points_before), same);
    }
    const auto quality_of = [&](std::span<const double> q) {
        return [q](std::size_t e) { return e < q.size() ? q[e] : std::nan(""); };
    };
    out += ",\"q\":";
    append_numbers(out, region.elements, quality_of(in.quality));
    if (!in.quality_before.empty()) {
        out += ",\"q_before\":";
        append_numbers(out, region.elements, quality_of(in.quality_before));
    }
    nlohmann::json types = nlohmann::json::array(), ids = nlohmann::json::array(), tags = nlohmann::json::array();
    for (std::size_t i = 0; i < region.elements.size(); ++i) {
        types.push_back(static_cast<int>(region.types[i]));
        const ElementLabel label = optimised_element_label(in.mesh, in.frame, region.elements[i]);
        ids.push_back(label.id);
        tags.push_back(label.has_ref ? nlohmann::json(label.ref) : nlohmann::json(nullptr));
    }
    out += ",\"types\":" + types.dump() + ",\"ids\":" + ids.dump() + ",\"tags\":" + tags.dump();
    out += ",\"ring\":" + nlohmann::json(region.rings).dump() + ",\"nodes\":" + nlohmann::json(region.nodes).dump() + "}";
    return script_safe(out);
}

// The colour scale of the 3D view, as a small SVG.
std::string legend_svg() {
    XmlWriter w;
    w.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"}, {"width", "420"}, {"height", "44"}, {"id", "quality-legend"},
                   {"font-size", "11"}, {"font-family", "DejaVu Sans, Arial, sans-serif"}});
    w.open("defs").open("linearGradient", {{"id", "quality-scale"}});
    for (const auto& [q, colour] : quality_colour_stops())
        w.leaf("stop", {{"offset", fmt::format("{:.0f}%", 100 * q)}, {"stop-color", colour}});
    w.close().close();
    w.leaf("rect", {{"x", "20"}, {"y", "6"}, {"width", "300"}, {"height", "14"}, {"fill", "url(#quality-scale)"}, {"stroke", "#555"}});
    for (int i = 0; i <= 4; ++i)
        w.leaf("text", {{"x", coord(20 + 75.0 * i)}, {"y", "34"}, {"text-anchor", "middle"}}, fmt::format("{:.2f}", 0.25 * i));
    w.leaf("rect", {{"x", "340"}, {"y", "6"}, {"width", "14"}, {"height", "14"}, {"fill", inverted_colour()}, {"stroke", "#555"}});
    w.leaf("text", {{"x", "360"}, {"y", "17"}}, "inverted");
    w.close();
    return w.str();
}

std::string region_note(const WorstRegion& region, std::size_t total, bool volume) {
    if (region.elements.empty()) return "The mesh has no elements to show.";
    std::string note = fmt::format("The {} worst element{} (opaque) and the elements within {} ring{} around them (elements sharing a vertex)",
                                   region.seeds, region.seeds == 1 ? "" : "s", region.rings.back(), region.rings.back() == 1 ? "" : "s");
    if (region.truncated) note += fmt::format(", the last ring cut to the nearest to stay within {} triangles", kViewTriangles);
    note += fmt::format(": {} of the mesh's {} elements", region.elements.size(), total);
    note += volume ? "; drawn are the outer faces of the rings shown." : ".";
    return note + " Drag to rotate, shift-drag to move, wheel to zoom; point at an element for its name and quality.";
}

}  // namespace

std::string html_report(const PlotData& plots, const ViewInput& view) {
    const int rings = view.frame.volume() ? 3 : 8;  // about the same extent around the worst elements
    const WorstRegion region = worst_region(view.mesh, view.frame, view.quality, kViewSeeds, rings, kViewTriangles);
    const std::string title = xml_escape(plots.title);
    const bool before = !view.points_before.empty();
    std::string page;
    page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + title + "</title>\n<style>" + kStyle +
            "</style>\n</head>\n<body data-render=\"pending\">\n<h1>" + title + "</h1>\n";
    page += "<section id=\"plots\">\n" + quality_plots_svg(plots, true) +
            "<div class=\"controls\"><label><input type=\"checkbox\" id=\"linear-histogram\"> histogram counts on a linear scale</label></div>\n"
            "</section>\n";
    page += "<section id=\"view3d\">\n<h2>The worst region, coloured by quality</h2>\n<p class=\"note\">" +
            xml_escape(region_note(region, view.quality.size(), view.frame.volume())) + "</p>\n";
    page += "<div class=\"controls\">\n"
            "<label>rings shown <input type=\"range\" id=\"rings\" min=\"0\" max=\"" +
            std::to_string(region.rings.empty() ? 0 : region.rings.back()) + "\" step=\"1\"> <span id=\"rings-value\"></span></label>\n"
            "<label>opacity of the rings <input type=\"range\" id=\"opacity\" min=\"0.05\" max=\"1\" step=\"0.05\"></label>\n";
    if (before)
        page += "<label><input type=\"radio\" name=\"positions\" id=\"show-after\" checked> after</label>"
                "<label><input type=\"radio\" name=\"positions\" id=\"show-before\"> before</label>\n";
    page += "<label>centre <select id=\"centre\"><option value=\"-1\">all</option></select></label>\n"
            "<button type=\"button\" id=\"reset-view\">reset view</button>\n</div>\n";
    page += "<div class=\"viewer\"><canvas id=\"dmo-canvas\"></canvas><div id=\"dmo-tooltip\"></div></div>\n" + legend_svg() +
            "<p id=\"render-status\"></p>\n</section>\n";
    page += "<script type=\"application/json\" id=\"dmo-data\">" + region_json(plots, view, region) + "</script>\n";
    page += std::string("<script>\n") + viewer_script() + "</script>\n</body>\n</html>\n";
    return page;
}

}  // namespace dmo::cli
