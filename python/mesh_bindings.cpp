// dmo.Mesh: a dmo::Mesh built from numpy arrays and read back as numpy arrays
// (copies: the optimiser owns its point storage, Python never aliases it).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dmo/error.hpp"
#include "dmo/mesh.hpp"

namespace dmo::python {

ElementType parse_element_type(const std::string& name) {
    for (ElementType type : kElementTypes)
        if (name == element_type_name(type)) return type;
    // meshio's and VTK's names. meshio's wedge has Gmsh's node order (its VTK
    // readers and writers reorder VTK's wedges), the order of a dmo prism.
    if (name == "vertex") return ElementType::Point;
    if (name == "tetra") return ElementType::Tetrahedron;
    if (name == "wedge") return ElementType::Prism;
    throw OptionError("unknown element type '" + name +
                      "' (point, line, triangle, quad, tetrahedron, hexahedron, prism, pyramid, "
                      "or meshio's and VTK's vertex, tetra, wedge)");
}

namespace {

std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

// Any array-like (ndarray, nested lists) as an ndarray whose dtype kind is one
// of `kinds`; anything else (strings, objects, None) is a TypeError `message`.
py::array numeric_array(const py::object& object, const std::string& kinds, const char* message) {
    py::array a = py::array::ensure(object);
    if (!a || kinds.find(a.dtype().kind()) == std::string::npos) throw py::type_error(message);
    return a;
}

// (n, 3) or (n, 2) coordinates as 3D points (z = 0 for 2D input). Non-finite
// values are rejected here, with the 0-based index Python users count in.
std::vector<Vec3> to_points(const py::object& object, int& dimension) {
    const py::array raw = numeric_array(object, "biuf", "points must be an array of numbers");
    if (raw.ndim() != 2 || (raw.shape(1) != 2 && raw.shape(1) != 3))
        throw InputError("points must have shape (n, 3) or (n, 2), got " + shape_text(raw));
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
    const auto n = static_cast<std::size_t>(a.shape(0));
    const auto cols = static_cast<std::size_t>(a.shape(1));
    const double* data = a.data();
    std::vector<Vec3> points(n, Vec3{0, 0, 0});
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < cols; ++j) {
            const double c = data[i * cols + j];
            if (!std::isfinite(c))
                throw InputError("point " + std::to_string(i) + " has a non-finite coordinate (" + std::to_string(c) + ")");
            points[i][j] = c;
        }
    dimension = static_cast<int>(cols);
    return points;
}

// The plural of a volume kind, for messages.
const char* volume_name(ElementType type) {
    switch (type) {
        case ElementType::Hexahedron: return "hexahedra";
        case ElementType::Prism: return "prisms";
        case ElementType::Pyramid: return "pyramids";
        default: return "tetrahedra";
    }
}

// The element type of a (m, k) array: named, or implied by k where that is unambiguous.
ElementType block_type(py::ssize_t k, const std::optional<std::string>& name) {
    if (name) {
        const ElementType type = parse_element_type(*name);
        if (nodes_per_element(type) != k)
            throw InputError(std::string("a ") + element_type_name(type) + " has " +
                             std::to_string(nodes_per_element(type)) + " nodes, but the elements have " +
                             std::to_string(k) + " columns");
        return type;
    }
    switch (k) {
        case 1: return ElementType::Point;
        case 2: return ElementType::Line;
        case 3: return ElementType::Triangle;
        case 4: throw InputError("elements with 4 nodes are quads or tetrahedra: pass type='quad' or type='tetrahedron'");
        case 5: return ElementType::Pyramid;
        case 6: return ElementType::Prism;
        case 8: return ElementType::Hexahedron;
        default:
            throw InputError("elements must have 1 to 6 or 8 columns (got " + std::to_string(k) +
                             "; dmo has linear elements only)");
    }
}

// A (m, k) integer array as an element block; every index must name a point.
ElementBlock to_block(const py::object& object, const std::optional<std::string>& type, std::size_t point_count) {
    const py::array raw = numeric_array(object, "iu", "elements must be an array of integers");
    if (raw.ndim() != 2) throw InputError("elements must have shape (m, k), got " + shape_text(raw));
    ElementBlock block;
    block.type = block_type(raw.shape(1), type);
    // int64 first, so that indices beyond int32 are caught rather than wrapped.
    const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
    const auto k = static_cast<std::size_t>(a.shape(1));
    const std::int64_t* data = a.data();
    block.nodes.resize(static_cast<std::size_t>(a.size()));
    for (std::size_t i = 0; i < block.nodes.size(); ++i) {
        const std::int64_t v = data[i];
        if (v < 0 || v >= static_cast<std::int64_t>(point_count))
            throw InputError(std::string(element_type_name(block.type)) + " " + std::to_string(i / k) +
                             " refers to point " + std::to_string(v) + ", but there are " +
                             std::to_string(point_count) + " points (indices are 0-based)");
        block.nodes[i] = static_cast<std::int32_t>(v);
    }
    return block;
}

// Blocks given as meshio's `cells` are: a dict {type: array}, or a list of
// (type, array) pairs (or objects with .type and .data, meshio's CellBlock).
bool is_cell_pair(const py::handle& item) {
    if (py::hasattr(item, "type") && py::hasattr(item, "data")) return true;
    return (py::isinstance<py::tuple>(item) || py::isinstance<py::list>(item)) && py::len(item) == 2 &&
           py::isinstance<py::str>(item[py::int_(0)]);
}

bool is_cell_list(const py::object& elements) {
    if (py::isinstance<py::dict>(elements)) return true;
    if (!py::isinstance<py::list>(elements) && !py::isinstance<py::tuple>(elements)) return false;
    return py::len(elements) > 0 && is_cell_pair(elements[py::int_(0)]);
}

std::vector<std::pair<std::string, py::object>> cell_pairs(const py::object& cells) {
    std::vector<std::pair<std::string, py::object>> out;
    if (py::isinstance<py::dict>(cells)) {
        for (const auto& [type, array] : cells.cast<py::dict>()) out.emplace_back(py::str(type), py::reinterpret_borrow<py::object>(array));
        return out;
    }
    for (const py::handle item : cells) {
        if (!is_cell_pair(item)) throw py::type_error("cells must all be (type, array) pairs");
        if (py::hasattr(item, "type") && py::hasattr(item, "data"))
            out.emplace_back(py::str(item.attr("type")), item.attr("data"));
        else
            out.emplace_back(py::str(item[py::int_(0)]), item[py::int_(1)]);
    }
    return out;
}

Mesh make_mesh(const py::object& points, const py::object& elements, const std::optional<std::string>& type) {
    Mesh mesh;
    mesh.points = to_points(points, mesh.dimension);
    if (is_cell_list(elements)) {
        if (type) throw py::type_error("type must be None when the elements are given as (type, array) blocks");
        std::size_t b = 0;
        for (const auto& [name, array] : cell_pairs(elements)) {
            try {
                mesh.blocks.push_back(to_block(array, name, mesh.points.size()));
            } catch (const InputError& e) {
                throw InputError("block " + std::to_string(b) + " (" + name + "): " + e.what());
            }
            if (topological_dimension(mesh.blocks.back().type) == 3 && mesh.dimension == 2)
                throw InputError(std::string(volume_name(mesh.blocks.back().type)) + " need 3D points, got (n, 2)");
            ++b;
        }
        const bool surface_or_volume = std::any_of(mesh.blocks.begin(), mesh.blocks.end(), [](const ElementBlock& block) {
            return topological_dimension(block.type) >= 2 && block.size() > 0;
        });
        if (!surface_or_volume)
            throw InputError("a mesh needs a block of triangles, quads or volume elements (got only points or lines)");
    } else {
        ElementBlock block = to_block(elements, type, mesh.points.size());
        if (topological_dimension(block.type) < 2)
            throw InputError(std::string("the elements of a mesh are triangles, quads or volume elements, not ") +
                             element_type_name(block.type) + "s (add those with add_elements)");
        if (topological_dimension(block.type) == 3 && mesh.dimension == 2)
            throw InputError(std::string(volume_name(block.type)) + " need 3D points, got (n, 2)");
        mesh.blocks.push_back(std::move(block));
    }
    validate(mesh, "mesh");
    return mesh;
}

py::array_t<double> points_array(const Mesh& mesh) {
    py::array_t<double> out({static_cast<py::ssize_t>(mesh.points.size()), py::ssize_t{3}});
    double* data = out.mutable_data();
    for (const Vec3& p : mesh.points) data = std::copy(p.begin(), p.end(), data);
    return out;
}

void set_points(Mesh& mesh, const py::object& object) {
    int dimension = 3;
    std::vector<Vec3> points = to_points(object, dimension);
    if (points.size() != mesh.points.size())
        throw InputError("the mesh has " + std::to_string(mesh.points.size()) + " points, got " +
                         std::to_string(points.size()) + " (the connectivity is fixed)");
    // A planar mesh stays 2D (written as x, y) unless points leave z = 0.
    const bool leaves_plane = std::any_of(points.begin(), points.end(), [](const Vec3& p) { return p[2] != 0; });
    if (mesh.dimension == 2 && leaves_plane) mesh.dimension = 3;
    mesh.points = std::move(points);
}

py::array_t<std::int32_t> elements_array(const Mesh& mesh, const std::optional<std::string>& type) {
    const ElementType t = type ? parse_element_type(*type) : mesh.primary_type();
    const std::vector<std::int32_t> nodes = mesh.elements_of(t);
    const auto k = static_cast<py::ssize_t>(nodes_per_element(t));
    py::array_t<std::int32_t> out({static_cast<py::ssize_t>(nodes.size()) / k, k});
    std::copy(nodes.begin(), nodes.end(), out.mutable_data());
    return out;
}

void add_elements(Mesh& mesh, const py::object& elements, const std::optional<std::string>& type) {
    ElementBlock block = to_block(elements, type, mesh.points.size());
    if (topological_dimension(block.type) == 3 && mesh.dimension == 2)
        throw InputError(std::string(volume_name(block.type)) + " need 3D points, but the mesh is 2D");
    if (block.nodes.empty()) return;
    // Cell data has a tuple per element: the new ones get 0 (integers) or NaN.
    for (DataArray& a : mesh.cell_data) {
        const std::size_t n = block.size() * static_cast<std::size_t>(a.components);
        if (is_integer(a.type)) a.integers.insert(a.integers.end(), n, 0);
        else a.reals.insert(a.reals.end(), n, std::nan(""));
    }
    mesh.blocks.push_back(std::move(block));
}

// Vertex places as a (n, 2) int32 array of (dimension, entity tag); (0, 2) when unknown.
py::array_t<std::int32_t> places_array(const Mesh& mesh) {
    py::array_t<std::int32_t> out({static_cast<py::ssize_t>(mesh.vertex_places.size()), py::ssize_t{2}});
    std::int32_t* data = out.mutable_data();
    for (const ModelPlace& p : mesh.vertex_places) *data++ = p.dim, *data++ = p.tag;
    return out;
}

void set_point_data(Mesh& mesh, const py::object& arrays) {
    mesh.point_data = to_data_arrays(arrays, mesh.points.size(), "point_data");
}

void set_cell_data(Mesh& mesh, const py::object& arrays) {
    std::size_t elements = 0;
    for (const ElementBlock& block : mesh.blocks) elements += block.size();
    mesh.cell_data = to_data_arrays(arrays, elements, "cell_data");
}

// 0-based point indices, each naming a point; `name` names the attribute in errors.
std::vector<std::int32_t> point_indices(const Mesh& mesh, const py::object& object, const char* name) {
    if (const py::array empty = py::array::ensure(object); empty && empty.ndim() == 1 && empty.size() == 0) return {};
    const py::array raw = numeric_array(object, "iu", (std::string(name) + " must be an array of point indices").c_str());
    if (raw.ndim() != 1) throw InputError(std::string(name) + " must be a 1D array, got shape " + shape_text(raw));
    const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
    std::vector<std::int32_t> out;
    out.reserve(static_cast<std::size_t>(a.size()));
    for (py::ssize_t i = 0; i < a.size(); ++i) {
        const std::int64_t v = a.data()[i];
        if (v < 0 || v >= static_cast<std::int64_t>(mesh.points.size()))
            throw InputError(std::string(name) + " refers to point " + std::to_string(v) + ", but there are " +
                             std::to_string(mesh.points.size()) + " points (indices are 0-based)");
        out.push_back(static_cast<std::int32_t>(v));
    }
    return out;
}

py::array_t<std::int32_t> int32_array(const std::vector<std::int32_t>& values) {
    py::array_t<std::int32_t> out(static_cast<py::ssize_t>(values.size()));
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
}

py::object point_ids(const Mesh& mesh) {
    if (mesh.point_ids.empty()) return py::none();
    py::array_t<std::int64_t> out(static_cast<py::ssize_t>(mesh.point_ids.size()));
    std::copy(mesh.point_ids.begin(), mesh.point_ids.end(), out.mutable_data());
    return out;
}

void set_point_ids(Mesh& mesh, const py::object& object) {
    if (object.is_none()) {
        mesh.point_ids.clear();
        return;
    }
    const py::array raw = numeric_array(object, "iu", "point_ids must be an array of integers or None");
    if (raw.ndim() != 1 || static_cast<std::size_t>(raw.shape(0)) != mesh.points.size())
        throw InputError("point_ids must have one id per point (" + std::to_string(mesh.points.size()) + ")");
    const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
    mesh.point_ids.assign(a.data(), a.data() + a.size());
}

py::dict passthrough(const Mesh& mesh) {
    py::dict out;
    for (const auto& [key, text] : mesh.passthrough) out[py::str(key)] = py::str(text);
    return out;
}

void set_passthrough(Mesh& mesh, const py::dict& sections) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [key, text] : sections) {
        if (!py::isinstance<py::str>(key) || !py::isinstance<py::str>(text))
            throw py::type_error("passthrough must be a dict {str: str}");
        out.emplace_back(py::str(key), py::str(text));
    }
    mesh.passthrough = std::move(out);
}

