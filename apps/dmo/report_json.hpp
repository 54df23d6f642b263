#pragma once
// JSON views of quality statistics and optimisation reports (CLI only: the
// library itself has no JSON dependency).
#include <nlohmann/json.hpp>

#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"

namespace dmo::cli {

nlohmann::json to_json(const QualityStats& stats);
nlohmann::json to_json(const OptimizeOptions& options);
nlohmann::json to_json(const OptimizeReport& report);

}  // namespace dmo::cli
