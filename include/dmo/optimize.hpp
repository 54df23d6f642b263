#pragma once
// Discrete Mesh Optimization (Zint, Lunz, Grosso, IMR 2019, Algorithm 1):
// each free vertex is moved to the best of an n x n (x n) grid of candidate
// positions in its parameter space if that strictly improves its quality (the
// minimum over its elements); the grid shrinks by 2/(n-1) per level and is
// re-centred without shrinking when the best candidate lies on its border.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "dmo/metrics.hpp"
#include "dmo/mesh.hpp"
#include "dmo/given_surface.hpp"
#include "dmo/options.hpp"

#include <memory>

namespace dmo {

enum class BoundaryMode {
    Fixed,  ///< boundary vertices never move
    Slide,  ///< boundary vertices move along the boundary (planar: the boundary polyline; tets: the estimated
            ///< boundary surface and its feature curves); corners stay
};

// Defaults from the option table (dmo/options.hpp): each is spelled once, there.
struct OptimizeOptions {
    Metric metric = Metric::MeanRatio;  ///< quality metric to maximise the minimum of
    UserMetric user_metric;             ///< when set, used instead of `metric` (general path)
    int grid = option_default<int>("grid");  ///< candidates per axis n (>= 3)
    int depth = option_default<int>("depth");  ///< grid shrinks per vertex update (n_greedy of Algorithm 1: depth + 1 grid levels)
    double initial_scale = option_default<double>("initial_scale");  ///< initial grid half-extent as a fraction of the one-ring extent
    int max_recenters = option_default<int>("max_recenters");  ///< bound on border re-centrings per vertex update
    int max_iterations = option_default<int>("max_iterations");  ///< cap on sweeps over the mesh
    /// Convergence: stop when no vertex moved more than `tolerance` times its
    /// local edge length, or when, over `stall_sweeps` sweeps, the minimum
    /// quality of the elements a move can change (those with a movable vertex)
    /// did not rise and the mean rose by less than `tolerance`.
    double tolerance = option_default<double>("tolerance");
    int stall_sweeps = option_default<int>("stall_sweeps");
    /// A vertex moves only if its quality (the minimum over its elements, in
    /// metric units) rises by more than this; 0 = any strict improvement (the
    /// paper's rule). A positive value skips negligible moves.
    double min_improvement = option_default<double>("min_improvement");
    /// After the first sweep (every movable vertex), only vertices whose quality
    /// (the minimum over their elements) is below the current minimum + `focus`
    /// are optimised: the work goes where the worst elements are, and good
    /// regions are not traded down for negligible gains. <= 0: every vertex in
    /// every sweep (the paper's sweeps).
    double focus = option_default<double>("focus");
    BoundaryMode boundary = BoundaryMode::Slide;
    /// Surface meshes: the exact surface the vertices must stay on. Without it the
    /// surface is estimated from the input mesh.
    std::shared_ptr<const GivenSurface> surface;
    /// Surface meshes: the output surface and the input surface stay within
    /// this fraction of the input's local edge length of each other, both ways
    /// (the two-sided Hausdorff distance of the whole surfaces; the surface
    /// guard checks its sample points against a third of it) ...
    double surface_tolerance = option_default<double>("surface_tolerance");
    /// ... and within this fraction of the bounding-box diagonal.
    double surface_tolerance_diagonal = option_default<double>("surface_tolerance_diagonal");
    /// The same bounds for the boundary surface of tet meshes with sliding
    /// boundaries: looser, because flat boundary tets improve only if their
    /// vertices may leave the input triangles a little (Stellar's boundary
    /// smoothing leaves them by more).
    double boundary_tolerance = option_default<double>("boundary_tolerance");
    double boundary_tolerance_diagonal = option_default<double>("boundary_tolerance_diagonal");
    /// Tet boundaries: after its search on the estimated surface, a boundary
    /// vertex is also searched along the surface normal, within the boundary
    /// tolerance (the surface guard still bounds the distance both ways), when
    /// its quality is then still below the focus band (the current minimum +
    /// `focus`; every vertex when focus <= 0): the offset is for the worst tets.
    /// false (default): boundary vertices stay on the estimated surface (flat faces stay flat).
    bool boundary_offset = option_default<bool>("boundary_offset");
    /// Sweeps after the max-min ones that minimise the sum of 1/quality^3
    /// (2D elements: 1/quality) per vertex, by descent (polish_search.hpp): no element below the mesh's 1st
    /// percentile gets worse and none falls below it, so the minimum and the
    /// lowest percentiles stay while the mean rises. 0 = none; also none with
    /// min_improvement > 0 or while elements are inverted.
    int polish_sweeps = option_default<int>("polish_sweeps");
    /// Absolute bound (mesh units) on the two-sided distance between the input
    /// and output surfaces the guard measures, beside the relative bounds; 0 = none.
    double hausdorff = option_default<double>("hausdorff");
    /// Degrees: an edge whose two face normals (planar: boundary segments) differ
    /// by more is a feature edge; a feature line turning by more makes a corner.
    double feature_angle = option_default<double>("feature_angle");
    /// Connected groups of detected feature edges with fewer edges than this, and
    /// whose mean dihedral angle is below 2 x feature_angle, are treated as
    /// tessellation noise, not features (user-tagged edges always count).
    int min_feature_edges = option_default<int>("min_feature_edges");
    int threads = option_default<int>("threads");  ///< worker threads; 0 = all hardware threads
    bool fast_path = option_default<bool>("fast_path");  ///< algebraic mean-ratio kernels (tets, planar and surface triangles); false = general path
    bool active_set = option_default<bool>("active_set");  ///< re-optimise only vertices whose one-ring moved (exact)
    /// Called after every sweep with (sweep, min quality, mean quality); may be empty.
    std::function<void(int, double, double)> progress;
};

struct SweepRecord {
    int sweep = 0;
    double min_quality = 0, mean_quality = 0;
    std::size_t updates = 0;  ///< vertex optimisations performed in the sweep
    std::size_t moved = 0;    ///< vertices that moved
    double max_relative_move = 0;
    double seconds = 0;       ///< wall time of the sweep (including its quality evaluation)
};

struct VertexCounts {
    std::size_t interior = 0;          ///< free in the volume or plane
    std::size_t boundary_sliding = 0;  ///< on a planar boundary polyline
    std::size_t surface = 0;           ///< on the (given or estimated) surface
    std::size_t feature = 0;           ///< on an estimated feature curve
    std::size_t fixed = 0, corners = 0, non_manifold = 0, user_fixed = 0;
};

struct OptimizeReport {
    int iterations = 0;               ///< sweeps performed
    std::size_t vertex_updates = 0;   ///< vertex optimisations performed (skipped vertices not counted)
    double seconds = 0;               ///< wall time: set-up, colouring and all sweeps
    double setup_seconds = 0;         ///< of which set-up: topology, roles, surface estimate, colouring
    /// The set-up by phase, in order ("renumber", "topology", "roles", "surface_model", ...), seconds each.
    std::vector<std::pair<std::string, double>> setup_phases;
    int colors = 0;
    int threads = 1;
    std::string stop_reason;          ///< "converged: ...", "stalled: ...", or "iteration cap"
    VertexCounts vertices;
    std::size_t inverted_before = 0, inverted_after = 0;  ///< elements with quality <= 0 in the input and the output
    /// The elements still inverted in the output: indices among the elements of the
    /// optimised type, in the input's order (0-based), ascending.
    std::vector<std::size_t> inverted_elements;
    std::vector<SweepRecord> history;
    std::vector<std::string> warnings;  ///< e.g. non-manifold vertices held fixed
};

/// What optimize() returns: the report, and what a caller summarising,
/// writing or comparing the result would otherwise compute again.
struct OptimizeResult {
    OptimizeReport report;
    /// The quality of every element of the optimised type, in the input's
    /// element order, at the input positions (what element_qualities() gives
    /// for the input; `user_metric`'s when set) ...
    std::vector<double> quality_before;
    /// ... and at the output positions, as the optimizer measured them: for tet
    /// and planar meshes what element_qualities() gives for the result; for
    /// surface meshes each triangle measured against its input normal
    /// (element_qualities() takes the triangle's own).
    std::vector<double> quality_after;
    /// The surface the geometry report measures, in the input's vertex
    /// numbering (3 indices per triangle): a tet mesh's boundary facets oriented
    /// outwards, a triangle mesh's triangles, each quad as two triangles; what
    /// surface_triangles() gives, without deriving the topology again.
    std::vector<std::int32_t> surface_triangles;
};

/// Optimises the vertex positions of `mesh` in place; connectivity, ids and
/// tags are untouched. Throws OptionError for invalid options and InputError
/// for meshes it cannot optimise (with the reason).
OptimizeResult optimize(Mesh& mesh, const OptimizeOptions& options = {});

}  // namespace dmo
