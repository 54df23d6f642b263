#pragma once
// The estimated surface of an input triangle mesh (Zint, Lunz, Grosso,
// IMR 2019, sections 2.1-2.2): what the surface optimizer moves vertices on.
//
// Built once from the ORIGINAL surface and never updated. It provides
//   - feature detection: feature edges (dihedral angle, boundary, non-manifold,
//     user-tagged, orientation seams) and a kind per vertex: Smooth (moves on
//     the surface), Feature (slides on a feature curve) or Corner (fixed);
//   - a Monge frame per original vertex and local quadratic patches
//     w = a u^2 + b uv + c v^2 (one per vertex, one per sector at feature
//     vertices), blended by inverse squared distance (eq. 13) into a smooth,
//     vertex-interpolating surface that does not blend across features;
//   - feature lines: chains of Feature vertices, each with its two feature
//     neighbours (the optimizer slides them on the input's feature polylines);
//   - nearest-original-vertex queries (greedy walk with a certified exit and an
//     exact k-d tree fallback).
//
// Conventions
//   - Vertex and triangle indices are those of the input. Degenerate triangles
//     (a repeated vertex index) are ignored for topology and geometry.
//   - Orientation: each connected component of triangles (across manifold
//     edges) is oriented consistently, keeping the orientation of the majority
//     of its input triangles; a consistently oriented input is never changed.
//     Frame normals and surface_normal() follow that orientation; face_normal()
//     follows each input triangle as given. An edge that cannot be oriented
//     consistently (a Moebius seam) is a feature edge.
//   - Lengths: every tolerance is relative to h_k, the mean length of the edges
//     at original vertex k (edge_scale()), so results do not depend on units.
//   - All const methods are thread-safe (no caches, no global state) and
//     deterministic: nothing depends on thread count, hash order or addresses.
//
// Sectors. The faces around a vertex, split at its feature edges, form its
// sectors (faces connected through non-feature edges at the vertex). A Smooth
// vertex has exactly one sector. Every sector of every vertex gets its own
// frame and quadratic patch fitted to the vertices of that sector only (the
// paper's Fig. 6 uses tangent planes; SurfaceModelOptions::sector_patches =
// false restores them). A patch blends only with the patches facing it: for
// each face of the sector and each other vertex j of the face, the patch of j's
// sector that contains the face. So a Smooth vertex next to a crease uses the
// crease vertices' patches on its own side only.
//
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "dmo/mesh.hpp"
#include "mesh/surface_topology.hpp"
#include "mesh/topology.hpp"
#include "surface/kd_tree.hpp"

