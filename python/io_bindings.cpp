// dmo.read and dmo.write: dmo/io.hpp with Python's error conventions (a file
// that cannot be opened is an OSError carrying errno, not a ValueError).
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "dmo/io.hpp"

namespace dmo::python {
namespace {

// Raises FileNotFoundError, PermissionError, IsADirectoryError, ... when `path`
// cannot be read. The library reports these as InputError (a bad input), but
// in Python they are OS errors that callers catch as such.
void require_readable(const std::filesystem::path& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        errno = EISDIR;
    } else if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
        std::fclose(file);
        return;
    }
    PyErr_SetFromErrnoWithFilename(PyExc_OSError, path.c_str());
    throw py::error_already_set();
}

bool is_tetgen_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".node" || ext == ".ele";
}

// TetGen meshes are two files, base.node and base.ele (as read_mesh opens them).
void require_readable(const std::filesystem::path& path, Format format) {
    if (format == Format::TetGen || (format == Format::Auto && is_tetgen_extension(path))) {
        std::filesystem::path base = path;
        if (is_tetgen_extension(base)) base.replace_extension();
        require_readable(std::filesystem::path(base.string() + ".node"));
        require_readable(std::filesystem::path(base.string() + ".ele"));
    } else {
        require_readable(path);
    }
}

Format format_or_auto(const std::optional<std::string>& format) { return format ? parse_format(*format) : Format::Auto; }

Mesh read(const std::filesystem::path& path, const std::optional<std::string>& format) {
    const Format f = format_or_auto(format);
    require_readable(path, f);
    py::gil_scoped_release release;  // big meshes take a while to parse
    return read_mesh(path.string(), f);
}

void write(const Mesh& mesh, const std::filesystem::path& path, bool binary, const std::optional<std::string>& format,
           const std::string& msh_version) {
    WriteOptions options;
    options.binary = binary;
    options.msh_version = msh_version;
    const Format f = format_or_auto(format);
    py::gil_scoped_release release;
    write_mesh(path.string(), mesh, f, options);
}

}  // namespace

void bind_io(py::module_& m) {
    m.def("read", &read, py::arg("path"), py::arg("format") = py::none(),
          R"doc(Reads a mesh file (str or os.PathLike).

The format comes from the extension (.msh is sniffed as Gmsh or JIGSAW) unless
`format` names it: off, obj, ply, stl, mesh (Medit), msh (Gmsh), jigsaw, vtk,
vtu, tetgen. Raises OSError (FileNotFoundError, ...) when the file cannot be
opened and ValueError (dmo.InputError) when its content is invalid.)doc");
    m.def("write", &write, py::arg("mesh"), py::arg("path"), py::arg("binary") = false, py::arg("format") = py::none(),
          py::arg("msh_version") = "4.1",
          R"doc(Writes a mesh atomically (a temporary file, then renamed over `path`).

binary: the binary variant where the format has one (PLY, STL, Gmsh, VTK).
format: as for read (default: from the extension). msh_version: "4.1" or "2.2".
Raises dmo.OutputError (an OSError) when the file cannot be written and
ValueError for an unknown format or a mesh the format cannot hold.)doc");
}

}  // namespace dmo::python
