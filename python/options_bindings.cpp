// dmo.OptimizeOptions: the plain-value fields of dmo::OptimizeOptions (enums as
// their names), keyword construction, and the Python progress callback.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/optimize.hpp"

namespace dmo::python {
namespace {

using Options = OptimizeOptions;

// Every name settable from Python, in declaration order: keyword arguments are
// checked against it (an unknown name is a TypeError, as for any Python call).
std::vector<std::string>& option_names() {
    static std::vector<std::string> names;
    return names;
}

template <class T>
void field(py::class_<Options>& cls, const char* name, T Options::*member, const char* doc) {
    cls.def_readwrite(name, member, doc);
    option_names().emplace_back(name);
}

// A Python callable as OptimizeOptions::progress. The library calls it between
// sweeps with the GIL released, so the call takes the GIL; the callable is held
// through a shared_ptr so that the library may copy the std::function without
// the GIL, and released under the GIL by the last copy.
struct PythonProgress {
    std::shared_ptr<py::object> callback;
    void operator()(int sweep, double min_quality, double mean_quality) const {
        py::gil_scoped_acquire gil;
        (*callback)(sweep, min_quality, mean_quality);
    }
};

py::object get_progress(const Options& o) {
    if (const auto* p = o.progress.target<PythonProgress>()) return *p->callback;
    return py::none();
}

void set_progress(Options& o, const py::object& callback) {
    if (callback.is_none()) {
        o.progress = {};
        return;
    }
    if (!PyCallable_Check(callback.ptr())) throw py::type_error("progress must be callable(sweep, min, mean) or None");
    o.progress = PythonProgress{std::shared_ptr<py::object>(new py::object(callback), [](py::object* held) {
        py::gil_scoped_acquire gil;
        delete held;
    })};
}

const char* boundary_name(BoundaryMode mode) { return mode == BoundaryMode::Fixed ? "fixed" : "slide"; }

BoundaryMode parse_boundary(const std::string& name) {
    if (name == "fixed") return BoundaryMode::Fixed;
    if (name == "slide") return BoundaryMode::Slide;
    throw OptionError("boundary must be 'slide' or 'fixed' (got '" + name + "')");
}

std::string joined_names() {
    std::string s;
    for (const std::string& name : option_names()) s += (s.empty() ? "" : ", ") + name;
    return s;
}

py::dict to_dict(const py::object& self) {
    py::dict out;
    for (const std::string& name : option_names())
        if (name != "progress") out[py::str(name)] = self.attr(name.c_str());
    return out;
}

std::string repr(const py::object& self) {
    std::string s;
    for (const auto& [name, value] : to_dict(self))
        s += (s.empty() ? "" : ", ") + std::string(py::str(name)) + "=" + std::string(py::repr(value));
    return "dmo.OptimizeOptions(" + s + ")";
}

void bind_fields(py::class_<Options>& cls) {
    cls.def_property(
        "metric", [](const Options& o) { return metric_name(o.metric); },
        [](Options& o, const std::string& name) { o.metric = parse_metric(name); },
        "Quality metric whose minimum is maximised: one of dmo.METRICS (default 'mean_ratio').");
    option_names().emplace_back("metric");
    field(cls, "grid", &Options::grid, "Candidates per axis, 3..64 (default 8).");
    field(cls, "depth", &Options::depth, "Grid shrinks per vertex update: depth + 1 grid levels (default 3).");
    field(cls, "initial_scale", &Options::initial_scale,
          "Initial grid half-extent as a fraction of the one-ring extent (default 0.5).");
    field(cls, "max_recenters", &Options::max_recenters, "Bound on border re-centrings per vertex update (default 4).");
    field(cls, "max_iterations", &Options::max_iterations, "Cap on sweeps over the mesh (default 100).");
    field(cls, "tolerance", &Options::tolerance,
          "Stop when no vertex moved more than this times its local edge length, or when for stall_sweeps "
          "sweeps the minimum did not rise and the mean rose by less (default 1e-4).");
    field(cls, "stall_sweeps", &Options::stall_sweeps, "Sweeps without gain before stopping (default 3).");
    field(cls, "min_improvement", &Options::min_improvement,
          "A vertex moves only if its quality rises by more than this; 0 = any strict improvement (default 0).");
    field(cls, "focus", &Options::focus,
          "After the first sweep only vertices below the current minimum + focus are optimised; "
          "<= 0: every vertex every sweep (default 0.1).");
    cls.def_property(
        "boundary", [](const Options& o) { return boundary_name(o.boundary); },
        [](Options& o, const std::string& name) { o.boundary = parse_boundary(name); },
        "'slide' (default): boundary vertices move along the boundary / estimated surface, corners stay; "
        "'fixed': boundary vertices never move.");
    option_names().emplace_back("boundary");
    field(cls, "surface_tolerance", &Options::surface_tolerance,
          "Surface meshes: allowed distance from the input surface, fraction of the local edge length (default 0.15; both ways, densely measured).");
    field(cls, "surface_tolerance_diagonal", &Options::surface_tolerance_diagonal,
          "... and fraction of the bounding-box diagonal (default 1.5e-3).");
    field(cls, "boundary_tolerance", &Options::boundary_tolerance,
          "Tet meshes with sliding boundaries: the same bound for the boundary surface (default 0.6).");
    field(cls, "boundary_tolerance_diagonal", &Options::boundary_tolerance_diagonal,
          "... and fraction of the bounding-box diagonal (default 3e-3).");
    field(cls, "boundary_offset", &Options::boundary_offset,
          "Tet boundaries: also search along the surface normal within the boundary tolerance; "
          "False keeps flat faces exactly flat (default True).");
    field(cls, "feature_angle", &Options::feature_angle,
          "Degrees: dihedral (planar: turning) angle above which an edge is a feature (default 40).");
    field(cls, "min_feature_edges", &Options::min_feature_edges,
          "Shorter, not sharp groups of detected feature edges are treated as noise (default 40).");
    field(cls, "threads", &Options::threads,
          "Worker threads; 0 = all hardware threads (default 0). Results do not depend on it.");
    field(cls, "fast_path", &Options::fast_path, "Algebraic mean-ratio kernels where they apply (default True).");
    field(cls, "active_set", &Options::active_set,
          "Re-optimise only vertices whose one-ring moved; exact (default True).");
    cls.def_property("progress", &get_progress, &set_progress,
                     "None, or callable(sweep, min_quality, mean_quality) called after every sweep; "
                     "an exception it raises stops optimize and leaves the mesh unchanged.");
    option_names().emplace_back("progress");
}

}  // namespace

OptimizeOptions with_options(const OptimizeOptions& base, const py::dict& values) {
    if (values.empty()) return base;
    // Set on a Python copy, so that each value goes through its attribute's
    // setter: the same type checks and name parsing as `options.x = value`.
    py::object target = py::cast(base);
    for (const auto& [key, value] : values) {
        const std::string name = py::str(key);
        const auto& names = option_names();
        if (std::find(names.begin(), names.end(), name) == names.end())
            throw py::type_error("unknown option '" + name + "' (options: " + joined_names() + ")");
        py::setattr(target, key, value);
    }
    return target.cast<OptimizeOptions>();
}

void bind_options(py::module_& m) {
    py::class_<Options> cls(m, "OptimizeOptions", R"doc(Options of dmo.optimize, with the library's defaults.

OptimizeOptions(**values), e.g. OptimizeOptions(boundary="fixed", grid=10).
An unknown name is a TypeError; a value of the wrong type is a TypeError; an
invalid value (grid=1, metric="x") is a ValueError (dmo.OptionError), raised
by optimize at the latest.)doc");
    cls.def(py::init([](const py::kwargs& values) { return with_options(Options{}, values); }))
        .def("to_dict", &to_dict, "The option values as a dict (without progress).")
        .def("copy", [](const Options& o) { return Options(o); })
        .def("__copy__", [](const Options& o) { return Options(o); })
        .def("__repr__", &repr);
    bind_fields(cls);
}

}  // namespace dmo::python