namespace dmo {

struct SurfaceModelOptions {
    double feature_angle = 40.0;  ///< degrees: an edge whose two face normals differ by more is a feature edge
    /// Stop after orienting the faces and detecting the feature edges (for a
    /// first look at the creases: no frames, patches or search structures);
    /// SurfaceModel::complete() then finishes the model with chosen feature edges.
    bool features_only = false;
    double corner_angle = 40.0;   ///< degrees: a feature line turning by more at a vertex makes the vertex a Corner
    /// The paper's rule (section 2.2): the Feature vertices of a face made only
    /// of Feature/Corner vertices become Corners. Off by default: it freezes whole
    /// feature lines on coarse meshes (a strip one face wide between two lines,
    /// a cube with 2 x 2 cells per side) and is not needed for geometric
    /// consistency here, because Feature vertices stay on their own curve
    /// whatever their neighbours do, and the configuration it guards against
    /// (two feature edges of a vertex in one face) is already a Corner.
    bool freeze_feature_faces = false;
    /// Tilt smooth frames to the tangent plane of a weighted 2-jet fitted to the
    /// one- and two-ring (Cazals-Pouget), where well posed; otherwise (and when
    /// false) the angle-weighted normal is kept. Improves normals on irregular meshes.
    bool refine_normals = true;
    /// Quadratic patches on the sectors of Feature/Corner vertices; false: tangent planes (paper, Fig. 6).
    bool sector_patches = true;
    int threads = 0;  ///< threads for construction (patch fits, search radii); 0 = all. Results do not depend on it.
};

enum class SurfaceVertexKind : std::uint8_t {
    Smooth,   ///< no feature edge, one sector: moves on the estimated surface
    Feature,  ///< exactly two feature edges (not in one face, turn below corner_angle): slides on a curve
    Corner,   ///< fixed: 1 or >= 3 feature edges, sharp turn, user corner, non-manifold fan, isolated vertex
};

/// Local Monge frame: origin, unit normal, unit tangents with t2 = normal x t1.
struct Frame {
    Vec3 origin{}, normal{0, 0, 1}, t1{1, 0, 0}, t2{0, 1, 0};
};

struct SurfaceModelCounts {
    std::size_t smooth = 0, feature = 0, corner = 0;  ///< vertices by kind
    std::size_t feature_edges = 0;                    ///< all feature edges
    std::size_t boundary_edges = 0;                   ///< edges with one face
    std::size_t non_manifold_edges = 0;               ///< edges with more than two faces
    std::size_t seam_edges = 0;                       ///< manifold edges that could not be oriented consistently
    std::size_t user_edges_ignored = 0;               ///< user feature edges that are not edges of the triangulation
    std::size_t reoriented_faces = 0;                 ///< input triangles flipped internally for a consistent orientation
    std::size_t degenerate_faces = 0;                 ///< triangles with a repeated vertex (ignored)
    std::size_t feature_lines = 0;                    ///< chains of Feature vertices (open ones end at Corners)
};

class SurfaceModel {
public:
    /// `points`: original positions. `triangles`: 3 vertex indices each.
    /// `user_feature_edges`: vertex pairs (e.g. Medit Ridges, edges between 2D
    /// entities); pairs that are not triangle edges are ignored (counted).
    /// `user_corners`: vertices that are Corners. Boundary and non-manifold edges
    /// are always feature edges. Throws InputError on indices out of range, a
    /// triangle list not a multiple of 3 or non-finite coordinates.
    SurfaceModel(std::vector<Vec3> points, std::vector<std::int32_t> triangles, const SurfaceModelOptions& options = {},
                 std::vector<std::int32_t> user_feature_edges = {}, std::vector<std::int32_t> user_corners = {});

    /// Finishes a model built with `features_only`: the feature edges become
    /// `feature_edges` (vertex pairs; plus boundary, non-manifold and seam edges)
    /// when `options.feature_angle` is 180, else those of the angle plus the pairs
    /// given; then sectors, kinds, feature lines, patches and search structures are built.
    /// The result equals a model constructed with the same arguments.
    void complete(const SurfaceModelOptions& options, const std::vector<std::int32_t>& feature_edges,
                  const std::vector<std::int32_t>& user_corners);

    std::size_t vertex_count() const { return points_.size(); }
    const std::vector<Vec3>& points() const { return points_; }
    const std::vector<std::int32_t>& triangles() const { return triangles_; }  ///< as given
    const SurfaceModelCounts& counts() const { return counts_; }

    SurfaceVertexKind kind(std::int32_t v) const { return kind_[static_cast<std::size_t>(v)]; }
    /// Frame of original vertex k: origin = original position, normal = angle-weighted
    /// face normal (refined by the jet fit for Smooth vertices, see options); for a
    /// vertex without faces (a tet mesh's interior), the frame of normal +z.
    Frame frame(std::int32_t k) const {
        const auto ks = static_cast<std::size_t>(k);
        if (kind_[ks] == SurfaceVertexKind::Smooth) return patches_[static_cast<std::size_t>(patch_begin_[ks])].frame;
        const std::int32_t slot = frame_slot_[ks];
        return slot >= 0 ? other_frames_[static_cast<std::size_t>(slot)] : plain_frame(ks);
    }
    /// h_k: mean length of the original edges at k (positive; a global fallback for isolated vertices).
    double edge_scale(std::int32_t k) const { return scale_[static_cast<std::size_t>(k)]; }
    /// Largest original distance from k to a one-ring neighbour (the DMO grid extent).
    double reach(std::int32_t k) const { return reach_[static_cast<std::size_t>(k)]; }

    /// (u, v) of x in k's frame: tangential components of x - o_k (Phi_k^-1).
    std::array<double, 2> parameters(std::int32_t k, const Vec3& x) const;

