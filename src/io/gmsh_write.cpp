// Gmsh .msh writer: MSH 4.1 (default) or 2.2, ASCII or binary.
//
// A mesh read from MSH 4.1 carries its $Entities and the entity of each run
// of nodes in Mesh::passthrough; when those still fit the mesh they are
// written back unchanged. Otherwise (a mesh from another format) the writer
// makes up what MSH needs: for 2.2, elementary tags from ElementBlock::entity
// or the block number; for 4.1, synthetic $Entities whose physical tags carry
// the element references (MSH 4.1 has no other place for physical tags).
// Point and cell data arrays follow as $NodeData and $ElementData.
#include <algorithm>
#include <limits>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <tuple>
#include <unordered_map>

#include "dmo/error.hpp"
#include "io/cell_quality.hpp"
#include "io/formats.hpp"
#include "io/data_arrays.hpp"
#include "io/gmsh_common.hpp"
#include "io/gmsh_data.hpp"
#include "io/vtk_cells.hpp"
#include "io/text_scanner.hpp"
#include "io/text_sink.hpp"

namespace dmo::io {
namespace {

using gmsh::Entities;
using gmsh::Entity;
using gmsh::NodeRun;

constexpr std::int64_t kMaxInt = std::numeric_limits<std::int32_t>::max();

// A run of consecutive elements of one block with the same output entity.
struct ElementRun {
    std::size_t block = 0;
    std::size_t first = 0;
    std::size_t count = 0;
    int entity = 0;
};

struct Plan {
    bool write_entities = false;
    std::string entities_text;  // ASCII body of $Entities
    Entities entities;
    std::vector<NodeRun> node_runs;
    std::vector<std::int64_t> node_tags;                  // per point
    std::vector<std::vector<std::int64_t>> element_tags;  // per block, per element
    std::vector<std::vector<int>> element_entity;         // per block, per element
    std::vector<ElementRun> runs;
};

int entity_dim(const ElementBlock& block) { return topological_dimension(block.type); }

// The original tags when they are usable (positive, unique, and within `hi`), else 1..n.
std::vector<std::int64_t> usable_tags(const std::vector<std::int64_t>& ids, std::size_t n, std::int64_t hi) {
    bool ok = ids.size() == n;
    if (ok) {
        for (std::int64_t t : ids)
            if (t <= 0 || t > hi) {
                ok = false;
                break;
            }
    }
    if (ok) {
        std::vector<std::int64_t> sorted = ids;
        std::sort(sorted.begin(), sorted.end());
        ok = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    }
    if (ok) return ids;
    std::vector<std::int64_t> fresh(n);
    for (std::size_t i = 0; i < n; ++i) fresh[i] = static_cast<std::int64_t>(i) + 1;
    return fresh;
}

void plan_element_tags(const Mesh& mesh, std::int64_t hi, Plan& plan) {
    std::vector<std::int64_t> all;
    std::size_t total = 0;
    for (const ElementBlock& block : mesh.blocks) {
        total += block.size();
        if (block.ids.size() == block.size()) all.insert(all.end(), block.ids.begin(), block.ids.end());
    }
    const std::vector<std::int64_t> tags = usable_tags(all, total, hi);
    std::size_t at = 0;
    for (const ElementBlock& block : mesh.blocks) {
        plan.element_tags.emplace_back(tags.begin() + static_cast<std::ptrdiff_t>(at),
                                       tags.begin() + static_cast<std::ptrdiff_t>(at + block.size()));
        at += block.size();
    }
}

// Passthrough $Entities, when every element's (dim, entity) is among them.
bool plan_passthrough_entities(const Mesh& mesh, Plan& plan) {
    const std::string* text = gmsh::find_passthrough(mesh, gmsh::kEntities);
    if (text == nullptr) return false;
    try {
        TextScanner sc(*text, "passthrough $Entities", '\0');
        plan.entities = gmsh::parse_entities_ascii(sc);
        if (!sc.at_end()) return false;
    } catch (const InputError&) {
        return false;
    }
    std::set<std::pair<int, int>> known;
    for (const Entity& e : plan.entities.list) known.emplace(e.dim, e.tag);
    for (const ElementBlock& block : mesh.blocks) {
        if (block.entity.size() != block.size()) return false;
        for (std::int32_t tag : block.entity)
            if (known.count({entity_dim(block), tag}) == 0) return false;
    }
    plan.write_entities = true;
    plan.entities_text = *text;
    for (const ElementBlock& block : mesh.blocks)
        plan.element_entity.emplace_back(block.entity.begin(), block.entity.end());
    return true;
}

bool has_references(const Mesh& mesh) {
    for (const ElementBlock& block : mesh.blocks)
        for (std::int32_t r : block.ref)
            if (r != 0) return true;
    return false;
}

// Synthetic $Entities for a mesh without usable Gmsh entity data: one entity
// per (dimension, original entity, reference), with the reference (if not 0)
// as its physical tag. The original entity tags are kept when they are
// positive and each carries a single reference.
using EntityKey = std::tuple<int, std::int64_t, std::int32_t>;  // dim, original entity, ref

EntityKey entity_key(const ElementBlock& block, std::size_t e) {
    constexpr std::int64_t kNoEntity = std::numeric_limits<std::int64_t>::min();
    return {entity_dim(block), block.entity.size() == block.size() ? block.entity[e] : kNoEntity,
            block.ref.size() == block.size() ? block.ref[e] : 0};
}

void plan_synthetic_entities(const Mesh& mesh, Plan& plan) {
    using Key = EntityKey;
    std::map<Key, int> tag_of;
    std::vector<Key> order;
    for (const ElementBlock& block : mesh.blocks)
        for (std::size_t e = 0; e < block.size(); ++e)
            if (const Key key = entity_key(block, e); tag_of.emplace(key, 0).second) order.push_back(key);
    for (int d = 0; d <= 3; ++d) {
        std::set<std::int64_t> seen;
        bool keep = true;
        for (const Key& k : order)
            if (std::get<0>(k) == d) {
                const std::int64_t orig = std::get<1>(k);
                keep = keep && orig > 0 && orig <= kMaxInt && seen.insert(orig).second;
            }
        int next = 1;
        for (const Key& k : order)
            if (std::get<0>(k) == d) tag_of[k] = keep ? static_cast<int>(std::get<1>(k)) : next++;
    }
    // Bounding boxes from the nodes of each entity's elements (a point
    // entity stores one position: the box's lower corner).
    std::map<std::pair<int, int>, std::size_t> slot;
    for (int d = 0; d <= 3; ++d)
        for (const Key& k : order)
            if (std::get<0>(k) == d) {
                Entity ent;
                ent.dim = d;
                ent.tag = tag_of[k];
                const double inf = std::numeric_limits<double>::infinity();
                ent.box = {inf, inf, inf, -inf, -inf, -inf};
                if (std::get<2>(k) != 0) ent.physical.push_back(std::get<2>(k));
                slot[{d, ent.tag}] = plan.entities.list.size();
                plan.entities.list.push_back(std::move(ent));
            }
    for (const ElementBlock& block : mesh.blocks) {
        std::vector<int>& out = plan.element_entity.emplace_back(block.size());
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        for (std::size_t e = 0; e < block.size(); ++e) {
            out[e] = tag_of[entity_key(block, e)];
            Entity& ent = plan.entities.list[slot[{entity_dim(block), out[e]}]];
            for (std::size_t j = 0; j < k; ++j) {
                const Vec3& p = mesh.points[static_cast<std::size_t>(block.nodes[e * k + j])];
                for (std::size_t c = 0; c < 3; ++c) {
                    ent.box[c] = std::min(ent.box[c], p[c]);
                    ent.box[c + 3] = std::max(ent.box[c + 3], p[c]);
                }
            }
        }
    }
    plan.write_entities = true;
    plan.entities_text = gmsh::entities_to_text(plan.entities);
}

// Entities without $Entities: the block's own tags, else the block number.
void plan_plain_entities(const Mesh& mesh, Plan& plan) {
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        const ElementBlock& block = mesh.blocks[b];
        if (block.entity.size() == block.size())
            plan.element_entity.emplace_back(block.entity.begin(), block.entity.end());
        else
            plan.element_entity.emplace_back(block.size(), static_cast<int>(b) + 1);
    }
}

void plan_runs(const Mesh& mesh, Plan& plan) {
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        const std::vector<int>& ent = plan.element_entity[b];
        for (std::size_t e = 0; e < ent.size(); ++e) {
            if (e == 0 || ent[e] != ent[e - 1]) plan.runs.push_back({b, e, 0, ent[e]});
            ++plan.runs.back().count;
        }
    }
}

