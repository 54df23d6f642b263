#pragma once
// Cache-friendly internal vertex order: vertices sorted along a Morton
// (Z-order) curve, so that one-rings processed one after another touch nearby
// memory. The optimizer works on a renumbered copy and maps the positions back,
// so the caller's numbering and element order never change.
#include <cstdint>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

/// order[new] = old: vertices sorted by the Morton code of their position
/// (ties by index, so the order is deterministic).
std::vector<std::int32_t> spatial_order(const std::vector<Vec3>& points);

/// The parts of `mesh` the optimizer reads, with vertex i of the result being
/// vertex order[i] of `mesh`, and the elements of the optimised kinds sorted by
/// their smallest new vertex (with their tags); vertex places follow their
/// vertices, model curves are copied. Line elements keep their order
/// (ridges index them). With `element_order`, also element_order[i] = the
/// input index (among the elements of the optimised kinds, blocks in order) of
/// the result's optimised element i.
Mesh renumbered(const Mesh& mesh, const std::vector<std::int32_t>& order,
                std::vector<std::int32_t>* element_order = nullptr);

}  // namespace dmo
