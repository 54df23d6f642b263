#pragma once
// Reading and writing meshes. The format comes from the file extension
// (and, for `.msh`, from the content: Gmsh or JIGSAW), or is named explicitly.
#include <string>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

enum class Format { Auto, Off, Obj, Ply, Stl, Medit, Gmsh, Jigsaw, Vtk, Vtu, TetGen };

/// Parses a format name ("off", "obj", "ply", "stl", "mesh"/"medit", "msh"/"gmsh",
/// "jigsaw", "vtk", "vtu", "node"/"tetgen"); throws OptionError on an unknown name.
Format parse_format(const std::string& name);
const char* format_name(Format format);

struct WriteOptions {
    bool binary = false;                  ///< binary variant where the format has one (PLY, STL, Gmsh, VTK)
    std::string msh_version = "4.1";      ///< Gmsh version to write: "4.1" or "2.2"
    bool compress = true;                 ///< binary VTU: zlib-compressed arrays (when dmo has zlib)
    /// Optional per-element quality written as a scalar cell array where the
    /// format carries cell data (VTK, VTU, Gmsh $ElementData): one value per
    /// element over all blocks in file order (all_element_qualities()), or one
    /// per optimised element (MeshFrame), the others then NaN.
    std::vector<double> cell_quality;
    std::string cell_quality_name = "quality";
};

/// Reads a mesh; throws InputError naming the file, line and problem.
Mesh read_mesh(const std::string& path, Format format = Format::Auto);

/// Writes a mesh atomically: to a temporary file in the same directory, then
/// renamed over `path`. On failure no partial file is left. Throws OutputError.
void write_mesh(const std::string& path, const Mesh& mesh, Format format = Format::Auto,
                const WriteOptions& options = {});

/// Writes `text` to `path` atomically (temporary file, then rename). Throws OutputError.
void write_text_atomically(const std::string& path, const std::string& text);

/// The format that write_mesh would write to `path`; an OptionError (listing the
/// supported extensions) when it has none, as write_mesh would throw.
Format output_format(const std::string& path, Format format = Format::Auto);

/// The format that read_mesh would pick for `path` (looking at the content for `.msh`).
Format detect_format(const std::string& path);

/// What writing `mesh` to `path` in `format` (Auto: from the extension)
/// leaves out: one line per data array or kept section the format cannot
/// carry, naming it and the format, e.g. "cell array 'T' (Float64, 3
/// components): off files have no place for it". Empty when nothing is lost.
std::vector<std::string> data_left_out(const Mesh& mesh, const std::string& path, Format format = Format::Auto);

}  // namespace dmo
