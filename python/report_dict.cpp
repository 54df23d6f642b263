// The report of dmo.optimize as plain Python data (dicts and lists, easy to
// log or dump as JSON), with the measurements of the command line's JSON
// report (apps/dmo): quality before and after, inverted elements by file id,
// the geometry change and the options used.
#include <string>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dmo/geometry_change.hpp"
#include "dmo/metrics.hpp"

namespace dmo::python {
namespace {

constexpr int kHistogramBins = 10;

py::dict sweep_dict(const SweepRecord& r) {
    py::dict d;
    d["sweep"] = r.sweep;
    d["min_quality"] = r.min_quality;
    d["mean_quality"] = r.mean_quality;
    d["updates"] = r.updates;
    d["moved"] = r.moved;
    d["max_relative_move"] = r.max_relative_move;
    d["seconds"] = r.seconds;
    return d;
}

py::dict vertices_dict(const VertexCounts& v) {
    py::dict d;
    d["interior"] = v.interior;
    d["boundary_sliding"] = v.boundary_sliding;
    d["surface"] = v.surface;
    d["feature"] = v.feature;
    d["fixed"] = v.fixed;
    d["corners"] = v.corners;
    d["non_manifold"] = v.non_manifold;
    d["user_fixed"] = v.user_fixed;
    return d;
}

py::dict geometry_dict(const GeometryChange& g) {
    py::dict d;
    d["hausdorff"] = g.hausdorff;
    d["hausdorff_relative"] = g.hausdorff_relative();
    d["mean_distance_relative"] = g.mean_relative();
    d["max_vertex_move_relative"] = g.diagonal > 0 ? g.max_vertex_move / g.diagonal : 0.0;
    d["bounding_box_diagonal"] = g.diagonal;
    if (g.relative_volume) d["relative_volume"] = *g.relative_volume;
    return d;
}

}  // namespace

OptimizeRun run_optimize(Mesh& mesh, const MeshFrame& frame, const OptimizeOptions& options) {
    const std::vector<Vec3> input_points = mesh.points;  // for the geometry change
    OptimizeResult result = dmo::optimize(mesh, options);
    OptimizeRun run;
    run.before = summarize(result.quality_before, kHistogramBins);
    // The output as dmo.quality measures it (surface triangles along their own
    // normal, where the optimiser measures them against the input's).
    const std::vector<double> after = element_qualities(mesh, frame, options.metric);
    run.after = summarize(after, kHistogramBins);
    for (std::size_t e = 0; e < after.size(); ++e)
        if (!(after[e] > 0)) run.remaining_ids.push_back(optimised_element_label(mesh, frame, e).id);
    run.geometry = compare_geometry(input_points, mesh, result.surface_triangles);
    run.report = std::move(result.report);
    return run;
}

py::dict report_dict(const Mesh& mesh, const MeshFrame& frame, const OptimizeOptions& options, const OptimizeRun& run) {
    const OptimizeReport& r = run.report;
    py::dict phases;  // insertion-ordered: the phases in the order they ran
    for (const auto& [name, seconds] : r.setup_phases) phases[py::str(name)] = seconds;
    py::list history;
    for (const SweepRecord& sweep : r.history) history.append(sweep_dict(sweep));
    py::dict counts;
    for (ElementType t : kElementTypes)
        if (frame.has(t)) counts[element_type_name(t)] = mesh.count_of(t);
    py::dict inverted;
    const std::size_t remaining = run.remaining_ids.size();
    inverted["before"] = run.before.inverted;
    inverted["after"] = remaining;
    inverted["untangled"] = run.before.inverted > remaining ? run.before.inverted - remaining : 0;
    inverted["remaining_elements"] = py::cast(run.remaining_ids);  // file ids, as the command line's report

    py::dict d;
    d["iterations"] = r.iterations;
    d["vertex_updates"] = r.vertex_updates;
    d["seconds"] = r.seconds;
    d["setup_seconds"] = r.setup_seconds;
    d["setup_phases"] = phases;
    d["colors"] = r.colors;
    d["threads"] = r.threads;
    d["stop_reason"] = r.stop_reason;
    d["vertices"] = vertices_dict(r.vertices);
    d["inverted_before"] = r.inverted_before;
    d["inverted_after"] = r.inverted_after;
    d["inverted_elements"] = py::cast(r.inverted_elements);  // 0-based, input order
    d["history"] = history;
    d["warnings"] = py::cast(r.warnings);
    d["element_type"] = frame.kinds_name();
    d["element_counts"] = counts;
    d["metric_definition"] = metric_definition(options.metric);
    d["before"] = stats_dict(run.before);
    d["after"] = stats_dict(run.after);
    d["inverted"] = inverted;
    d["geometry"] = geometry_dict(run.geometry);
    d["options"] = options_dict(options);
    return d;
}

}  // namespace dmo::python
