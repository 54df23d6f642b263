#pragma once
// Surfaces inside a volume mesh that belong to the user's model: faces
// between elements of different regions (material interfaces: physical
// groups, geometric entities, Medit references, material cell arrays) and
// interior faces the file stores as surface elements (embedded surfaces).
// Their vertices slide on them like boundary vertices on the boundary.
#include <cstdint>
#include <string_view>
#include <vector>

#include "dmo/mesh.hpp"
#include "mesh/topology.hpp"

namespace dmo {

/// Whether a cell array of this name holds material or region ids
/// ("MaterialIds", "material", "region", "subdomain", ... in any case).
bool names_material(std::string_view name);

/// The region of each optimised element (numbered as oriented_elements()
/// numbers them): elements with the same reference, geometric entity and
/// material id share one. Empty when every element is in one region.
/// Material ids are the integer cell arrays of one component named like
/// one ("MaterialIds", "material", "region", "subdomain", ... any case).
std::vector<std::int32_t> element_regions(const Mesh& mesh, const MeshFrame& frame);

/// Fills topology.internal_facets / internal_offsets / on_internal with the
/// interior facets (shared by two elements) that separate two regions or
/// that `mesh` stores as a triangle or quad element. Each is listed once, as
/// seen from its lower-numbered element. Nothing for 2D meshes.
void add_internal_surfaces(Topology& topology, const Mesh& mesh, const std::vector<std::int32_t>& regions);

}  // namespace dmo
