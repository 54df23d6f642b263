// The fuzz harness of one reader (chosen by DMO_FUZZ_FORMAT_<name>): any input
// must end in a valid mesh or an InputError, nothing else (no other exception,
// crash, sanitizer report or leak). Linked with libFuzzer for fuzzing (preset
// `fuzz`) and with replay_main.cpp for the corpus replay tests (ctest).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dmo/error.hpp"
#include "dmo/mesh.hpp"
#include "io/formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
    const std::string data(reinterpret_cast<const char*>(bytes), size);
    try {
        dmo::Mesh mesh;
#if defined(DMO_FUZZ_FORMAT_off)
        mesh = dmo::io::read_off(data, "fuzz.off");
#elif defined(DMO_FUZZ_FORMAT_obj)
        mesh = dmo::io::read_obj(data, "fuzz.obj");
#elif defined(DMO_FUZZ_FORMAT_ply)
        mesh = dmo::io::read_ply(data, "fuzz.ply");
#elif defined(DMO_FUZZ_FORMAT_stl)
        mesh = dmo::io::read_stl(data, "fuzz.stl");
#elif defined(DMO_FUZZ_FORMAT_medit)
        mesh = dmo::io::read_medit(data, "fuzz.mesh");
#elif defined(DMO_FUZZ_FORMAT_gmsh)
        mesh = dmo::io::read_gmsh(data, "fuzz.msh");
#elif defined(DMO_FUZZ_FORMAT_jigsaw)
        mesh = dmo::io::read_jigsaw(data, "fuzz.msh");
#elif defined(DMO_FUZZ_FORMAT_vtk)
        mesh = dmo::io::read_vtk(data, "fuzz.vtk");
#elif defined(DMO_FUZZ_FORMAT_vtu)
        mesh = dmo::io::read_vtu(data, "fuzz.vtu");
#elif defined(DMO_FUZZ_FORMAT_tetgen)
        // "<.node text> NUL <.ele text>": split at the first NUL byte.
        const std::size_t cut = data.find('\0');
        mesh = dmo::io::read_tetgen(data.substr(0, cut), cut == std::string::npos ? "" : data.substr(cut + 1),
                                    "fuzz.node");
#else
#error "define DMO_FUZZ_FORMAT_<format>"
#endif
        dmo::validate(mesh, "fuzz");
    } catch (const dmo::InputError&) {
    }
    return 0;
}
