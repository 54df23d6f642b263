// dmo.Block: one element block of a dmo.Mesh, seen through the mesh (it
// holds the Python mesh object, so it stays valid while blocks are added).
// Its tags and ids are read and written; its connectivity is read only.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/mesh.hpp"

namespace dmo::python {
namespace {

struct BlockView {
    py::object mesh;  // the dmo.Mesh
    std::size_t index = 0;

    ElementBlock& block() const {
        Mesh& m = mesh.cast<Mesh&>();
        if (index >= m.blocks.size()) throw py::index_error("the block no longer exists");
        return m.blocks[index];
    }
};

template <typename T>
py::object optional_array(const std::vector<T>& values) {
    if (values.empty()) return py::none();
    py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
}

// One integer per element of `block`, or None to clear; `name` names the
// attribute in errors. Values must fit T.
template <typename T>
std::vector<T> per_element(const ElementBlock& block, const py::object& object, const char* name) {
    if (object.is_none()) return {};
    const py::array raw = py::array::ensure(object);
    if (!raw || (raw.dtype().kind() != 'i' && raw.dtype().kind() != 'u'))
        throw py::type_error(std::string(name) + " must be an array of integers or None");
    if (raw.ndim() != 1 || static_cast<std::size_t>(raw.shape(0)) != block.size())
        throw InputError(std::string(name) + " must have one value per element of the block (" +
                         std::to_string(block.size()) + ")");
    if (raw.dtype().kind() == 'u' && raw.dtype().itemsize() == 8) {
        const auto big = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
        for (py::ssize_t i = 0; i < big.size(); ++i)
            if (big.data()[i] > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
                throw InputError(std::string(name) + " value " + std::to_string(big.data()[i]) + " (element " +
                                 std::to_string(i) + ") is out of range");
    }
    const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
    std::vector<T> out(block.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const std::int64_t v = a.data()[i];
        if (v < std::numeric_limits<T>::min() || v > std::numeric_limits<T>::max())
            throw InputError(std::string(name) + " value " + std::to_string(v) + " (element " + std::to_string(i) +
                             ") does not fit " + (sizeof(T) == 4 ? "int32" : "int64"));
        out[i] = static_cast<T>(v);
    }
    return out;
}

py::array_t<std::int32_t> block_elements(const BlockView& view) {
    const ElementBlock& b = view.block();
    const auto k = static_cast<py::ssize_t>(nodes_per_element(b.type));
    py::array_t<std::int32_t> out({static_cast<py::ssize_t>(b.size()), k});
    std::copy(b.nodes.begin(), b.nodes.end(), out.mutable_data());
    return out;
}

std::string repr(const BlockView& view) {
    const ElementBlock& b = view.block();
    std::string s = "dmo.Block(" + std::to_string(b.size()) + " " + element_type_name(b.type);
    if (!b.ref.empty()) s += ", ref";
    if (!b.entity.empty()) s += ", entity";
    if (!b.ids.empty()) s += ", ids";
    return s + ")";
}

}  // namespace

py::list block_views(const py::object& mesh) {
    py::list out;
    const std::size_t n = mesh.cast<const Mesh&>().blocks.size();
    for (std::size_t i = 0; i < n; ++i) out.append(py::cast(BlockView{mesh, i}));
    return out;
}

void bind_block(py::module_& m) {
    py::class_<BlockView>(m, "Block", R"doc(One element block of a dmo.Mesh (Mesh.blocks), in file order.

A view of the mesh: reading gives copies, assigning ref, entity or ids
changes the mesh. The connectivity (elements) is read only.)doc")
        .def_property_readonly("type", [](const BlockView& v) { return element_type_name(v.block().type); },
                               "Element type name (\"triangle\", \"tetrahedron\", \"prism\", ...).")
        .def_property_readonly("elements", &block_elements,
                               "The block's elements as a new (m, k) int32 array of 0-based point indices.")
        .def_property(
            "ref", [](const BlockView& v) { return optional_array(v.block().ref); },
            [](const BlockView& v, const py::object& values) {
                v.block().ref = per_element<std::int32_t>(v.block(), values, "ref");
            },
            "Per-element reference / physical tag (Gmsh physical, Medit ref, VTK CellEntityIds) as an int32 "
            "array, or None when the block has none; assign an array of one int32 per element, or None.")
        .def_property(
            "entity", [](const BlockView& v) { return optional_array(v.block().entity); },
            [](const BlockView& v, const py::object& values) {
                v.block().entity = per_element<std::int32_t>(v.block(), values, "entity");
            },
            "Per-element geometric entity tag (Gmsh elementary tag) as an int32 array, or None.")
        .def_property(
            "ids", [](const BlockView& v) { return optional_array(v.block().ids); },
            [](const BlockView& v, const py::object& values) {
                v.block().ids = per_element<std::int64_t>(v.block(), values, "ids");
            },
            "The file's element ids (Gmsh element tags) as an int64 array, or None (1..n in file order).")
        .def("__len__", [](const BlockView& v) { return v.block().size(); })
        .def("__repr__", &repr);
}

}  // namespace dmo::python
