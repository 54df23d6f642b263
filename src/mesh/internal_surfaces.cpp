#include "mesh/internal_surfaces.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <string_view>

#include "mesh/element_shapes.hpp"

namespace dmo {
namespace {

}  // namespace

// Compared in lower case, without '_', '-' and blanks.
bool names_material(std::string_view name) {
    std::string key;
    for (char c : name)
        if (c != '_' && c != '-' && c != ' ') key.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    for (std::string_view known : {"material", "materials", "materialid", "materialids", "mat", "matid", "region", "regions",
                                   "regionid", "regionids", "subdomain", "subdomains", "subdomainid", "subdomainids",
                                   "domain", "domainid", "zone", "zoneid", "partid", "blockid", "cellzone"})
        if (key == known) return true;
    return false;
}

namespace {

// The first material array: one integer value per element (integer-valued reals count: Gmsh stores doubles),
// each exactly representable (NaN, inf and huge values make it no material array).
const DataArray* material_array(const Mesh& mesh, std::size_t element_count) {
    for (const DataArray& a : mesh.cell_data) {
        if (a.components != 1 || a.tuples() != element_count || !names_material(a.name)) continue;
        bool integral = true;
        for (std::size_t i = 0; i < a.value_count() && integral; ++i)
            integral = a.value(i) == std::trunc(a.value(i)) && std::abs(a.value(i)) < 9007199254740992.0;  // 2^53: exact as int64
        if (integral) return &a;
    }
    return nullptr;
}

using FacetKey = std::array<std::int32_t, 4>;  // sorted nodes, -1 padded

FacetKey key_of(std::span<const std::int32_t> element, const shape::Facet& facet) {
    FacetKey k{-1, -1, -1, -1};
    for (int j = 0; j < facet.size; ++j) k[static_cast<std::size_t>(j)] = element[facet.nodes[static_cast<std::size_t>(j)]];
    std::sort(k.begin(), k.begin() + facet.size);
    return k;
}

struct Found {
    FacetKey key;
    std::uint32_t element;
    std::uint8_t facet;
    bool operator<(const Found& o) const { return key < o.key; }
};

// The elements with facet `key` (up to 3 are counted), the lowest first, and its local facet there.
struct Sharing {
    int count = 0;
    std::uint32_t element = 0;
    std::uint8_t facet = 0;
    std::uint32_t other = 0;
};
Sharing sharing(const Topology& t, const FacetKey& key) {
    Sharing s;
    for (std::int32_t e : t.vertex_elements.row(static_cast<std::size_t>(key[0]))) {
        const auto ei = static_cast<std::size_t>(e);
        const auto element = t.element(ei);
        const auto facets = shape::facets(t.type_of(ei));
        for (std::size_t f = 0; f < facets.size(); ++f) {
            if (key_of(element, facets[f]) != key) continue;
            if (s.count == 0) s.element = static_cast<std::uint32_t>(e), s.facet = static_cast<std::uint8_t>(f);
            else s.other = static_cast<std::uint32_t>(e);
            ++s.count;
            break;
        }
        if (s.count > 2) break;
    }
    return s;
}

}  // namespace

std::vector<std::int32_t> element_regions(const Mesh& mesh, const MeshFrame& frame) {
    std::size_t all = 0;
    for (const ElementBlock& block : mesh.blocks) all += block.size();
    const DataArray* material = material_array(mesh, all);
    // Untagged meshes (the common case) are one region: nothing to look up per element.
    const bool tagged = std::any_of(mesh.blocks.begin(), mesh.blocks.end(), [&](const ElementBlock& b) {
        return frame.optimised(b.type) && !(b.ref.empty() && b.entity.empty());
    });
    if (!tagged && !material) return {};
    std::map<std::array<std::int64_t, 3>, std::int32_t> ids;
    std::vector<std::int32_t> regions;
    std::size_t global = 0;
    for (const ElementBlock& block : mesh.blocks) {
        if (frame.optimised(block.type))
            for (std::size_t e = 0; e < block.size(); ++e) {
                const std::array<std::int64_t, 3> key{block.ref.empty() ? 0 : block.ref[e], block.entity.empty() ? 0 : block.entity[e],
                                                      material ? static_cast<std::int64_t>(material->value(global + e)) : 0};
                regions.push_back(ids.try_emplace(key, static_cast<std::int32_t>(ids.size())).first->second);
            }
        global += block.size();
    }
    if (ids.size() <= 1) regions.clear();
    return regions;
}

void add_internal_surfaces(Topology& t, const Mesh& mesh, const std::vector<std::int32_t>& regions) {
    if (t.dimension != 3) return;
    std::vector<FacetKey> stored;
    for (const ElementBlock& block : mesh.blocks) {
        if (topological_dimension(block.type) != 2) continue;
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        for (std::size_t e = 0; e < block.size(); ++e) {
            FacetKey key{-1, -1, -1, -1};
            std::copy_n(block.nodes.begin() + static_cast<std::ptrdiff_t>(k * e), k, key.begin());
            std::sort(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(k));
            stored.push_back(key);
        }
    }
    if (regions.empty() && stored.empty()) return;
    std::vector<Found> found;
    if (!regions.empty())
        for (std::size_t e = 0; e < t.element_count(); ++e) {
            const auto element = t.element(e);
            const auto facets = shape::facets(t.type_of(e));
            for (std::size_t f = 0; f < facets.size(); ++f) {
                const Sharing s = sharing(t, key_of(element, facets[f]));
                // Visited from its lower element only; a non-manifold facet is not a surface of the model.
                if (s.count == 2 && s.element == e && regions[e] != regions[s.other])
                    found.push_back({key_of(element, facets[f]), s.element, s.facet});
            }
        }
    for (const FacetKey& key : stored) {
        if (key[0] < 0 || static_cast<std::size_t>(key[0]) >= t.vertex_elements.rows()) continue;
        const Sharing s = sharing(t, key);
        if (s.count == 2) found.push_back({key, s.element, s.facet});
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.key == b.key; }), found.end());
    if (found.empty()) return;
    t.on_internal.assign(t.vertex_elements.rows(), 0);
    for (const Found& x : found) {
        const auto element = t.element(x.element);
        const shape::Facet& facet = shape::facets(t.type_of(x.element))[x.facet];
        for (int j = 0; j < facet.size; ++j) {
            const std::int32_t v = element[facet.nodes[static_cast<std::size_t>(j)]];
            t.internal_facets.push_back(v);
            t.on_internal[static_cast<std::size_t>(v)] = 1;
        }
        t.internal_offsets.push_back(static_cast<std::int32_t>(t.internal_facets.size()));
    }
}

}  // namespace dmo
