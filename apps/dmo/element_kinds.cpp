#include "element_kinds.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace dmo::cli {
namespace {

std::vector<std::pair<ElementType, std::size_t>> counts(const Mesh& mesh, const MeshFrame& frame) {
    std::vector<std::pair<ElementType, std::size_t>> out;
    for (ElementType t : kElementTypes)
        if (frame.has(t)) out.emplace_back(t, mesh.count_of(t));
    return out;
}

}  // namespace

std::string element_count_text(const Mesh& mesh, const MeshFrame& frame) {
    const auto per_kind = counts(mesh, frame);
    if (per_kind.size() == 1) return fmt::format("{} {} elements", per_kind[0].second, element_type_name(per_kind[0].first));
    std::size_t total = 0;
    std::string parts;
    for (const auto& [t, n] : per_kind) {
        total += n;
        parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", n, element_type_name(t));
    }
    return fmt::format("{} elements ({})", total, parts);
}

std::string element_name(const Mesh& mesh, const MeshFrame& frame, std::size_t index) {
    const ElementLabel l = optimised_element_label(mesh, frame, index);
    return l.has_ref ? fmt::format("{} {} (tag {})", element_type_name(l.type), l.id, l.ref)
                     : fmt::format("{} {}", element_type_name(l.type), l.id);
}

std::vector<std::pair<ElementType, QualityStats>> stats_per_kind(const Mesh& mesh, const MeshFrame& frame,
                                                                 const std::vector<double>& q, int bins) {
    std::vector<std::vector<double>> by_kind(kElementTypeCount);
    std::size_t next = 0;
    for (const ElementBlock& block : mesh.blocks) {
        if (!frame.optimised(block.type)) continue;
        auto& to = by_kind[static_cast<std::size_t>(block.type)];
        for (std::size_t e = 0; e < block.size() && next < q.size(); ++e) to.push_back(q[next++]);
    }
    std::vector<std::pair<ElementType, QualityStats>> out;
    for (ElementType t : kElementTypes)
        if (frame.has(t)) out.emplace_back(t, summarize(by_kind[static_cast<std::size_t>(t)], bins));
    return out;
}

std::optional<DihedralRange> dihedral_angles(const Mesh& mesh, const MeshFrame& frame) {
    if (!frame.volume()) return std::nullopt;
    DihedralRange all{180.0, 0.0};
    for (const ElementBlock& block : mesh.blocks) {
        if (!frame.optimised(block.type)) continue;
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        std::vector<Vec3> p(k);
        for (std::size_t e = 0; e < block.size(); ++e) {
            for (std::size_t j = 0; j < k; ++j) p[j] = mesh.points[static_cast<std::size_t>(block.nodes[e * k + j])];
            const DihedralRange r = dihedral_angle_range(block.type, p);
            all.min_deg = std::min(all.min_deg, r.min_deg);
            all.max_deg = std::max(all.max_deg, r.max_deg);
        }
    }
    return all;
}

nlohmann::json element_counts_json(const Mesh& mesh, const MeshFrame& frame) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [t, n] : counts(mesh, frame)) j[element_type_name(t)] = n;
    return j;
}

NonPositiveElements non_positive_elements(const Mesh& mesh, const MeshFrame& frame, std::span<const double> q) {
    NonPositiveElements out;
    for (std::size_t e = 0; e < q.size(); ++e)
        if (!(q[e] > 0)) out.indices.push_back(e), out.ids.push_back(optimised_element_label(mesh, frame, e).id);
    return out;
}

nlohmann::json element_json(const Mesh& mesh, const MeshFrame& frame, std::size_t index) {
    const ElementLabel l = optimised_element_label(mesh, frame, index);
    nlohmann::json j = {{"element", index + 1}, {"kind", element_type_name(l.type)}, {"id", l.id}};
    if (l.has_ref) j["tag"] = l.ref;
    return j;
}

}  // namespace dmo::cli
