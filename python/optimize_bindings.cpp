// dmo.optimize: runs the optimiser without the GIL and returns its report as
// plain Python data (report_dict.cpp).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/optimize.hpp"

namespace dmo::python {
namespace {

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

// The vertices `fixed` marks (a boolean array, one per point) added to
// those the mesh already requires, as a sorted list without repeats.
std::vector<std::int32_t> with_fixed(const Mesh& mesh, const py::object& fixed) {
    const py::array raw = py::array::ensure(fixed);
    if (!raw || raw.dtype().kind() != 'b')
        throw py::type_error("fixed must be a boolean array with one value per point (got " +
                             std::string(py::str(py::type::of(fixed).attr("__name__"))) + ")");
    if (raw.ndim() != 1 || static_cast<std::size_t>(raw.shape(0)) != mesh.points.size())
        throw InputError("fixed must have one value per point (" + std::to_string(mesh.points.size()) + "), got shape " +
                         std::string(py::str(raw.attr("shape"))));
    const auto mask = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(raw);
    std::vector<char> keep(mesh.points.size(), 0);
    for (std::int32_t v : mesh.required_vertices) keep[static_cast<std::size_t>(v)] = 1;
    for (std::size_t v = 0; v < keep.size(); ++v) keep[v] = keep[v] || mask.data()[v];
    std::vector<std::int32_t> out;
    for (std::size_t v = 0; v < keep.size(); ++v)
        if (keep[v]) out.push_back(static_cast<std::int32_t>(v));
    return out;
}

py::dict optimize_mesh(Mesh& mesh, const py::object& options, const py::object& fixed, const py::kwargs& kwargs) {
    OptimizeOptions o = resolve(options, kwargs);
    // Between sweeps, with the GIL: the caller's callback, then Ctrl-C. Either
    // may raise; the exception leaves optimize before it writes the positions
    // back (it works on a renumbered copy), so the mesh is left unchanged.
    o.progress = [user = std::move(o.progress)](int sweep, double min_quality, double mean_quality) {
        if (user) user(sweep, min_quality, mean_quality);
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    };
    // `fixed` holds its vertices for this call only: the mesh's own list is restored after it.
    std::vector<std::int32_t> required = mesh.required_vertices;
    if (!fixed.is_none()) required = with_fixed(mesh, fixed);
    std::swap(required, mesh.required_vertices);
    const MeshFrame frame = detect_frame(mesh);
    std::optional<OptimizeRun> run;
    try {
        // Other Python threads run meanwhile; they must not change this mesh.
        py::gil_scoped_release release;
        run = run_optimize(mesh, frame, o);
    } catch (...) {
        std::swap(required, mesh.required_vertices);
        throw;
    }
    std::swap(required, mesh.required_vertices);
    return report_dict(mesh, frame, o, *run);
}

}  // namespace

void bind_optimize(py::module_& m) {
    // The docstring ends with the keyword arguments, from the option table; pybind11 keeps its pointer.
    static const std::string doc = std::string(R"doc(Moves the points of `mesh` in place to raise its minimum element quality.

optimize(mesh, options=None, *, fixed=None, **values): `options` is a dmo.OptimizeOptions or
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
max_relative_move, seconds), warnings, and what the command line's JSON
report measures: element_type, element_counts ({kind: count}),
metric_definition, before and after (as dmo.quality_stats gives them, after
as dmo.quality measures the output), inverted (before, after, untangled,
remaining_elements: the file ids of the elements still inverted), geometry
(hausdorff, hausdorff_relative, mean_distance_relative,
max_vertex_move_relative, bounding_box_diagonal, and relative_volume where
the mesh encloses a volume or area) and options (OptimizeOptions.to_dict()).)doc") + "\n\n" + options_doc();
    m.def("optimize", &optimize_mesh, py::arg("mesh"), py::arg("options") = py::none(), py::kw_only(),
          py::arg("fixed") = py::none(), doc.c_str());
}

}  // namespace dmo::python