    /// Eq. 13: the point of the estimate above o_k + u t1 + v t2. The point x on
    /// k's own patch is blended with the points above x on the facing patches of
    /// k's one-ring, weights 1 / (|x - o_i|^2 / h_k^2 + 1e-20). surface_point(k, 0, 0)
    /// is exactly o_k. For a Feature/Corner k the patch is that of the sector
    /// containing the direction (u, v) (projected fan); a vertex without faces
    /// gives the tangent plane. Accurate within about the one-ring of k.
    Vec3 surface_point(std::int32_t k, double u, double v) const;
    /// The point of k's own patch at (u, v), without the blend: agrees with
    /// surface_point at k and to second order around it; a cheap approximation.
    Vec3 patch_surface_point(std::int32_t k, double u, double v) const;
    /// surface_point(k, us[i], vs[i]) for i < m into out[i]: a Smooth k blends
    /// all m points over its one blend set at once (vectorised across points).
    void surface_points(std::int32_t k, const double* us, const double* vs, int m, Vec3* out) const;
    /// patch_surface_point(k, us[i], vs[j]) into out[i * nv + j] for the grid
    /// of us x vs: one patch for a Smooth k, so the loop runs vectorised.
    void patch_surface_grid(std::int32_t k, const double* us, int nu, const double* vs, int nv, Vec3* out) const;
    /// Unit normal there: the blend (same weights) of the normals of the patches
    /// at their points; equals frame(k).normal at (0, 0). Oriented as frame normals.
    Vec3 surface_normal(std::int32_t k, double u, double v) const;

    /// Feature neighbour i (0 forward, 1 backward) of a Feature vertex; -1 otherwise.
    std::int32_t feature_neighbor(std::int32_t k, int i) const {
        return fnb_[2 * static_cast<std::size_t>(k) + static_cast<std::size_t>(i)];
    }

    /// The original vertex nearest to x (ties: lowest index). With same_kind and a
    /// valid hint, only vertices of the hint's class count: Smooth: the Smooth
    /// vertices of the same surface part (faces connected across non-feature
    /// edges); Feature: those of the same feature line; Corner: all Corners.
    /// Otherwise (same_kind false, or hint out of range) all vertices count.
    /// Only vertices of at least one triangle are candidates (a tet mesh's model
    /// holds all its points; the interior ones are not on the surface).
    /// A greedy walk over the original one-ring graph from `hint` (when x is within
    /// 4 one-ring extents of it; else the tree answers directly) is accepted
    /// when certified (|x - o_c| below half the distance from o_c to the nearest
    /// class member outside its one-ring, which proves it nearest); otherwise an
    /// exact k-d tree query answers. Always returns the exact nearest member
    /// (-1 for an empty model or one without triangles; a hint without faces
    /// returns itself).
    std::int32_t nearest_original(const Vec3& x, std::int32_t hint, bool same_kind = true) const;

    /// The surface's adjacency (shared with the surface guard).
    const SurfaceTopology& topology() const { return topology_; }
    /// Feature edges as vertex pairs (a < b), sorted.
    const std::vector<std::int32_t>& feature_edges() const { return feature_edges_; }
    /// The (non-degenerate) input triangles at edge (a, b); empty when it is not an edge.
    std::span<const std::int32_t> edge_faces(std::int32_t a, std::int32_t b) const;
    /// Unit normal of input triangle f in its given orientation (zero if degenerate).
    Vec3 face_normal(std::int32_t f) const;
    /// Whether input triangle f is flipped in the internal consistent orientation.
    bool face_reoriented(std::int32_t f) const { return flipped_[static_cast<std::size_t>(f)] != 0; }

private:
    struct Patch {
        Frame frame;
        double a = 0, b = 0, c = 0;  ///< w = a u^2 + b uv + c v^2
        std::int32_t vertex = -1;
    };
    /// The point of patch p above the point at offset e from its frame's origin:
    /// one formula for the one-point maps and the vectorised loops (surface_model.cpp).
    static void point_above(const Patch& p, const double (&e)[3], double (&out)[3]);

    // Construction steps (surface_model.cpp / surface_features.cpp).
    void orient_faces();
    void detect_features(const SurfaceModelOptions& options, const std::vector<std::int32_t>& user_edges);
    void build_sectors();
    void classify_vertices(const SurfaceModelOptions& options, const std::vector<std::int32_t>& user_corners);
    void build_feature_lines();
    void build_frames_and_patches(const SurfaceModelOptions& options);
    void build_blend_sets();
    void build_search(int threads);
    void finish(const SurfaceModelOptions& options, const std::vector<std::int32_t>& user_corners);  ///< after detect_features
    struct FitScratch;  ///< per-thread buffers of fit_sector
    Vec3 fan_normal(std::size_t k, std::span<const std::int32_t> fan) const;
    Patch fit_sector(std::size_t k, std::int32_t s, const SurfaceModelOptions& options, FitScratch& scratch) const;

