// Mesh::point_data / cell_data as {name: numpy array} and back, in the
// array's own dtype both ways (an int32 array stays int32, float32 stays
// float32), so that data passes through Python bit for bit.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dmo/error.hpp"

namespace dmo::python {
namespace {

// The value type of a numpy dtype; bool is stored as UInt8 (the mesh model
// has no boolean type). Other kinds (complex, strings, objects) are refused.
ValueType value_type(const py::dtype& dtype, const std::string& what) {
    const char kind = dtype.kind();
    const auto size = dtype.itemsize();
    if (kind == 'b') return ValueType::UInt8;
    if (kind == 'i' || kind == 'u') {
        const bool u = kind == 'u';
        switch (size) {
            case 1: return u ? ValueType::UInt8 : ValueType::Int8;
            case 2: return u ? ValueType::UInt16 : ValueType::Int16;
            case 4: return u ? ValueType::UInt32 : ValueType::Int32;
            case 8: return u ? ValueType::UInt64 : ValueType::Int64;
            default: break;
        }
    } else if (kind == 'f' && (size == 4 || size == 8)) {
        return size == 4 ? ValueType::Float32 : ValueType::Float64;
    }
    throw py::type_error(what + " must hold integers, booleans, float32 or float64 values (got dtype " +
                         std::string(py::str(static_cast<const py::handle&>(dtype))) + ")");
}

py::dtype numpy_dtype(ValueType type) {
    switch (type) {
        case ValueType::Int8: return py::dtype::of<std::int8_t>();
        case ValueType::UInt8: return py::dtype::of<std::uint8_t>();
        case ValueType::Int16: return py::dtype::of<std::int16_t>();
        case ValueType::UInt16: return py::dtype::of<std::uint16_t>();
        case ValueType::Int32: return py::dtype::of<std::int32_t>();
        case ValueType::UInt32: return py::dtype::of<std::uint32_t>();
        case ValueType::Int64: return py::dtype::of<std::int64_t>();
        case ValueType::UInt64: return py::dtype::of<std::uint64_t>();
        case ValueType::Float32: return py::dtype::of<float>();
        case ValueType::Float64: break;
    }
    return py::dtype::of<double>();
}

// The values as a new array of `shape` in `dtype`; astype converts each value
// exactly (the values were read as that type, so every one fits).
template <typename T>
py::object as_numpy(const std::vector<T>& values, const std::vector<py::ssize_t>& shape, const py::dtype& dtype) {
    py::array_t<T> all(shape);
    std::copy(values.begin(), values.end(), all.mutable_data());
    return all.attr("astype")(dtype);
}

}  // namespace

py::dict data_arrays(const std::vector<DataArray>& arrays) {
    py::dict out;
    for (const DataArray& a : arrays) {
        const auto k = static_cast<py::ssize_t>(a.components);
        const auto n = static_cast<py::ssize_t>(a.tuples());
        std::vector<py::ssize_t> shape = k == 1 ? std::vector<py::ssize_t>{n} : std::vector<py::ssize_t>{n, k};
        const py::dtype dtype = numpy_dtype(a.type);
        py::object values;
        if (a.type == ValueType::UInt64)  // the model keeps UInt64 bits wrapped into int64: unwrap them
            values = as_numpy(std::vector<std::uint64_t>(a.integers.begin(), a.integers.end()), shape, dtype);
        else if (is_integer(a.type))
            values = as_numpy(a.integers, shape, dtype);
        else
            values = as_numpy(a.reals, shape, dtype);
        out[py::str(a.name)] = values;
    }
    return out;
}

std::vector<DataArray> to_data_arrays(const py::object& object, std::size_t tuples, const char* kind) {
    if (!py::isinstance<py::dict>(object))
        throw py::type_error(std::string(kind) + " must be a dict {name: array}");
    std::vector<DataArray> out;
    for (const auto& [key, value] : object.cast<py::dict>()) {
        if (!py::isinstance<py::str>(key)) throw py::type_error(std::string(kind) + " names must be strings");
        DataArray a;
        a.name = py::str(key);
        const std::string what = std::string(kind) + " array '" + a.name + "'";
        const py::array raw = py::array::ensure(value);
        if (!raw) throw py::type_error(what + " must be an array");
        a.type = value_type(raw.dtype(), what);
        if (raw.ndim() < 1 || static_cast<std::size_t>(raw.shape(0)) != tuples)
            throw InputError(what + " must have " + std::to_string(tuples) + " rows (one per " +
                             (std::string(kind) == "point_data" ? "point" : "element") + ")");
        // (n,) is one component; (n, k, ...) has k x ... components per tuple.
        py::ssize_t components = 1;
        for (py::ssize_t d = 1; d < raw.ndim(); ++d) components *= raw.shape(d);
        if (components < 1) throw InputError(what + " has no values per row");
        a.components = static_cast<int>(components);
        if (a.type == ValueType::UInt64) {
            const auto v = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
            a.integers.assign(v.data(), v.data() + v.size());  // wraps above INT64_MAX, as the model keeps them
        } else if (is_integer(a.type)) {
            const auto v = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
            a.integers.assign(v.data(), v.data() + v.size());
        } else {
            const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
            a.reals.assign(v.data(), v.data() + v.size());
        }
        out.push_back(std::move(a));
    }
    return out;
}

}  // namespace dmo::python
