// dmo.optimize: runs the optimiser without the GIL and returns its report as
// plain Python data (dicts and lists, easy to log or dump as JSON).
#include <string>
#include <utility>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dmo/optimize.hpp"

namespace dmo::python {
namespace {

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

py::dict report_dict(const OptimizeReport& r) {
    py::dict phases;  // insertion-ordered: the phases in the order they ran
    for (const auto& [name, seconds] : r.setup_phases) phases[py::str(name)] = seconds;
    py::list history;
    for (const SweepRecord& sweep : r.history) history.append(sweep_dict(sweep));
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
    return d;
}

OptimizeOptions resolve(const py::object& options, const py::kwargs& kwargs) {
    OptimizeOptions base;
    if (py::isinstance<OptimizeOptions>(options))
        base = options.cast<OptimizeOptions>();
    else if (py::isinstance<py::dict>(options))
        base = with_options(base, options.cast<py::dict>());
    else if (!options.is_none())
        throw py::type_error("options must be a dmo.OptimizeOptions, a dict or None");
    return with_options(base, kwargs);
}

py::dict optimize_mesh(Mesh& mesh, const py::object& options, const py::kwargs& kwargs) {
    OptimizeOptions o = resolve(options, kwargs);
    // Between sweeps, with the GIL: the caller's callback, then Ctrl-C. Either
    // may raise; the exception leaves optimize before it writes the positions
    // back (it works on a renumbered copy), so the mesh is left unchanged.
    o.progress = [user = std::move(o.progress)](int sweep, double min_quality, double mean_quality) {
        if (user) user(sweep, min_quality, mean_quality);
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    };
    OptimizeReport report;
    {
        // Other Python threads run meanwhile; they must not change this mesh.
        py::gil_scoped_release release;
        report = dmo::optimize(mesh, o).report;
    }
    return report_dict(report);
}

}  // namespace

void bind_optimize(py::module_& m) {
    // The docstring ends with the keyword arguments, from the option table; pybind11 keeps its pointer.
    static const std::string doc = std::string(R"doc(Moves the points of `mesh` in place to raise its minimum element quality.

optimize(mesh, options=None, **values): `options` is a dmo.OptimizeOptions or
a dict, and keyword arguments override its fields, e.g.
optimize(mesh, boundary="fixed", threads=1). Connectivity, element order and
tags are kept; the minimum quality never decreases, the number of inverted
elements never rises, and inverted (folded) elements are untangled where
their vertices may move. The GIL is released while it runs; Ctrl-C stops it after the
current sweep, leaving the mesh unchanged.

Returns the report as a dict: iterations, vertex_updates, seconds,
setup_seconds, setup_phases ({phase: seconds}), colors, threads, stop_reason,
vertices (counts by role: interior, boundary_sliding, surface, feature, fixed,
corners, non_manifold, user_fixed), inverted_before, inverted_after,
inverted_elements (0-based indices, in input order, of the elements still
inverted), history
(one dict per sweep: sweep, min_quality, mean_quality, updates, moved,
max_relative_move, seconds) and warnings.)doc") + "\n\n" + options_doc();
    m.def("optimize", &optimize_mesh, py::arg("mesh"), py::arg("options") = py::none(), doc.c_str());
}

}  // namespace dmo::python