// The node entity runs read from a MSH 4.1 file, when they still cover the points.
std::optional<std::vector<NodeRun>> stored_node_runs(const Mesh& mesh) {
    const std::string* text = gmsh::find_passthrough(mesh, gmsh::kNodeEntities);
    if (text == nullptr) return std::nullopt;
    auto runs = gmsh::node_runs_from_text(*text);
    if (!runs) return std::nullopt;
    std::size_t sum = 0;
    for (const NodeRun& r : *runs) sum += r.count;
    if (sum != mesh.points.size()) return std::nullopt;
    return runs;
}

// All nodes in one block, on the first entity of the highest dimension.
NodeRun single_node_run(const Mesh& mesh, const Plan& plan) {
    NodeRun run{0, 1, mesh.points.size()};
    int best = -1;
    for (const ElementRun& r : plan.runs) {
        const int d = entity_dim(mesh.blocks[r.block]);
        if (d > best) {
            best = d;
            run.dim = d;
            run.tag = r.entity;
        }
    }
    return run;
}

// A MSH 4.1 file read without $Entities is written back the same way when
// nothing needs physical tags and every element entity still has its node
// block (Gmsh rejects elements on an entity it has seen neither in
// $Entities nor in $Nodes).
bool plan_without_entities(const Mesh& mesh, Plan& plan) {
    if (has_references(mesh)) return false;
    auto runs = stored_node_runs(mesh);
    if (!runs) return false;
    std::set<std::pair<int, int>> on;
    for (const NodeRun& r : *runs) on.emplace(r.dim, r.tag);
    for (const ElementBlock& block : mesh.blocks) {
        if (block.entity.size() != block.size()) return false;
        for (std::int32_t tag : block.entity)
            if (on.count({entity_dim(block), tag}) == 0) return false;
    }
    plan_plain_entities(mesh, plan);
    plan_runs(mesh, plan);
    plan.node_runs = std::move(*runs);
    return true;
}

