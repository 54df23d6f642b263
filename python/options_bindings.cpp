// dmo.OptimizeOptions: the Python entries of the option table (dmo/options.hpp)
// as attributes (enums as their names), keyword construction, the Python
// progress callback, and the table itself as dmo.OPTIONS.
#include <algorithm>
#include <deque>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/option_fields.hpp"
#include "dmo/optimize.hpp"

namespace dmo::python {
namespace {

using Options = OptimizeOptions;

// Every name settable from Python, in the table's order: keyword arguments are
// checked against it (an unknown name is a TypeError, as for any Python call).
std::vector<std::string>& option_names() {
    static std::vector<std::string> names;
    return names;
}

// An entry's docstring: its help, default and range.
std::string doc(const OptionSpec& spec) {
    switch (spec.type) {
        case OptionType::Text: return std::string(spec.help) + ".";
        case OptionType::Flag: return std::string(spec.help) + (spec.value != 0 ? " (default True)." : " (default False).");
        case OptionType::Integer:
        case OptionType::Real: break;
    }
    return option_help(spec) + "; within [" + format_option_value(spec.lo) + ", " + format_option_value(spec.hi) + "].";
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

// "an int", "a float", "a bool" or "a str": what option `name` takes, from the table.
std::string expected_type(const std::string& name) {
    for (const OptionSpec& spec : kOptions)
        if (spec.name == name) switch (spec.type) {
                case OptionType::Integer: return "an int";
                case OptionType::Real: return "a float";
                case OptionType::Flag: return "a bool";
                case OptionType::Text: return "a str";
            }
    return "?";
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
    for (const OptionSpec& spec : kOptions) {
        if (!spec.python) continue;
        const std::string name(spec.name);
        static std::deque<std::string> docs;  // docstrings outlive the bindings (a deque keeps them in place)
        const char* text = docs.emplace_back(doc(spec)).c_str();
        if (spec.name == "metric")
            cls.def_property(
                "metric", [](const Options& o) { return metric_name(o.metric); },
                [](Options& o, const std::string& value) { o.metric = parse_metric(value); }, text);
        else if (spec.name == "boundary")
            cls.def_property(
                "boundary", [](const Options& o) { return boundary_name(o.boundary); },
                [](Options& o, const std::string& value) { o.boundary = parse_boundary(value); }, text);
        else if (const OptionMember* member = option_member(spec))
            std::visit([&](auto m) { cls.def_readwrite(name.c_str(), m, text); }, *member);
        else
            throw std::logic_error("option " + name + " has no Python binding");
        option_names().push_back(name);
    }
    cls.def_property("progress", &get_progress, &set_progress,
                     "None, or callable(sweep, min_quality, mean_quality) called after every sweep; "
                     "an exception it raises stops optimize and leaves the mesh unchanged.");
    option_names().emplace_back("progress");
}

}  // namespace

py::dict options_dict(const OptimizeOptions& options) { return to_dict(py::cast(options)); }

std::string options_doc() {
    std::string s = "Keyword arguments (the fields of dmo.OptimizeOptions; dmo.OPTIONS describes them):";
    for (const OptionSpec& spec : kOptions)
        if (spec.python) s += "\n\n" + std::string(spec.name) + ": " + doc(spec);
    return s + "\n\nprogress: None, or callable(sweep, min_quality, mean_quality) called after every sweep.";
}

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
        try {
            py::setattr(target, key, value);
        } catch (py::error_already_set& e) {
            // pybind11's "incompatible function arguments" does not say which option.
            if (!e.matches(PyExc_TypeError) || name == "progress") throw;
            throw py::type_error("option '" + name + "' must be " + expected_type(name) + ", got " +
                                 std::string(py::str(py::type::of(value).attr("__name__"))) + " " +
                                 std::string(py::repr(value)));
        }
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
    // The table, for callers and tests: name, report key, command-line flag, type, default, range, help.
    // `python`: a keyword of dmo.optimize (the given surface is not).
    py::list table;
    for (const OptionSpec& spec : kOptions) {
        py::dict d;
        d["name"] = std::string(spec.name);
        d["key"] = std::string(spec.key);
        d["flag"] = spec.flag.empty() ? py::object(py::none()) : py::object(py::str(std::string(spec.flag)));
        d["python"] = spec.python;
        switch (spec.type) {
            case OptionType::Integer:
                d["type"] = "int", d["default"] = static_cast<int>(spec.value), d["min"] = static_cast<int>(spec.lo),
                d["max"] = static_cast<int>(spec.hi);
                break;
            case OptionType::Real: d["type"] = "float", d["default"] = spec.value, d["min"] = spec.lo, d["max"] = spec.hi; break;
            case OptionType::Flag: d["type"] = "bool", d["default"] = spec.value != 0; break;
            case OptionType::Text: d["type"] = "str", d["default"] = std::string(spec.text); break;
        }
        d["help"] = std::string(spec.help);
        // What `dmo optimize --help` says of its flag.
        d["cli_help"] = spec.flag.empty() ? py::object(py::none())
                        : spec.type == OptionType::Flag ? py::object(py::str(std::string(spec.flag_help)))
                                                         : py::object(py::str(option_help(spec)));
        table.append(d);
    }
    m.attr("OPTIONS") = py::tuple(table);
}

}  // namespace dmo::python
