// Format dispatch, content sniffing for shared extensions, and atomic output.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "dmo/error.hpp"
#include "dmo/io.hpp"
#include "io/formats.hpp"

namespace dmo {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string extension(const std::string& path) { return lower(std::filesystem::path(path).extension().string()); }

// The most a stream that is not a regular file (a pipe) may hold: a device
// such as /dev/zero would otherwise be read until memory runs out.
constexpr std::uintmax_t kMaxStreamBytes = std::uintmax_t{4} << 30;

std::string slurp(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(status)) throw InputError(path + ": is a directory, not a mesh file");
    if (std::filesystem::is_character_file(status) || std::filesystem::is_block_file(status) ||
        std::filesystem::is_socket(status))
        throw InputError(path + ": is a device or socket, not a mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    // A regular file is read into a buffer of its size in one go (a stream
    // copy grows by doubling and copies once more at the end); anything else
    // (a pipe) through the stream.
    const auto size = std::filesystem::is_regular_file(path, ec) ? std::filesystem::file_size(path, ec) : std::uintmax_t{0};
    if (!ec && size > 0) {
        std::string data(static_cast<std::size_t>(size), '\0');
        in.read(data.data(), static_cast<std::streamsize>(data.size()));
        data.resize(static_cast<std::size_t>(in.gcount()));
        if (in.bad()) throw InputError(path + ": read error");
        if (in.peek() == std::char_traits<char>::eof()) return data;  // the whole file (it did not grow meanwhile)
        in.clear();
        std::ostringstream rest;
        rest << in.rdbuf();
        return data + rest.str();
    }
    std::string data;
    std::array<char, 1 << 16> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
        data.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (data.size() > kMaxStreamBytes)
            throw InputError(path + ": a stream of more than 4 GiB (the limit for input that is not a regular file)");
    }
    if (in.bad()) throw InputError(path + ": read error");
    return data;
}

// JIGSAW .msh files start with "# ..." comments and "MSHID=", Gmsh ones with "$MeshFormat".
bool looks_like_jigsaw(const std::string& data) {
    const std::size_t gmsh = data.find("$MeshFormat");
    const std::size_t jig = lower(data).find("mshid");  // JIGSAW keywords are case-insensitive
    return jig != std::string::npos && (gmsh == std::string::npos || jig < gmsh);
}

constexpr const char* kExtensions = ".off, .obj, .ply, .stl, .mesh, .msh (Gmsh or JIGSAW), .vtk, .vtu, .node/.ele (TetGen)";

// `format_option` names the option that would set the format instead.
Format format_from_extension(const std::string& path, const char* format_option) {
    const std::string ext = extension(path);
    if (ext == ".off") return Format::Off;
    if (ext == ".obj") return Format::Obj;
    if (ext == ".ply") return Format::Ply;
    if (ext == ".stl") return Format::Stl;
    if (ext == ".mesh") return Format::Medit;
    if (ext == ".msh") return Format::Gmsh;
    if (ext == ".vtk") return Format::Vtk;
    if (ext == ".vtu") return Format::Vtu;
    if (ext == ".node" || ext == ".ele") return Format::TetGen;
    throw OptionError(path + (ext.empty() ? ": no file extension" : ": unknown file extension '" + ext + "'") +
                      " (supported: " + kExtensions + "; or name the format with " + format_option + ")");
}

std::string tetgen_base(const std::string& path) {
    const std::string ext = extension(path);
    if (ext == ".node" || ext == ".ele") return path.substr(0, path.size() - ext.size());
    return path;
}

}  // namespace

Format parse_format(const std::string& name) {
    const std::string n = lower(name);
    if (n == "off") return Format::Off;
    if (n == "obj") return Format::Obj;
    if (n == "ply") return Format::Ply;
    if (n == "stl") return Format::Stl;
    if (n == "mesh" || n == "medit") return Format::Medit;
    if (n == "msh" || n == "gmsh") return Format::Gmsh;
    if (n == "jigsaw") return Format::Jigsaw;
    if (n == "vtk") return Format::Vtk;
    if (n == "vtu") return Format::Vtu;
    if (n == "node" || n == "ele" || n == "tetgen") return Format::TetGen;
    if (n == "auto") return Format::Auto;
    throw OptionError("unknown format '" + name + "' (off, obj, ply, stl, mesh, msh, jigsaw, vtk, vtu, tetgen)");
}

const char* format_name(Format format) {
    switch (format) {
        case Format::Auto: return "auto";
        case Format::Off: return "off";
        case Format::Obj: return "obj";
        case Format::Ply: return "ply";
        case Format::Stl: return "stl";
        case Format::Medit: return "mesh";
        case Format::Gmsh: return "msh";
        case Format::Jigsaw: return "jigsaw";
        case Format::Vtk: return "vtk";
        case Format::Vtu: return "vtu";
        case Format::TetGen: return "tetgen";
    }
    return "?";
}

Format detect_format(const std::string& path) {
    const Format by_ext = format_from_extension(path, "--format");
    if (by_ext != Format::Gmsh) return by_ext;
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return looks_like_jigsaw(head) ? Format::Jigsaw : Format::Gmsh;
}

