#pragma once
// Keeps sliding vertices close to the INPUT surface. The estimated surface
// interpolates the input vertices, but a quadratic patch fitted on a coarse or
// noisy one-ring can bend away from the input triangles a short distance from
// its vertex; a candidate is admissible only if it lies within `tolerance`
// times the local edge length of the input triangles around its nearest
// original vertex (its two-ring of faces), and so must the midpoints of the
// edges and the centroids of the surface triangles it would form with its
// neighbours (flat triangles must not cut through the input's creases); and
// the input vertices its triangles covered must stay within the tolerance of
// them (the other direction of the distance). This bounds the Hausdorff
// distance between input and output surfaces both ways by construction.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/point_triangle.hpp"
#include "mesh/topology.hpp"

namespace dmo {

class SurfaceGuard {
public:
    /// `tolerance` is relative to the local edge length; `cap` is an absolute
    /// bound (long CAD triangles would otherwise allow large deviations).
    SurfaceGuard(const std::vector<Vec3>& points, std::vector<std::int32_t> triangles, double tolerance, double cap)
        : points_(points), triangles_(std::move(triangles)), tolerance_(tolerance) {
        faces_ = build_topology(ElementType::Triangle, triangles_, points_.size()).vertex_elements;
        limit2_.assign(points_.size(), 0.0);
        for (std::size_t v = 0; v < points_.size(); ++v) {
            double sum = 0;
            int count = 0;
            for (std::int32_t f : faces_.row(v))
                for (int j = 0; j < 3; ++j) {
                    const std::int32_t w = triangles_[3 * static_cast<std::size_t>(f) + j];
                    if (w != static_cast<std::int32_t>(v)) sum += norm(points_[w] - points_[v]), ++count;
                }
            const double h = count ? sum / count : 0.0;
            const double limit = std::min(tolerance_ * h, cap);
            limit2_[v] = limit * limit;
        }
        build_two_rings();
    }

    /// True when vertex v may move to x: x and the edge midpoints and centroids
    /// of v's surface triangles (with neighbours at `current` positions) lie near
    /// the input faces around original vertex k.
    bool admissible(std::int32_t k, std::int32_t v, const Vec3& x, const std::vector<Vec3>& current) const {
        if (!near(k, x)) return false;
        for (std::int32_t f : faces_.row(static_cast<std::size_t>(v))) {
            const std::size_t i = 3 * static_cast<std::size_t>(f);
            int slot = 0;
            while (triangles_[i + slot] != v) ++slot;
            const Vec3& a = current[triangles_[i + (slot + 1) % 3]];
            const Vec3& b = current[triangles_[i + (slot + 2) % 3]];
            if (!near(k, 0.5 * (x + a)) || !near(k, 0.5 * (x + b)) || !near(k, (1.0 / 3.0) * (x + a + b))) return false;
        }
        return keeps_input_vertices_covered(v, x, current);
    }

    /// The distance bound around original vertex k.
    double limit(std::int32_t k) const { return std::sqrt(limit2_[static_cast<std::size_t>(k)]); }

    /// True when x lies within the tolerance of the input faces of the two-ring of original vertex k.
    bool near(std::int32_t k, const Vec3& x) const {
        const double limit2 = limit2_[static_cast<std::size_t>(k)];
        for (std::int32_t f : two_ring_.row(static_cast<std::size_t>(k)))
            if (near_face(f, x, limit2)) return true;
        return false;
    }

private:
    // The other direction of the distance: an input vertex w (v itself or a
    // neighbour) that lies within its tolerance of the current triangles around
    // w must stay so when v moves to x. Every input vertex starts on its own
    // fan, so by induction it stays within tolerance of the output surface and
    // the Hausdorff distance is bounded both ways (a point that its fan no
    // longer covers has been left to other faces and is not checked here).
    bool keeps_input_vertices_covered(std::int32_t v, const Vec3& x, const std::vector<Vec3>& current) const {
        const auto fan_distance2 = [&](std::int32_t w, const Vec3& at) {  // input w to its fan, v at `at`
            const Vec3& p = points_[static_cast<std::size_t>(w)];
            double best = std::numeric_limits<double>::infinity();
            for (std::int32_t f : faces_.row(static_cast<std::size_t>(w))) {
                const std::size_t i = 3 * static_cast<std::size_t>(f);
                Vec3 c[3];
                for (int j = 0; j < 3; ++j) c[j] = triangles_[i + j] == v ? at : current[triangles_[i + j]];
                best = std::min(best, point_triangle_distance2(p, c[0], c[1], c[2]));
            }
            return best;
        };
        const auto check = [&](std::int32_t w) {
            const double limit2 = limit2_[static_cast<std::size_t>(w)];
            return fan_distance2(w, x) <= limit2 || fan_distance2(w, current[static_cast<std::size_t>(v)]) > limit2;
        };
        if (!check(v)) return false;
        for (std::int32_t f : faces_.row(static_cast<std::size_t>(v)))
            for (int j = 0; j < 3; ++j) {
                const std::int32_t w = triangles_[3 * static_cast<std::size_t>(f) + j];
                if (w != v && !check(w)) return false;  // a neighbour seen from two faces is checked twice: harmless
            }
        return true;
    }

    // Per vertex: the faces of its two-ring, each once, its own faces first
    // (where an admissible point is found soonest).
    void build_two_rings() {
        std::vector<std::int32_t> mark(triangles_.size() / 3, -1);
        two_ring_.offsets.assign(points_.size() + 1, 0);
        for (std::size_t v = 0; v < points_.size(); ++v) {
            const auto vi = static_cast<std::int32_t>(v);
            auto add = [&](std::int32_t f) {
                if (mark[static_cast<std::size_t>(f)] != vi) mark[static_cast<std::size_t>(f)] = vi, two_ring_.items.push_back(f);
            };
            for (std::int32_t f : faces_.row(v)) add(f);
            for (std::int32_t f : faces_.row(v))
                for (int j = 0; j < 3; ++j)
                    for (std::int32_t g : faces_.row(static_cast<std::size_t>(triangles_[3 * static_cast<std::size_t>(f) + j]))) add(g);
            two_ring_.offsets[v + 1] = static_cast<std::int32_t>(two_ring_.items.size());
        }
    }

    bool near_face(std::int32_t f, const Vec3& x, double limit2) const {
        const std::size_t i = 3 * static_cast<std::size_t>(f);
        return point_triangle_distance2(x, points_[triangles_[i]], points_[triangles_[i + 1]], points_[triangles_[i + 2]]) <= limit2;
    }

    std::vector<Vec3> points_;  ///< input positions (a copy: the mesh moves)
    std::vector<std::int32_t> triangles_;
    double tolerance_;
    Csr faces_;
    Csr two_ring_;
    std::vector<double> limit2_;
};

}  // namespace dmo
