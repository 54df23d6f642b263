#pragma once
// Pieces of the `dmo` Python module, one file each; dmo_python.cpp puts them
// together. Errors raised here are dmo::InputError / dmo::OptionError, so that
// Python sees the same exception types as for errors from the library.
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "dmo/geometry_change.hpp"
#include "dmo/mesh.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"

namespace dmo::python {

namespace py = pybind11;

void bind_block(py::module_& m);     // dmo.Block (block_bindings.cpp)
void bind_mesh(py::module_& m);      // dmo.Mesh (mesh_bindings.cpp)
void bind_io(py::module_& m);        // dmo.read, dmo.write (io_bindings.cpp)
void bind_quality(py::module_& m);   // dmo.quality, dmo.quality_stats (quality_bindings.cpp)
void bind_options(py::module_& m);   // dmo.OptimizeOptions (options_bindings.cpp)
void bind_optimize(py::module_& m);  // dmo.optimize (optimize_bindings.cpp)

/// Parses an element type name ("point", "line", "triangle", "quad",
/// "tetrahedron", ..., or meshio's "vertex", "tetra", "wedge"); throws
/// OptionError naming the valid ones.
ElementType parse_element_type(const std::string& name);

/// The blocks of the dmo.Mesh `mesh` as dmo.Block views (block_bindings.cpp).
py::list block_views(const py::object& mesh);

/// Data arrays as {name: array} in their own dtypes (copies), and back:
/// `tuples` rows each; `kind` ("point_data", "cell_data") names them in errors
/// (data_arrays.cpp).
py::dict data_arrays(const std::vector<DataArray>& arrays);
std::vector<DataArray> to_data_arrays(const py::object& arrays, std::size_t tuples, const char* kind);

/// Quality statistics as dmo.quality_stats returns them (quality_bindings.cpp).
py::dict stats_dict(const QualityStats& stats);

/// What dmo.optimize measures around the library's optimize (report_dict.cpp).
struct OptimizeRun {
    OptimizeReport report;
    QualityStats before, after;              ///< of the optimised elements, 10 histogram bins
    std::vector<std::int64_t> remaining_ids;  ///< file ids of the elements inverted in the output
    GeometryChange geometry;
};
/// Optimises `mesh` (without needing the GIL) and measures the change.
OptimizeRun run_optimize(Mesh& mesh, const MeshFrame& frame, const OptimizeOptions& options);
/// The report dict of dmo.optimize.
py::dict report_dict(const Mesh& mesh, const MeshFrame& frame, const OptimizeOptions& options, const OptimizeRun& run);

/// The option values as OptimizeOptions.to_dict gives them.
py::dict options_dict(const OptimizeOptions& options);

/// `base` with the options named in `values` set as attributes of
/// dmo.OptimizeOptions would be; an unknown name is a TypeError.
OptimizeOptions with_options(const OptimizeOptions& base, const py::dict& values);

/// The keyword arguments of dmo.optimize, for its docstring: one paragraph each, from the option table.
std::string options_doc();

}  // namespace dmo::python