Mesh read_mesh(const std::string& path, Format format) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a mesh file");
    if (format == Format::Auto) format = detect_format(path);
    Mesh mesh;
    if (format == Format::TetGen) {
        const std::string base = tetgen_base(path);
        mesh = io::read_tetgen(slurp(base + ".node"), slurp(base + ".ele"), base + ".node");
    } else {
        const std::string data = slurp(path);
        switch (format) {
            case Format::Off: mesh = io::read_off(data, path); break;
            case Format::Obj: mesh = io::read_obj(data, path); break;
            case Format::Ply: mesh = io::read_ply(data, path); break;
            case Format::Stl: mesh = io::read_stl(data, path); break;
            case Format::Medit: mesh = io::read_medit(data, path); break;
            case Format::Gmsh: mesh = io::read_gmsh(data, path); break;
            case Format::Jigsaw: mesh = io::read_jigsaw(data, path); break;
            case Format::Vtk: mesh = io::read_vtk(data, path); break;
            case Format::Vtu: mesh = io::read_vtu(data, path); break;
            default: throw OptionError(path + ": unsupported format");
        }
    }
    validate(mesh, path);
    return mesh;
}

namespace {

// The file a chain of symbolic links ends at (which may not exist yet), or `path` itself.
std::filesystem::path link_target(const std::filesystem::path& path) {
    std::filesystem::path p = path;
    std::error_code ec;
    for (int hops = 0; hops < 40 && std::filesystem::is_symlink(p, ec); ++hops) {
        const std::filesystem::path next = std::filesystem::read_symlink(p, ec);
        if (ec) break;
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    return p;
}

// Writes in place: standard output ("-"), or a path that exists and is not a
// regular file (a named pipe, a device), which a rename would replace.
template <class Produce>
bool write_in_place(const std::string& path, Produce&& produce) {
    if (path == "-") {
        produce(std::cout);
        std::cout.flush();
        if (!std::cout) throw OutputError("standard output: write failed");
        return true;
    }
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);  // follows symbolic links
    if (ec || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return false;
    if (std::filesystem::is_directory(status)) throw OutputError(path + ": is a directory");
    std::ofstream out(path, std::ios::binary);
    if (!out) throw OutputError(path + ": cannot open for writing");
    produce(out);
    out.flush();
    if (!out) throw OutputError(path + ": write failed");
    return true;
}

// Writes through `produce` into a sibling temporary file, then renames it over
// `path` (the file a symbolic link names, not the link), so readers never see
// a partial file and a failure leaves none. Not regular files: in place.
template <class Produce>
void write_atomically(const std::string& path, Produce&& produce) {
    if (write_in_place(path, produce)) return;
    const std::filesystem::path target = link_target(path);
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::random_device rd;
    const std::filesystem::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
    try {
        {
            std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
            if (!out) throw OutputError(path + ": cannot create a temporary file in '" + dir.string() + "'");
            produce(out);
            out.flush();
            if (!out) throw OutputError(path + ": write failed (disk full?)");
        }
        std::error_code ec;
        std::filesystem::rename(tmp, target, ec);
        if (ec) throw OutputError(path + ": cannot rename temporary file: " + ec.message());
    } catch (...) {
        std::error_code ignore;
        std::filesystem::remove(tmp, ignore);
        throw;
    }
}

}  // namespace

void write_text_atomically(const std::string& path, const std::string& text) {
    write_atomically(path, [&](std::ostream& out) { out << text; });
}

Format output_format(const std::string& path, Format format) {
    if (format == Format::Auto && path == "-")
        throw OptionError("standard output (-) has no extension: name the format with --output-format");
    if (format == Format::Auto) format = format_from_extension(path, "--output-format");
    if (format == Format::TetGen && path == "-")
        throw OptionError("TetGen output is two files (.node, .ele): it cannot go to standard output");
    return format;
}

void write_mesh(const std::string& path, const Mesh& mesh, Format format, const WriteOptions& options) {
    try {
        validate_data(mesh);
    } catch (const InputError& e) {
        throw OutputError(e.what());
    }
    format = output_format(path, format);
    if (format == Format::TetGen) {
        const std::string base = tetgen_base(path);
        // Both parts are produced in memory first so a failure leaves neither.
        std::ostringstream node, ele;
        io::write_tetgen(node, ele, mesh, options);
        write_atomically(base + ".ele", [&](std::ostream& out) { out << ele.str(); });
        write_atomically(base + ".node", [&](std::ostream& out) { out << node.str(); });
        return;
    }
    write_atomically(path, [&](std::ostream& out) {
        switch (format) {
            case Format::Off: io::write_off(out, mesh, options); break;
            case Format::Obj: io::write_obj(out, mesh, options); break;
            case Format::Ply: io::write_ply(out, mesh, options); break;
            case Format::Stl: io::write_stl(out, mesh, options); break;
            case Format::Medit: io::write_medit(out, mesh, options); break;
            case Format::Gmsh: io::write_gmsh(out, mesh, options); break;
            case Format::Vtk: io::write_vtk(out, mesh, options); break;
            case Format::Vtu: io::write_vtu(out, mesh, options); break;
            case Format::Jigsaw: throw OptionError(path + ": writing JIGSAW .msh is not supported (read only)");
            default: throw OptionError(path + ": unsupported output format");
        }
    });
}

}  // namespace dmo