Plan make_plan(const Mesh& mesh, bool v4) {
    Plan plan;
    const std::int64_t hi = v4 ? std::numeric_limits<std::int64_t>::max() : kMaxInt;
    plan.node_tags = usable_tags(mesh.point_ids, mesh.points.size(), hi);
    plan_element_tags(mesh, hi, plan);
    if (!v4) {
        plan_plain_entities(mesh, plan);  // MSH 2.2 has no entity section
        plan_runs(mesh, plan);
    } else if (plan_passthrough_entities(mesh, plan)) {
        plan_runs(mesh, plan);
        auto runs = stored_node_runs(mesh);
        bool known = runs.has_value();
        if (runs)
            for (const NodeRun& r : *runs) known = known && plan.entities.find(r.dim, r.tag) != nullptr;
        if (known)
            plan.node_runs = std::move(*runs);
        else
            plan.node_runs = {single_node_run(mesh, plan)};
    } else if (!plan_without_entities(mesh, plan)) {
        plan_synthetic_entities(mesh, plan);
        plan_runs(mesh, plan);
        plan.node_runs = {single_node_run(mesh, plan)};
    }
    return plan;
}

// Whether cell array `a` only repeats the element tags (a reference- or
// entity-named array equal to them): Gmsh carries those in the elements.
bool repeats_element_tags(const Mesh& mesh, const DataArray& a) {
    if (!vtk::is_tag_name(a.name)) return false;
    std::vector<std::int32_t> ref, entity;
    for (const ElementBlock& block : mesh.blocks) {
        if (block.ref.size() == block.size()) ref.insert(ref.end(), block.ref.begin(), block.ref.end());
        else ref.insert(ref.end(), block.size(), 0);
        if (block.entity.size() == block.size()) entity.insert(entity.end(), block.entity.begin(), block.entity.end());
        else entity.insert(entity.end(), block.size(), 0);
    }
    return data::holds(a, ref) || data::holds(a, entity);
}

// Original tag -> written tag: the identity when the tags were kept, else
// through the original ids.
std::function<std::int64_t(std::int64_t)> tag_map(const std::vector<std::int64_t>& original,
                                                 const std::vector<std::int64_t>& written, const char* what) {
    if (original == written) return [](std::int64_t t) { return t; };
    auto map = std::make_shared<std::unordered_map<std::int64_t, std::int64_t>>();
    for (std::size_t i = 0; i < original.size() && i < written.size(); ++i) map->emplace(original[i], written[i]);
    return [map, what](std::int64_t t) {
        const auto it = map->find(t);
        if (it == map->end())
            throw OutputError(std::string("a kept Gmsh data section refers to ") + what + " " + std::to_string(t) +
                              ", which the mesh does not have");
        return it->second;
    };
}

