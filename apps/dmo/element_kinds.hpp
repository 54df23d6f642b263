#pragma once
// The CLI's view of a mesh's element kinds: counts, per-kind statistics and
// element names (kind, file id, tag) for messages and reports.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dmo/mesh.hpp"
#include "dmo/metrics.hpp"
#include "dmo/quality.hpp"

namespace dmo::cli {

/// "4994 tetrahedron elements", or "7965 elements (6273 tetrahedron, 1452 prism, 240 pyramid)".
std::string element_count_text(const Mesh& mesh, const MeshFrame& frame);
/// "prism 4567" or "prism 4567 (tag 3)": the kind and file id of optimised element `index`.
std::string element_name(const Mesh& mesh, const MeshFrame& frame, std::size_t index);
/// Per optimised kind present: the statistics of its elements among `q` (element_qualities order).
std::vector<std::pair<ElementType, QualityStats>> stats_per_kind(const Mesh& mesh, const MeshFrame& frame,
                                                                 const std::vector<double>& q, int bins);
/// Volume meshes: the smallest and largest dihedral angle over all optimised elements.
std::optional<DihedralRange> dihedral_angles(const Mesh& mesh, const MeshFrame& frame);
/// {"kind": count, ...} of the optimised kinds.
nlohmann::json element_counts_json(const Mesh& mesh, const MeshFrame& frame);
/// The optimised elements whose quality is not positive (inverted, or NaN), in element order.
struct NonPositiveElements {
    std::vector<std::size_t> indices;  ///< optimised element indices
    std::vector<std::int64_t> ids;     ///< their file ids (Gmsh element tags, else 1-based places in the file)
};
NonPositiveElements non_positive_elements(const Mesh& mesh, const MeshFrame& frame, std::span<const double> q);
/// Optimised element `index` as {"element": index + 1, "kind", "id", "tag"?}.
nlohmann::json element_json(const Mesh& mesh, const MeshFrame& frame, std::size_t index);

}  // namespace dmo::cli
