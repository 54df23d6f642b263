#pragma once
// Pieces of the `dmo` Python module, one file each; dmo_python.cpp puts them
// together. Errors raised here are dmo::InputError / dmo::OptionError, so that
// Python sees the same exception types as for errors from the library.
#include <string>

#include <pybind11/pybind11.h>

#include "dmo/mesh.hpp"
#include "dmo/optimize.hpp"

namespace dmo::python {

namespace py = pybind11;

void bind_mesh(py::module_& m);      // dmo.Mesh (mesh_bindings.cpp)
void bind_io(py::module_& m);        // dmo.read, dmo.write (io_bindings.cpp)
void bind_quality(py::module_& m);   // dmo.quality, dmo.quality_stats (quality_bindings.cpp)
void bind_options(py::module_& m);   // dmo.OptimizeOptions (options_bindings.cpp)
void bind_optimize(py::module_& m);  // dmo.optimize (optimize_bindings.cpp)

/// Parses an element type name ("point", "line", "triangle", "quad",
/// "tetrahedron"); throws OptionError naming the valid ones.
ElementType parse_element_type(const std::string& name);

/// `base` with the options named in `values` set as attributes of
/// dmo.OptimizeOptions would be; an unknown name is a TypeError.
OptimizeOptions with_options(const OptimizeOptions& base, const py::dict& values);

/// The keyword arguments of dmo.optimize, for its docstring: one paragraph each, from the option table.
std::string options_doc();

}  // namespace dmo::python
