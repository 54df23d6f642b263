#pragma once
// One reader and one writer per format. Readers get the whole file content
// (`data`) and the path for error messages; writers stream to `out`.
#include <ostream>
#include <string>

#include "dmo/io.hpp"
#include "dmo/mesh.hpp"

namespace dmo::io {

Mesh read_off(const std::string& data, const std::string& path);
Mesh read_obj(const std::string& data, const std::string& path);
Mesh read_ply(const std::string& data, const std::string& path);
Mesh read_stl(const std::string& data, const std::string& path);
Mesh read_medit(const std::string& data, const std::string& path);
Mesh read_gmsh(const std::string& data, const std::string& path);
Mesh read_jigsaw(const std::string& data, const std::string& path);
Mesh read_vtk(const std::string& data, const std::string& path);
Mesh read_vtu(const std::string& data, const std::string& path);
/// `path` is the .node file; the .ele file beside it is read too.
Mesh read_tetgen(const std::string& node_data, const std::string& ele_data, const std::string& path);

void write_off(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_obj(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_ply(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_stl(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_medit(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_gmsh(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_vtk(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
void write_vtu(std::ostream& out, const Mesh& mesh, const WriteOptions& options);
/// Writes the .node part to `node_out` and the .ele part to `ele_out`.
void write_tetgen(std::ostream& node_out, std::ostream& ele_out, const Mesh& mesh, const WriteOptions& options);

}  // namespace dmo::io
