#pragma once
// The self-contained HTML report of `--plot report.html`: the quality plots
// (inline SVG) and an interactive 3D view of the mesh around its worst
// elements, coloured by quality. No network access: everything is inline.
#include <span>
#include <string>

#include "dmo/mesh.hpp"
#include "quality_plots.hpp"

namespace dmo::cli {

/// What the 3D view shows: the mesh (at its current positions) and its
/// qualities; for an optimisation also the input positions and qualities.
struct ViewInput {
    const Mesh& mesh;
    const MeshFrame& frame;
    std::span<const double> quality;         ///< per optimised element, at mesh.points
    std::span<const Vec3> points_before{};   ///< the input positions (optimize), else empty
    std::span<const double> quality_before{};
};

/// The 3D view's bounds: elements around at most this many worst ones, their faces at most this many triangles.
inline constexpr std::size_t kViewSeeds = 5, kViewTriangles = 20000;

std::string html_report(const PlotData& plots, const ViewInput& view);

/// The 3D view's script (viewer_script.cpp).
const char* viewer_script();

}  // namespace dmo::cli