// Point and cell data as $NodeData / $ElementData (one plain section per
// array, values as doubles), then the data sections kept from a Gmsh file.
void write_data_sections(TextSink& out, const Mesh& mesh, const Plan& plan, bool binary, const DataArray* quality) {
    const auto same = [](std::int64_t t) { return t; };
    for (const DataArray& a : mesh.point_data)
        gmsh::write_data(out, gmsh::section_of(gmsh::DataKind::Node, a, plan.node_tags), binary, same);
    std::vector<std::int64_t> element_tags, element_ids;
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        element_tags.insert(element_tags.end(), plan.element_tags[b].begin(), plan.element_tags[b].end());
        const ElementBlock& block = mesh.blocks[b];
        if (block.ids.size() == block.size()) element_ids.insert(element_ids.end(), block.ids.begin(), block.ids.end());
        else element_ids.insert(element_ids.end(), block.size(), -1);  // no original tags to match
    }
    for (const DataArray& a : mesh.cell_data)
        if (!repeats_element_tags(mesh, a) && !(quality && a.name == quality->name))
            gmsh::write_data(out, gmsh::section_of(gmsh::DataKind::Element, a, element_tags), binary, same);
    if (quality) gmsh::write_data(out, gmsh::section_of(gmsh::DataKind::Element, *quality, element_tags), binary, same);
    const auto nodes = tag_map(mesh.point_ids, plan.node_tags, "node");
    const auto elements = tag_map(element_ids, element_tags, "element");
    for (const gmsh::DataKind kind : {gmsh::DataKind::Node, gmsh::DataKind::Element, gmsh::DataKind::ElementNode})
        for (const auto& [key, text] : mesh.passthrough)
            if (key == gmsh::data_key(kind)) {
                gmsh::DataSection d;
                try {
                    d = gmsh::data_from_text(kind, text);
                } catch (const InputError& e) {
                    throw OutputError(std::string("kept $") + gmsh::data_section_name(kind) + " is malformed: " + e.what());
                }
                gmsh::write_data(out, d, binary, kind == gmsh::DataKind::Node ? nodes : elements);
            }
}

void write_header(TextSink& out, const char* version, bool binary) {
    out << "$MeshFormat\n" << version << (binary ? " 1 8\n" : " 0 8\n");
    if (binary) {
        out.raw<std::int32_t>(1);
        out << "\n";
    }
    out << "$EndMeshFormat\n";
}

void write_physical_names(TextSink& out, const Mesh& mesh) {
    if (const std::string* names = gmsh::find_passthrough(mesh, gmsh::kPhysicalNames)) {
        out << "$PhysicalNames\n" << *names;
        if (!names->empty() && names->back() != '\n') out << "\n";
        out << "$EndPhysicalNames\n";
    }
}

