// The optimisation driver: options checked, the mesh in a cache-friendly
// order, the problem built (problem.cpp), the sweeps (sweeper.cpp), the
// surfaces' fold repair, and the result in the caller's order.
#include "dmo/optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "dmo/error.hpp"
#include "dmo/option_fields.hpp"
#include "mesh/mesh_utils.hpp"
#include "mesh/spatial_order.hpp"
#include "optimizer/fold_repair.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/problem_qualities.hpp"
#include "optimizer/sweeper.hpp"
#include "parallel/thread_count.hpp"

namespace dmo {
namespace {

// Element volumes multiply three coordinate differences: (2e100)^3 is still finite.
void check_magnitudes(const Mesh& mesh) {
    constexpr double kMaxCoordinate = 1e100;
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        for (double x : mesh.points[i])
            if (!(std::abs(x) <= kMaxCoordinate))
                throw InputError("vertex " + std::to_string(i + 1) + " has a coordinate of magnitude above 1e100 " +
                                 "(element volumes, products of three coordinates, would overflow)");
}

// Per-element values in the caller's element order (`element_order`: the
// caller's index of each element; empty when the order is the caller's).
std::vector<double> in_input_order(std::vector<double> q, const std::vector<std::int32_t>& element_order, int threads) {
    if (element_order.size() != q.size()) return q;
    // Scattered writes: on big meshes a cache miss each, so both threads.
    std::vector<double> input_order(q.size());
    const auto count = static_cast<std::int64_t>(q.size());
#pragma omp parallel for schedule(static) num_threads(count < 65536 ? 1 : threads)
    for (std::int64_t e = 0; e < count; ++e)
        input_order[static_cast<std::size_t>(element_order[static_cast<std::size_t>(e)])] = q[static_cast<std::size_t>(e)];
    return input_order;
}

// The inverted elements of `q` by the caller's element index, ascending.
std::vector<std::size_t> inverted_elements(const std::vector<double>& q, const std::vector<std::int32_t>& element_order) {
    std::vector<std::size_t> inverted;
    for (std::size_t e = 0; e < q.size(); ++e)
        if (!(q[e] > 0)) inverted.push_back(element_order.size() == q.size() ? static_cast<std::size_t>(element_order[e]) : e);
    std::sort(inverted.begin(), inverted.end());
    return inverted;
}

// Optimises `mesh`, optimize()'s spatially ordered working copy.
// `element_order`: the caller's index of each element (renumbered() reorders them);
// `input_vertex`: the caller's index of each vertex.
OptimizeResult optimize_in_order(Mesh& mesh, const OptimizeOptions& options, std::chrono::steady_clock::time_point t0,
                                 OptimizeResult result, const std::vector<std::int32_t>& element_order,
                                 const std::vector<std::int32_t>& input_vertex) {
    OptimizeReport& report = result.report;
    PhaseClock clock(report.setup_phases);
    Problem problem = build_problem(mesh, options, input_vertex, clock);
    result.surface_triangles = std::move(problem.surface_triangles);
    report.vertices = problem.roles.counts;
    report.warnings = problem.roles.warnings;
    report.colors = static_cast<int>(problem.colors.size());
    const int threads = resolve_threads(options.threads);
    report.threads = threads;
    // The input positions, for the surfaces' fold repair.
    const bool repair = problem.surface_mesh && !options.user_metric;
    const std::vector<Vec3> input_points = repair ? mesh.points : std::vector<Vec3>{};

    std::vector<double> q = qualities(problem);
    result.quality_before = in_input_order(q, element_order, threads);
    report.inverted_before = count_inverted(q);
    Sweeper sweeper(problem, q, threads);
    clock.lap("qualities");
    report.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sweeper.run(report);
    // Surfaces: the inverted elements as the output itself measures them (after the repair).
    FoldRepair repaired;
    if (repair) {
        repaired = repair_new_folds(problem, input_points);
        update_all_qualities(problem, q);  // vertices may have gone back
        if (repaired.restored > 0)
            report.warnings.push_back(std::to_string(repaired.restored) + " vertices back at their input positions: their moves "
                                      "left elements folded (or below the input's minimum) as measured on the output");
        report.inverted_before = repaired.inverted_before;  // by the output's own measure, like inverted_after
    }
    const std::vector<double>& out = repair ? repaired.qualities : q;
    report.inverted_after = count_inverted(out);
    report.inverted_elements = inverted_elements(out, element_order);
    result.quality_after = in_input_order(std::move(q), element_order, threads);
    return result;
}

}  // namespace

OptimizeResult optimize(Mesh& mesh, const OptimizeOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    check_option_ranges(options);
    validate(mesh, "mesh");
    check_magnitudes(mesh);
    // Work in a cache-friendly vertex order; the caller's numbering is kept.
    const std::vector<std::int32_t> order = spatial_order(mesh.points);
    std::vector<std::int32_t> element_order;
    Mesh work = renumbered(mesh, order, &element_order);
    OptimizeResult start;
    start.report.setup_phases.emplace_back("validate_renumber",
                                           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    OptimizeResult result = optimize_in_order(work, options, t0, std::move(start), element_order, order);
    for (std::size_t i = 0; i < order.size(); ++i) mesh.points[static_cast<std::size_t>(order[i])] = work.points[i];
    result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace dmo
