#pragma once
// How far an optimised surface moved from the input: two-sided sampled
// distances between triangle surfaces (Hausdorff and area-weighted mean), the
// enclosed volume and the area. Exact point-to-triangle distances, a bounding
// volume hierarchy over the target triangles, deterministic for any thread
// count (per-sample results are reduced serially, in order).
#include <array>
#include <cstdint>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

struct DeviationOptions {
    /// Average number of interior samples per triangle. Each triangle f gets
    /// r_f^2 samples (the centroids of its regular r_f x r_f subdivision),
    /// r_f = round(sqrt(samples_per_triangle * T * area_f / area)) clamped to [1, 64],
    /// so the density is uniform over the surface; every vertex is a sample too.
    double samples_per_triangle = 4.0;
    int threads = 0;  ///< worker threads; 0 = all hardware threads
};

struct SurfaceDeviation {
    double max_distance = 0;                  ///< max(max_a_to_b, max_b_to_a): the sampled two-sided Hausdorff distance
    double mean_distance = 0;                 ///< area-weighted mean over both surfaces
    double max_a_to_b = 0, max_b_to_a = 0;    ///< one-sided maxima (vertices and interior samples)
    double mean_a_to_b = 0, mean_b_to_a = 0;  ///< one-sided area-weighted means (interior samples)
    double rms_distance = 0;                  ///< area-weighted root mean square over both surfaces
    std::size_t samples = 0;                  ///< distance queries made (both sides)
};

/// Distances from samples of surface A (points pa, triangles tria, 3 indices
/// each) to surface B and back. Triangles with a repeated vertex are skipped;
/// an empty side gives infinite distances (both empty: zeros).
SurfaceDeviation two_sided_distance(const std::vector<Vec3>& pa, const std::vector<std::int32_t>& tria,
                                    const std::vector<Vec3>& pb, const std::vector<std::int32_t>& trib,
                                    const DeviationOptions& options = {});

/// Signed volume enclosed by a closed, consistently oriented triangle surface
/// (divergence theorem, relative to the vertex centroid; positive when outward).
double enclosed_volume(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles);

/// Total triangle area.
double surface_area(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles);

/// Closest-point queries on a fixed triangle set (a BVH of axis-aligned boxes).
/// Const queries are thread-safe.
class TriangleDistance {
public:
    TriangleDistance(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles);
    struct Hit {
        double dist2 = 0;            ///< squared distance (infinity when there are no triangles)
        std::int32_t triangle = -1;  ///< index into the input triangles
        Vec3 point{};                ///< closest point
    };
    /// Closest point of the triangle set to x; `hint` (a triangle, or -1) only
    /// seeds the search bound and never changes the distance found.
    Hit closest(const Vec3& x, std::int32_t hint = -1) const;
    bool empty() const { return tris_.empty(); }

    /// For queries on a triangle (a, b, c) that corresponds to this set's
    /// triangle `face` (the same surface after small moves): the triangles that
    /// can be nearest to any point of (a, b, c), `face` first, into `out`
    /// (internal slots for closest_of). A point's distance to `face` is convex,
    /// so it is largest at a corner; any nearer triangle lies within that of the
    /// triangle's box. False when `face` was skipped (degenerate).
    bool candidates(std::int32_t face, const Vec3& a, const Vec3& b, const Vec3& c, std::vector<std::int32_t>& out) const;
    /// closest(x) when `slots` (from candidates()) holds every triangle that can be nearest to x.
    Hit closest_of(const Vec3& x, const std::vector<std::int32_t>& slots) const;

private:
    struct Node {
        Vec3 lo{}, hi{};
        std::int32_t begin = 0, end = 0;  ///< range of triangles (tree order)
        std::int32_t left = -1;           ///< children left, left + 1; -1 for a leaf
    };
    /// Partitions `order` (kept triangles) into the subtree at `slot`;
    /// corner(kept, k) is corner k of a kept triangle.
    template <class Corner>
    void build(std::vector<std::int32_t>& order, const std::vector<Vec3>& centroids, const Corner& corner, std::int32_t slot,
               std::int32_t begin, std::int32_t end, int depth);
    void consider(std::int32_t slot, const Vec3& x, Hit& best) const;
    std::vector<std::array<Vec3, 3>> tris_;  ///< corner positions of the kept triangles, in tree order
    std::vector<std::int32_t> ids_;          ///< input index per kept triangle (tree order)
    std::vector<std::int32_t> slot_of_;      ///< input triangle -> kept index, -1 when skipped
    std::vector<Node> nodes_;
};

/// Exact closest point of triangle (a, b, c) to p (degenerate triangles included).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace dmo
