// dmo.quality and dmo.quality_stats: per-element qualities of the optimised
// elements, every kind of the highest dimension (dmo/quality.hpp), and their summary.
#include <algorithm>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/metrics.hpp"
#include "dmo/quality.hpp"

namespace dmo::python {
namespace {

// The library's kernels assume a measurable element type and a metric defined
// for it; checked here so that Python gets an error instead of a meaningless value.
std::vector<double> qualities(const Mesh& mesh, const std::string& name) {
    const Metric metric = parse_metric(name);
    const MeshFrame frame = detect_frame(mesh);
    if (frame.dimension < 2)
        throw InputError(std::string("no 2D or volume elements to measure (only ") + element_type_name(frame.type) +
                         " elements)");
    require_metric_defined(metric, frame);
    py::gil_scoped_release release;
    return element_qualities(mesh, metric);
}

py::array_t<double> quality(const Mesh& mesh, const std::string& metric) {
    const std::vector<double> q = qualities(mesh, metric);
    py::array_t<double> out(static_cast<py::ssize_t>(q.size()));
    std::copy(q.begin(), q.end(), out.mutable_data());
    return out;
}

py::dict quality_stats(const Mesh& mesh, const std::string& metric, int bins) {
    if (bins < 1) throw OptionError("bins must be at least 1 (got " + std::to_string(bins) + ")");
    return stats_dict(summarize(qualities(mesh, metric), bins));
}

}  // namespace

py::dict stats_dict(const QualityStats& s) {
    py::dict percentiles;
    for (const auto& [p, value] : s.percentiles) percentiles[py::int_(p)] = value;
    py::list histogram;
    for (std::size_t count : s.histogram) histogram.append(count);
    py::dict out;
    out["count"] = s.count;
    out["min"] = s.min;
    out["max"] = s.max;
    out["mean"] = s.mean;
    out["inverted"] = s.inverted;
    out["percentiles"] = percentiles;
    out["histogram"] = histogram;
    return out;
}

void bind_quality(py::module_& m) {
    m.def("quality", &quality, py::arg("mesh"), py::arg("metric") = "mean_ratio",
          R"doc(Quality of every element of the primary type, in file order, as a float64 array.

metric: one of dmo.METRICS. Values are signed: 1 for the ideal element,
<= 0 for inverted or degenerate ones. Surface triangles are measured along
their own normal.)doc");
    m.def("quality_stats", &quality_stats, py::arg("mesh"), py::arg("metric") = "mean_ratio", py::arg("bins") = 10,
          R"doc(Summary of dmo.quality(mesh, metric) as a dict: count, min, max, mean,
inverted (elements <= 0), percentiles ({1: q, 5: q, ..., 99: q}, nearest rank)
and histogram (`bins` equal bins over [0, 1]; values <= 0 in the first, >= 1
in the last).)doc");
}

}  // namespace dmo::python