std::vector<std::string> element_types(const Mesh& mesh) {
    std::vector<std::string> names;
    for (const ElementBlock& block : mesh.blocks) {
        const std::string name = element_type_name(block.type);
        if (block.size() > 0 && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    return names;
}

std::string repr(const Mesh& mesh) {
    std::string s = "dmo.Mesh(" + std::to_string(mesh.points.size()) + " points";
    for (const std::string& name : element_types(mesh))
        s += ", " + std::to_string(mesh.count_of(parse_element_type(name))) + " " + name;
    return s + ", dimension " + std::to_string(mesh.dimension) + ")";
}

}  // namespace

void bind_mesh(py::module_& m) {
    py::class_<Mesh>(m, "Mesh", R"doc(A mesh: points and element blocks, in file order.

Mesh(points, elements, type=None)

points: (n, 3) or (n, 2) array of floats (2D points get z = 0).
elements: (m, k) array of 0-based point indices, or several blocks as
meshio's cells: a list of (type, array) pairs or a dict {type: array}
(`type` is then None; types may be meshio's names: vertex, tetra, wedge).
For one array, k = 3 are triangles, k = 5
pyramids, k = 6 prisms, k = 8 hexahedra, k = 4 quads or tetrahedra, which
`type` ("quad" or "tetrahedron") must then say. `type` may name any kind:
"triangle", "quad", "tetrahedron", "hexahedron", "prism", "pyramid".
Node orders are Gmsh's: a hexahedron's bottom face 0 1 2 3 and top 4 5 6 7
(4 above 0); a prism's bottom triangle 0 1 2 (counter-clockwise seen from
the top 3 4 5, 3 above 0); a pyramid's base 0 1 2 3 (counter-clockwise seen
from the apex 4). Volume elements need 3D points.
Raises ValueError (dmo.InputError) for non-finite coordinates, indices out
of range or wrong shapes, TypeError for non-numeric arrays.)doc")
        .def(py::init(&make_mesh), py::arg("points"), py::arg("elements"), py::arg("type") = py::none())
        .def_property("points", &points_array, &set_points,
                      "Point coordinates as a new (n, 3) float64 array (a copy: assign to change them; "
                      "the number of points is fixed).")
        .def("elements", &elements_array, py::arg("type") = py::none(),
             "Elements of `type` (default: the primary type; any of element_types) over all blocks in "
             "file order, as a new (m, k) int32 array of 0-based point indices (k = nodes of the kind).")
        .def("add_elements", &add_elements, py::arg("elements"), py::arg("type") = py::none(),
             "Appends a block of elements, e.g. boundary triangles or feature lines of a volume mesh, "
             "or volume elements of another kind (lower-dimensional elements are kept and act as "
             "constraints). k = 1 points, 2 lines, 3 triangles, 5 pyramids, 6 prisms, 8 hexahedra; "
             "k = 4 needs `type`.")
        .def_property_readonly("blocks", &block_views,
                               "The element blocks in file order, as dmo.Block views (type, elements, ref, entity, ids).")
        .def_property("point_data", [](const Mesh& mesh) { return data_arrays(mesh.point_data); }, &set_point_data,
                      "Point data arrays, {name: array} with one row per point, in each array's own dtype "
                      "(copies: assign a whole dict to change them; bool is kept as uint8, (n, a, b) arrays as "
                      "(n, a*b)). They are written back with the mesh; moving points does not re-interpolate them.")
        .def_property("cell_data", [](const Mesh& mesh) { return data_arrays(mesh.cell_data); }, &set_cell_data,
                      "Cell data arrays, {name: array} with one row per element over all blocks in file order "
                      "(copies: assign a whole dict to change them).")
        .def_property("point_ids", &point_ids, &set_point_ids,
                      "The file's vertex ids (Gmsh node tags) as an int64 array, or None (1..n in order).")
        .def_property(
            "required_vertices", [](const Mesh& mesh) { return int32_array(mesh.required_vertices); },
            [](Mesh& mesh, const py::object& v) { mesh.required_vertices = point_indices(mesh, v, "required_vertices"); },
            "0-based indices of the vertices that never move (Medit's RequiredVertices; written back to .mesh "
            "files). dmo.optimize's `fixed` adds to them for one call.")
        .def_property("passthrough", &passthrough, &set_passthrough,
                      "Sections a format keeps verbatim for writing back, {key: text}, e.g. "
                      "{'gmsh:PhysicalNames': '1\\n3 1 \"volume\"\\n'} (Gmsh's physical names).")
        .def_property_readonly("vertex_places", &places_array,
                               "Where each point lies on the geometric model, as read from a Gmsh 4.1 file "
                               "with $Entities: a new (n, 2) int32 array of (dimension, entity tag), dimension "
                               "0 a model point, 1 a curve, 2 a surface, 3 inside a volume; (0, 2) when the "
                               "file does not say.")
        .def_property_readonly("primary_type", [](const Mesh& mesh) { return element_type_name(mesh.primary_type()); },
                               "The first, in the order tetrahedron, hexahedron, prism, pyramid, triangle, quad, "
                               "of the highest-dimensional kinds present (optimised_types lists them all).")
        .def_property_readonly("optimised_types",
                               [](const Mesh& mesh) {
                                   const MeshFrame frame = detect_frame(mesh);
                                   std::vector<std::string> names;
                                   for (ElementType t : kElementTypes)
                                       if (frame.has(t)) names.push_back(element_type_name(t));
                                   return names;
                               },
                               "The kinds the optimiser works on together: all of the highest dimension present "
                               "(e.g. ['tetrahedron', 'prism', 'pyramid'] or ['triangle', 'quad']).")
        .def_property_readonly("element_types", &element_types, "Element types present, in file order.")
        .def_property_readonly("dimension", [](const Mesh& mesh) { return mesh.dimension; },
                               "Ambient dimension of the mesh (2 for planar x, y data).")
        .def_property_readonly("num_points", [](const Mesh& mesh) { return mesh.points.size(); })
        .def_property_readonly("num_elements",
                               [](const Mesh& mesh) { return optimised_element_count(mesh, detect_frame(mesh)); },
                               "Number of optimised elements (of every kind in optimised_types): the length of quality().")
        .def("copy", [](const Mesh& mesh) { return Mesh(mesh); }, "An independent copy (optimize works in place).")
        .def("__copy__", [](const Mesh& mesh) { return Mesh(mesh); })
        .def("__deepcopy__", [](const Mesh& mesh, const py::dict&) { return Mesh(mesh); }, py::arg("memo"))
        .def("__repr__", &repr);
}

}  // namespace dmo::python
