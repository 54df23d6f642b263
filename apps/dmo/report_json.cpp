#include "report_json.hpp"

namespace dmo::cli {

nlohmann::json to_json(const QualityStats& s) {
    nlohmann::json j;
    j["count"] = s.count;
    j["min"] = s.min;
    j["max"] = s.max;
    j["mean"] = s.mean;
    j["inverted"] = s.inverted;
    nlohmann::json p = nlohmann::json::object();
    for (const auto& [pct, value] : s.percentiles) p["p" + std::to_string(pct)] = value;
    j["percentiles"] = p;
    j["histogram"] = {{"range", {0.0, 1.0}}, {"counts", s.histogram}};
    return j;
}

nlohmann::json to_json(const OptimizeOptions& o) {
    return {{"metric", o.user_metric ? "user" : metric_name(o.metric)},
            {"grid", o.grid},
            {"depth", o.depth},
            {"initial_scale", o.initial_scale},
            {"max_recenters", o.max_recenters},
            {"iterations", o.max_iterations},
            {"tolerance", o.tolerance},
            {"stall_sweeps", o.stall_sweeps},
            {"min_improvement", o.min_improvement},
            {"focus", o.focus},
            {"boundary", o.boundary == BoundaryMode::Slide ? "slide" : "fixed"},
            {"feature_angle", o.feature_angle},
            {"surface_tolerance", o.surface_tolerance},
            {"surface_tolerance_diagonal", o.surface_tolerance_diagonal},
            {"boundary_tolerance", o.boundary_tolerance},
            {"boundary_tolerance_diagonal", o.boundary_tolerance_diagonal},
            {"boundary_offset", o.boundary_offset},
            {"min_feature_edges", o.min_feature_edges},
            {"surface", o.surface ? o.surface->description : "estimated"},
            {"threads", o.threads},
            {"active_set", o.active_set},
            {"fast_path", o.fast_path}};
}

namespace {
// An object keeps the phases' names; nlohmann orders keys alphabetically, so the order is also given.
nlohmann::json setup_phases_json(const OptimizeReport& r) {
    nlohmann::json seconds = nlohmann::json::object(), order = nlohmann::json::array();
    for (const auto& [name, s] : r.setup_phases) seconds[name] = s, order.push_back(name);
    return {{"seconds", seconds}, {"order", order}};
}
}  // namespace

nlohmann::json to_json(const OptimizeReport& r) {
    nlohmann::json history = nlohmann::json::array();
    for (const SweepRecord& s : r.history)
        history.push_back({{"sweep", s.sweep},
                           {"min", s.min_quality},
                           {"mean", s.mean_quality},
                           {"updates", s.updates},
                           {"moved", s.moved},
                           {"max_relative_move", s.max_relative_move},
                           {"seconds", s.seconds}});
    const VertexCounts& v = r.vertices;
    return {{"iterations", r.iterations},
            {"stop_reason", r.stop_reason},
            {"colors", r.colors},
            {"threads", r.threads},
            {"setup_seconds", r.setup_seconds},
            {"setup_phases", setup_phases_json(r)},
            {"vertices",
             {{"interior", v.interior},
              {"boundary_sliding", v.boundary_sliding},
              {"surface", v.surface},
              {"feature", v.feature},
              {"fixed", v.fixed},
              {"corners", v.corners},
              {"non_manifold", v.non_manifold},
              {"user_fixed", v.user_fixed}}},
            {"history", history},
            {"warnings", r.warnings}};
}

}  // namespace dmo::cli
