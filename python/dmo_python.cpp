// The `dmo` Python module: exception types, version, and the bindings of
// the other files of this folder.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/metrics.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_dmo, m) {
    m.doc() = R"doc(Discrete Mesh Optimization: improves the worst elements of triangle, quad
and tetrahedral meshes by moving vertices only (connectivity, vertex ids,
element order and tags are kept). The minimum element quality never
decreases and no element is inverted.

Example::

    import numpy as np, dmo
    mesh = dmo.read("in.msh")
    report = dmo.optimize(mesh, boundary="fixed")   # moves mesh.points in place
    print(report["stop_reason"], dmo.quality(mesh).min())
    dmo.write(mesh, "out.msh")

Errors: dmo.InputError and dmo.OptionError (both ValueError) for bad meshes
and options, dmo.OutputError (an OSError) when a file cannot be written,
OSError (e.g. FileNotFoundError) when one cannot be read, TypeError for
arguments of the wrong type or unknown option names.)doc";

    // Registered before the bindings so that every function translates them.
    // Both input and option errors are bad values given by the caller: ValueError.
    py::register_exception<dmo::InputError>(m, "InputError", PyExc_ValueError)
        .attr("__doc__") = "Malformed or unsupported mesh (bad file, NaN coordinate, index out of range, ...).";
    py::register_exception<dmo::OptionError>(m, "OptionError", PyExc_ValueError)
        .attr("__doc__") = "Invalid option name or value for the library (metric, format, grid, ...).";
    py::register_exception<dmo::OutputError>(m, "OutputError", PyExc_OSError)
        .attr("__doc__") = "A mesh file could not be written (missing directory, permissions, disk full).";

    m.attr("__version__") = DMO_VERSION;
    py::tuple metrics(5);
    const dmo::Metric all[] = {dmo::Metric::MeanRatio, dmo::Metric::MinAngle, dmo::Metric::RadiusRatio,
                               dmo::Metric::Condition, dmo::Metric::ScaledJacobian};
    for (std::size_t i = 0; i < 5; ++i) metrics[i] = dmo::metric_name(all[i]);
    m.attr("METRICS") = metrics;

    dmo::python::bind_block(m);
    dmo::python::bind_mesh(m);
    dmo::python::bind_io(m);
    dmo::python::bind_quality(m);
    dmo::python::bind_options(m);
    dmo::python::bind_optimize(m);
}
