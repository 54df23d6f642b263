#pragma once
// The per-element quality a writer stores with the mesh (WriteOptions::cell_quality).
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo::io {

/// `quality` as one value per element over all blocks in file order: as
/// given when it has that many, spread over the optimised elements (the
/// others NaN) when it has one per optimised element. Throws OutputError
/// for any other length.
std::vector<double> quality_per_cell(const Mesh& mesh, const std::vector<double>& quality);

}  // namespace dmo::io