    // Evaluation helpers.
    Vec3 patch_point(const Patch& p, const Vec3& x) const;
    Vec3 patch_normal(const Patch& p, const Vec3& x) const;
    std::int32_t patch_for_direction(std::int32_t k, double u, double v) const;
    Vec3 blend(std::int32_t patch, const Vec3& x, bool normal, double inv_h2) const;
    std::int32_t walk_nearest(const Vec3& x, std::int32_t start, std::int32_t cls) const;
    bool is_neighbor(std::int32_t a, std::int32_t b) const;
    std::int32_t face_edge(std::int32_t f, std::int32_t a, std::int32_t b) const;  ///< edge id of (a, b) in face f, -1 if none

    std::vector<Vec3> points_;
    std::vector<std::int32_t> triangles_;   ///< as given
    std::vector<std::int32_t> oriented_;    ///< internal consistent orientation (3 per face)
    std::vector<std::uint8_t> flipped_;     ///< per face
    std::vector<Vec3> face_unit_;           ///< unit normals of oriented faces (zero when zero area)
    SurfaceTopology topology_;              ///< faces per vertex, one-rings, edges (degenerate faces left out)

    // Per edge of topology_.edges:
    std::vector<std::uint8_t> edge_feature_;
    std::vector<std::uint8_t> edge_seam_;
    std::vector<std::int32_t> feature_edges_;

    // Sectors: per vertex-face slot (layout of topology_.vertex_faces), the local sector index.
    std::vector<std::int32_t> slot_sector_;
    std::vector<std::int32_t> sector_count_;
    std::vector<std::int32_t> face_part_;  ///< surface part (faces connected across non-feature edges)

    std::vector<SurfaceVertexKind> kind_;
    // Vertex frames: a Smooth vertex's is its patch's (not stored twice); the
    // other vertices with faces keep theirs in other_frames_[frame_slot_[k]]
    // vertices without faces (-1)
    // have the plain frame at their position.
    std::vector<std::int32_t> frame_slot_;
    std::vector<Frame> other_frames_;
    Frame plain_frame(std::size_t k) const;
    std::vector<double> scale_, reach_;

    // Patches: those of vertex k are patch_begin_[k] .. patch_begin_[k+1]-1, one per sector.
    std::vector<Patch> patches_;
    std::vector<std::int32_t> patch_begin_;
    Csr blend_;  ///< per patch: the patches it blends with (itself first)

    // Feature lines.
    std::vector<std::int32_t> fnb_;   ///< 2 per vertex: feature neighbours (forward, backward), -1 when not Feature
    std::vector<std::int32_t> line_;  ///< per vertex: feature line id, -1 when not Feature
    std::vector<std::uint8_t> line_closed_;

    // Nearest-vertex search.
    std::vector<std::int32_t> class_;  ///< per vertex: search class
    std::vector<KdTree> class_tree_;   ///< per class; empty for a class asked through all_tree_
    KdTree all_tree_;
    /// Nearest member of class `cls` with keep(i) below bound2: through the
    /// class's tree, or through all_tree_ filtered by class when the class
    /// holds nearly every surface vertex (a second tree of nearly the same
    /// points would cost its build and memory). Same answer either way.
    template <class Keep>
    KdTree::Hit class_nearest(std::int32_t cls, const Vec3& x, Keep&& keep, double bound2) const {
        const KdTree& tree = class_tree_[static_cast<std::size_t>(cls)];
        if (!tree.empty()) return tree.nearest(x, keep, bound2);
        return all_tree_.nearest(x, [&](std::int32_t i) { return class_[static_cast<std::size_t>(i)] == cls && keep(i); }, bound2);
    }
    std::vector<double> class_radius2_, all_radius2_;  ///< per vertex: squared certified radius

    SurfaceModelCounts counts_;
    bool finished_ = false;  ///< frames, patches and search structures built
    int threads_ = 0;        ///< for the parallel construction steps (SurfaceModelOptions::threads)
};

}  // namespace dmo
