#pragma once
// The optimisation problem, built once before the sweeps: the working mesh's
// topology, each vertex's role, the estimated surface and its guard, local
// sizes, the colouring, and the bounds every move must respect.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "mesh/topology.hpp"
#include "optimizer/flat_faces.hpp"
#include "optimizer/phase_clock.hpp"
#include "optimizer/result_guard.hpp"
#include "surface/surface_guard.hpp"
#include "optimizer/vertex_roles.hpp"
#include "optimizer/vertex_search.hpp"
#include "surface/surface_model.hpp"

namespace dmo {

struct Problem {
    Problem(Mesh& work, const OptimizeOptions& opts, const MeshFrame& f) : mesh(work), options(opts), frame(f) {}

    Mesh& mesh;  ///< optimize()'s working copy (spatially ordered); its points move
    const OptimizeOptions& options;
    MeshFrame frame;
    Topology topology;
    VertexRoles roles;
    bool surface_mesh = false;            ///< triangles or quads in space (not planar)
    std::vector<std::uint8_t> movable;    ///< per vertex: its role is not Fixed
    std::vector<std::vector<std::int32_t>> colors;  ///< movable vertices that may move concurrently, per colour
    std::array<Vec3, 2> axes2{};          ///< planar meshes: the plane's axes
    std::vector<double> local_length;     ///< mean distance to the one-ring at the start
    /// Largest distance to the one-ring at the start: a candidate grid never
    /// spans more than kReach times it, however far the one-ring has spread
    /// (a folded vertex must not be able to walk away step by step).
    std::vector<double> input_reach;
    ResultBox box;
    SearchParams search;
    std::unique_ptr<SurfaceModel> model;  ///< estimated surface (surface meshes, sliding tet boundaries)
    std::vector<std::int32_t> nearest;    ///< per vertex: its nearest original vertex on the model
    std::unique_ptr<SurfaceGuard> guard;  ///< keeps sliding vertices near the input surface
    FlatVertices flat;                    ///< surface vertices on flat faces: they move in the plane
    /// Surface meshes: each element's input normal (in the internal orientation);
    /// orientation (folding) is judged against it, not against a vertex normal
    /// that averages across a crease.
    std::vector<Vec3> element_normal;
    /// The surface the geometry report measures, 3 indices per triangle, in the
    /// numbering `input_vertex` maps back to (OptimizeResult::surface_triangles).
    std::vector<std::int32_t> surface_triangles;
};

/// The share of the distance tolerances the surface guard checks its sample points against.
constexpr double kGuardBudget = 1.0 / 3.0;
/// Candidate grids span at most this many times a vertex's input one-ring reach.
constexpr double kReach = 2.0;

/// Builds the problem for `mesh` (the working copy; its elements move into
/// the topology). `input_vertex`: the caller's index of each vertex. Throws
/// InputError / OptionError for meshes and options it cannot optimise.
Problem build_problem(Mesh& mesh, const OptimizeOptions& options, const std::vector<std::int32_t>& input_vertex,
                      PhaseClock& clock);

/// Orthonormal in-plane axes with e1 x e2 = n; exact for axis-aligned planes.
std::array<Vec3, 2> plane_axes(const Vec3& n);

}  // namespace dmo
