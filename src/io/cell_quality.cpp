#include "io/cell_quality.hpp"

#include <limits>
#include <string>

#include "dmo/error.hpp"

namespace dmo::io {

std::vector<double> quality_per_cell(const Mesh& mesh, const std::vector<double>& quality) {
    std::size_t cells = 0;
    for (const ElementBlock& block : mesh.blocks) cells += block.size();
    if (quality.size() == cells) return quality;
    const MeshFrame frame = detect_frame(mesh);
    const std::size_t optimised = optimised_element_count(mesh, frame);
    if (quality.size() != optimised)
        throw OutputError("cell quality has " + std::to_string(quality.size()) + " values, but the mesh has " +
                          std::to_string(cells) + " elements, " + std::to_string(optimised) + " of them " +
                          frame.kinds_name());
    std::vector<double> out;
    out.reserve(cells);
    std::size_t next = 0;
    for (const ElementBlock& block : mesh.blocks) {
        if (frame.optimised(block.type)) {
            out.insert(out.end(), quality.begin() + static_cast<std::ptrdiff_t>(next),
                       quality.begin() + static_cast<std::ptrdiff_t>(next + block.size()));
            next += block.size();
        } else {
            out.insert(out.end(), block.size(), std::numeric_limits<double>::quiet_NaN());
        }
    }
    return out;
}

}  // namespace dmo::io
