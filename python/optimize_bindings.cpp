// dmo.optimize: runs the optimiser without the GIL and returns its report as
// plain Python data (report_dict.cpp).
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/given_surface.hpp"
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

// A surface given as Python callables, vectorised: `project` maps an (m, 3)
// array of points to their closest points on the surface, `normal` to unit
// normals there. They are called from the optimiser's threads with the GIL
// taken; an exception or a malformed or non-finite result is kept (the first
// one) and the candidates of that call become NaN, which no search accepts;
// optimize_mesh then restores the mesh and raises it.
struct PythonSurface {
    py::object project, normal;
    std::mutex mutex;
    std::string error;  ///< the first problem; empty while there is none

    void fail(const std::string& what) {
        std::lock_guard<std::mutex> lock(mutex);
        if (error.empty()) error = what;
    }
    // Calls `f` on points[0..count) into out (unit vectors with `unit`).
    void call(const py::object& f, const char* name, const Vec3* points, std::size_t count, Vec3* out, bool unit) {
        const Vec3 nan{std::nan(""), std::nan(""), std::nan("")};
        py::gil_scoped_acquire gil;
        try {
            py::array_t<double> in({static_cast<py::ssize_t>(count), py::ssize_t{3}});
            auto w = in.mutable_unchecked<2>();
            for (std::size_t i = 0; i < count; ++i)
                for (int c = 0; c < 3; ++c) w(static_cast<py::ssize_t>(i), c) = points[i][c];
            const py::object result = f(in);
            const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
            if (!r || r.ndim() != 2 || r.shape(0) != static_cast<py::ssize_t>(count) || r.shape(1) != 3) {
                fail(std::string(name) + " must return an (m, 3) array for m points (got " +
                     (r ? std::string(py::str(r.attr("shape"))) : std::string(py::str(py::type::of(result).attr("__name__")))) + ")");
                std::fill(out, out + count, nan);
                return;
            }
            const auto v = r.unchecked<2>();
            for (std::size_t i = 0; i < count; ++i) {
                Vec3 x{v(static_cast<py::ssize_t>(i), 0), v(static_cast<py::ssize_t>(i), 1), v(static_cast<py::ssize_t>(i), 2)};
                const double length = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
                if (!std::isfinite(length) || (unit && !(length > 0))) {
                    fail(std::string(name) + " returned " + (unit ? "a zero or non-finite normal" : "a non-finite point") +
                         " for (" + std::to_string(points[i][0]) + ", " + std::to_string(points[i][1]) + ", " +
                         std::to_string(points[i][2]) + ")");
                    x = nan;
                } else if (unit) {
                    for (double& c : x) c /= length;
                }
                out[i] = x;
            }
        } catch (py::error_already_set& e) {
            fail(std::string(name) + " raised " + e.what());
            std::fill(out, out + count, nan);
        }
    }
};

// `surface`: a CLI spec ("sphere:0,0,0,1") or a Python projector; `normal`: the projector's normals.
std::shared_ptr<PythonSurface> given_surface(const py::object& surface, const py::object& normal, OptimizeOptions& o) {
    if (surface.is_none()) {
        if (!normal.is_none()) throw py::type_error("surface_normal needs surface (a projector)");
        return nullptr;
    }
    if (py::isinstance<py::str>(surface)) {
        if (!normal.is_none()) throw py::type_error("surface_normal goes with a projector, not with a surface spec");
        o.surface = std::make_shared<const GivenSurface>(GivenSurface::parse(surface.cast<std::string>()));
        return nullptr;
    }
    if (!PyCallable_Check(surface.ptr()))
        throw py::type_error("surface must be a spec such as 'sphere:0,0,0,1' or a callable projecting an (m, 3) array of points");
    if (normal.is_none() || !PyCallable_Check(normal.ptr()))
        throw py::type_error("surface_normal must be a callable giving the unit normals at an (m, 3) array of points on the surface");
    auto state = std::make_shared<PythonSurface>();
    state->project = surface;
    state->normal = normal;
    GivenSurface s;
    s.description = "Python projector";
    // The std::functions hold the shared state, so copying them touches no Python reference count.
    s.project_many = [state](const Vec3* points, std::size_t count, Vec3* out) {
        state->call(state->project, "surface", points, count, out, false);
    };
    s.project = [state](const Vec3& x) {
        Vec3 out;
        state->call(state->project, "surface", &x, 1, &out, false);
        return out;
    };
    s.normal = [state](const Vec3& x) {
        Vec3 out;
        state->call(state->normal, "surface_normal", &x, 1, &out, true);
        return out;
    };
    o.surface = std::make_shared<const GivenSurface>(std::move(s));
    return state;
}

py::dict optimize_mesh(Mesh& mesh, const py::object& options, const py::object& fixed, const py::object& surface,
                       const py::object& surface_normal, const py::kwargs& kwargs) {
    OptimizeOptions o = resolve(options, kwargs);
    const std::shared_ptr<PythonSurface> python_surface = given_surface(surface, surface_normal, o);
    const std::vector<Vec3> input_points = python_surface ? mesh.points : std::vector<Vec3>{};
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
    if (python_surface && !python_surface->error.empty()) {
        mesh.points = input_points;  // nothing half-done stays
        throw py::value_error(python_surface->error + "; the mesh is unchanged");
    }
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

surface: the exact surface of a surface mesh, as a spec ("plane:px,py,pz,nx,ny,nz",
"sphere:cx,cy,cz,r", "cylinder:px,py,pz,ax,ay,az,r") or a projector: a callable
mapping an (m, 3) array of points to their closest points on the surface, with
surface_normal mapping points on it to unit normals. Candidates are projected a
grid level at a time (one call per level, not per candidate). A callable that
raises or returns a malformed or non-finite array stops nothing half-way: the
mesh is left unchanged and ValueError names the problem.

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
          py::arg("fixed") = py::none(), py::arg("surface") = py::none(), py::arg("surface_normal") = py::none(),
          doc.c_str());
}

}  // namespace dmo::python
