#include "report_json.hpp"

#include "dmo/option_fields.hpp"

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

// One key per entry of the option table.
nlohmann::json to_json(const OptimizeOptions& o) {
    nlohmann::json j = nlohmann::json::object();
    for (const OptionSpec& spec : kOptions) {
        const std::string key(spec.key);
        switch (spec.type) {
            case OptionType::Integer: j[key] = static_cast<int>(option_value(o, spec)); break;
            case OptionType::Real: j[key] = option_value(o, spec); break;
            case OptionType::Flag: j[key] = option_value(o, spec) != 0; break;
            case OptionType::Text: j[key] = option_text(o, spec); break;
        }
    }
    return j;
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