std::int64_t min_of(const std::vector<std::int64_t>& v) {
    return v.empty() ? 0 : *std::min_element(v.begin(), v.end());
}
std::int64_t max_of(const std::vector<std::int64_t>& v) {
    return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

void write_entities_binary(TextSink& out, const Entities& entities) {
    std::uint64_t counts[4] = {0, 0, 0, 0};
    for (const Entity& e : entities.list) ++counts[e.dim];
    for (std::uint64_t c : counts) out.raw<std::uint64_t>(c);
    for (int d = 0; d <= 3; ++d)
        for (const Entity& e : entities.list) {
            if (e.dim != d) continue;
            out.raw<std::int32_t>(e.tag);
            for (int k = 0; k < (d == 0 ? 3 : 6); ++k) out.raw<double>(e.box[static_cast<std::size_t>(k)]);
            out.raw<std::uint64_t>(e.physical.size());
            for (int p : e.physical) out.raw<std::int32_t>(p);
            if (d > 0) {
                out.raw<std::uint64_t>(e.bounding.size());
                for (int b : e.bounding) out.raw<std::int32_t>(b);
            }
        }
}

// The $Nodes section of a 4.1 file: one block per run of nodes on one entity.
void write_nodes_v4(TextSink& out, const Mesh& mesh, const Plan& plan, bool binary) {
    const auto n = static_cast<std::int64_t>(mesh.points.size());
    out << "$Nodes\n";
    std::size_t at = 0;
    if (binary) {
        for (std::int64_t v :
             {static_cast<std::int64_t>(plan.node_runs.size()), n, min_of(plan.node_tags), max_of(plan.node_tags)})
            out.raw<std::uint64_t>(static_cast<std::uint64_t>(v));
        for (const NodeRun& r : plan.node_runs) {
            out.raw<std::int32_t>(r.dim);
            out.raw<std::int32_t>(r.tag);
            out.raw<std::int32_t>(0);
            out.raw<std::uint64_t>(r.count);
            for (std::size_t i = at; i < at + r.count; ++i)
                out.raw<std::uint64_t>(static_cast<std::uint64_t>(plan.node_tags[i]));
            for (std::size_t i = at; i < at + r.count; ++i)
                for (double c : mesh.points[i]) out.raw<double>(c);
            at += r.count;
        }
        out << "\n";
    } else {
        out << static_cast<std::int64_t>(plan.node_runs.size()) << " " << n << " " << min_of(plan.node_tags) << " "
            << max_of(plan.node_tags) << "\n";
        for (const NodeRun& r : plan.node_runs) {
            out << std::int64_t{r.dim} << " " << std::int64_t{r.tag} << " 0 " << static_cast<std::int64_t>(r.count)
                << "\n";
            for (std::size_t i = at; i < at + r.count; ++i) out << plan.node_tags[i] << "\n";
            for (std::size_t i = at; i < at + r.count; ++i) {
                const Vec3& p = mesh.points[i];
                out.num(p[0]) << " ";
                out.num(p[1]) << " ";
                out.num(p[2]) << "\n";
            }
            at += r.count;
        }
    }
    out << "$EndNodes\n";
}

// The $Elements section of a 4.1 file: one block per run of elements of one kind on one entity.
void write_elements_v4(TextSink& out, const Mesh& mesh, const Plan& plan, bool binary) {
    std::vector<std::int64_t> all_tags;
    std::int64_t total = 0;
    for (const auto& tags : plan.element_tags) {
        total += static_cast<std::int64_t>(tags.size());
        if (!tags.empty()) {
            all_tags.push_back(*std::min_element(tags.begin(), tags.end()));
            all_tags.push_back(*std::max_element(tags.begin(), tags.end()));
        }
    }
    out << "$Elements\n";
    const auto nruns = static_cast<std::int64_t>(plan.runs.size());
    if (binary) {
        for (std::int64_t v : {nruns, total, min_of(all_tags), max_of(all_tags)})
            out.raw<std::uint64_t>(static_cast<std::uint64_t>(v));
    } else {
        out << nruns << " " << total << " " << min_of(all_tags) << " " << max_of(all_tags) << "\n";
    }
    for (const ElementRun& r : plan.runs) {
        const ElementBlock& block = mesh.blocks[r.block];
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        const std::vector<std::int64_t>& tags = plan.element_tags[r.block];
        if (binary) {
            out.raw<std::int32_t>(entity_dim(block));
            out.raw<std::int32_t>(r.entity);
            out.raw<std::int32_t>(gmsh::gmsh_code(block.type));
            out.raw<std::uint64_t>(r.count);
        } else {
            out << std::int64_t{entity_dim(block)} << " " << std::int64_t{r.entity} << " "
                << std::int64_t{gmsh::gmsh_code(block.type)} << " " << static_cast<std::int64_t>(r.count) << "\n";
        }
        for (std::size_t e = r.first; e < r.first + r.count; ++e) {
            if (binary) {
                out.raw<std::uint64_t>(static_cast<std::uint64_t>(tags[e]));
                for (std::size_t j = 0; j < k; ++j)
                    out.raw<std::uint64_t>(
                        static_cast<std::uint64_t>(plan.node_tags[static_cast<std::size_t>(block.nodes[e * k + j])]));
            } else {
                out << tags[e];
                for (std::size_t j = 0; j < k; ++j)
                    out << " " << plan.node_tags[static_cast<std::size_t>(block.nodes[e * k + j])];
                out << "\n";
            }
        }
    }
    if (binary) out << "\n";
    out << "$EndElements\n";
}

void write_v4(TextSink& out, const Mesh& mesh, const Plan& plan, bool binary, const DataArray* quality) {
    write_header(out, "4.1", binary);
    write_physical_names(out, mesh);
    if (plan.write_entities) {
        out << "$Entities\n";
        if (binary) {
            write_entities_binary(out, plan.entities);
            out << "\n";
        } else {
            out << plan.entities_text;
        }
        out << "$EndEntities\n";
    }

    write_nodes_v4(out, mesh, plan, binary);
    write_elements_v4(out, mesh, plan, binary);
    write_data_sections(out, mesh, plan, binary, quality);
}

void write_v2(TextSink& out, const Mesh& mesh, const Plan& plan, bool binary, const DataArray* quality) {
    write_header(out, "2.2", binary);
    write_physical_names(out, mesh);

    out << "$Nodes\n" << static_cast<std::int64_t>(mesh.points.size()) << "\n";
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Vec3& p = mesh.points[i];
        if (binary) {
            out.raw<std::int32_t>(static_cast<std::int32_t>(plan.node_tags[i]));
            for (double c : p) out.raw<double>(c);
        } else {
            out << plan.node_tags[i] << " ";
            out.num(p[0]) << " ";
            out.num(p[1]) << " ";
            out.num(p[2]) << "\n";
        }
    }
    if (binary) out << "\n";
    out << "$EndNodes\n";

    std::size_t total = 0;
    for (const ElementBlock& block : mesh.blocks) total += block.size();
    out << "$Elements\n" << static_cast<std::int64_t>(total) << "\n";
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
        const ElementBlock& block = mesh.blocks[b];
        const auto k = static_cast<std::size_t>(nodes_per_element(block.type));
        const int code = gmsh::gmsh_code(block.type);
        const bool has_ref = block.ref.size() == block.size();
        constexpr std::size_t kGroup = std::size_t{1} << 30;  // binary group counts are 32-bit
        for (std::size_t e = 0; e < block.size(); ++e) {
            const std::int32_t physical = has_ref ? block.ref[e] : 0;
            const std::int32_t elementary = plan.element_entity[b][e];
            if (binary) {
                if (e % kGroup == 0) {
                    out.raw<std::int32_t>(code);
                    out.raw<std::int32_t>(static_cast<std::int32_t>(std::min(kGroup, block.size() - e)));
                    out.raw<std::int32_t>(2);
                }
                out.raw<std::int32_t>(static_cast<std::int32_t>(plan.element_tags[b][e]));
                out.raw<std::int32_t>(physical);
                out.raw<std::int32_t>(elementary);
                for (std::size_t j = 0; j < k; ++j)
                    out.raw<std::int32_t>(
                        static_cast<std::int32_t>(plan.node_tags[static_cast<std::size_t>(block.nodes[e * k + j])]));
            } else {
                out << plan.element_tags[b][e] << " " << std::int64_t{code} << " 2 " << std::int64_t{physical} << " "
                    << std::int64_t{elementary};
                for (std::size_t j = 0; j < k; ++j)
                    out << " " << plan.node_tags[static_cast<std::size_t>(block.nodes[e * k + j])];
                out << "\n";
            }
        }
    }
    if (binary) out << "\n";
    out << "$EndElements\n";
    write_data_sections(out, mesh, plan, binary, quality);
}

}  // namespace

void write_gmsh(std::ostream& stream, const Mesh& mesh, const WriteOptions& options) {
    bool v4 = true;
    if (options.msh_version == "2.2" || options.msh_version == "2")
        v4 = false;
    else if (options.msh_version != "4.1" && options.msh_version != "4" && !options.msh_version.empty())
        throw OptionError("unsupported Gmsh version '" + options.msh_version + "' (use 2.2 or 4.1)");
    const Plan plan = make_plan(mesh, v4);
    // The element quality as one more $ElementData (NaN where it does not apply).
    DataArray quality;
    if (!options.cell_quality.empty()) {
        quality.name = options.cell_quality_name.empty() ? "quality" : options.cell_quality_name;
        quality.reals = quality_per_cell(mesh, options.cell_quality);
    }
    const DataArray* q = options.cell_quality.empty() ? nullptr : &quality;
    TextSink out(stream);
    if (v4)
        write_v4(out, mesh, plan, options.binary, q);
    else
        write_v2(out, mesh, plan, options.binary, q);
    out.flush();
}

}  // namespace dmo::io
