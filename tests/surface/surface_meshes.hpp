#pragma once
// Generated triangle surfaces for the surface-model and deviation tests.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "dmo/mesh.hpp"
#include "mesh/vec.hpp"

namespace dmo::test {

struct Surface {
    std::vector<Vec3> points;
    std::vector<std::int32_t> triangles;
};

/// Icosphere of `radius`, `level` midpoint subdivisions, outward oriented.
inline Surface icosphere(int level, double radius = 1.0) {
    Surface s;
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    s.points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    s.triangles = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4,  11, 10, 2,  10, 7, 6, 7, 1, 8,
                   3, 9,  4, 3, 4, 2, 3, 2, 6, 3, 6, 8,  3, 8,  9,  4, 9, 5, 2, 4,  11, 6,  2,  10, 8,  6, 7, 9, 8, 1};
    for (auto& p : s.points) p = normalized(p);
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> mid;
        auto midpoint = [&](std::int32_t a, std::int32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            s.points.push_back(normalized(0.5 * (s.points[static_cast<std::size_t>(a)] + s.points[static_cast<std::size_t>(b)])));
            const auto id = static_cast<std::int32_t>(s.points.size() - 1);
            mid.emplace(key, id);
            return id;
        };
        std::vector<std::int32_t> next;
        for (std::size_t f = 0; f < s.triangles.size(); f += 3) {
            const std::int32_t a = s.triangles[f], b = s.triangles[f + 1], c = s.triangles[f + 2];
            const std::int32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        s.triangles = std::move(next);
    }
    for (auto& p : s.points) p = radius * p;
    return s;
}

/// Moves every vertex of a unit-radius sphere mesh tangentially by up to
/// `amount` times the local spacing `h`, then back onto the sphere.
inline void jitter_on_sphere(Surface& s, double amount, double h, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& p : s.points) {
        const Vec3 d{u(rng), u(rng), u(rng)};
        const Vec3 tangential = d - dot(d, p) * p;
        p = normalized(p + (amount * h) * tangential);
    }
}

/// Surface of the unit cube [0,1]^3 with n x n cells per side (each split along
/// the same diagonal), shared vertices merged, outward oriented.
inline Surface cube_surface(int n) {
    Surface s;
    std::map<std::array<int, 3>, std::int32_t> index;
    auto vertex = [&](std::array<int, 3> ijk) {
        const auto it = index.find(ijk);
        if (it != index.end()) return it->second;
        s.points.push_back({ijk[0] / double(n), ijk[1] / double(n), ijk[2] / double(n)});
        const auto id = static_cast<std::int32_t>(s.points.size() - 1);
        index.emplace(ijk, id);
        return id;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    auto at = [&](int di, int dj) {
                        std::array<int, 3> ijk{};
                        ijk[static_cast<std::size_t>(axis)] = side * n;
                        ijk[static_cast<std::size_t>(a1)] = i + di;
                        ijk[static_cast<std::size_t>(a2)] = j + dj;
                        return vertex(ijk);
                    };
                    std::int32_t q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
                    // (a1, a2, axis) is right-handed: ccw in (a1, a2) faces +axis.
                    if (side == 0) std::swap(q[1], q[3]);
                    s.triangles.insert(s.triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
                }
        }
    return s;
}

/// Open cylinder of radius r around the z axis, z in [0, height], `rings` + 1
/// circles of `segments` vertices, outward oriented; boundary circles at both ends.
inline Surface open_cylinder(int segments, int rings, double r = 1.0, double height = 1.0) {
    Surface s;
    for (int k = 0; k <= rings; ++k)
        for (int i = 0; i < segments; ++i) {
            const double phi = 2 * std::numbers::pi * i / segments;
            s.points.push_back({r * std::cos(phi), r * std::sin(phi), height * k / rings});
        }
    auto id = [&](int i, int k) { return static_cast<std::int32_t>(k * segments + (i % segments)); };
    for (int k = 0; k < rings; ++k)
        for (int i = 0; i < segments; ++i)
            s.triangles.insert(s.triangles.end(),
                               {id(i, k), id(i + 1, k), id(i + 1, k + 1), id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    return s;
}

/// Closed cylinder: the open cylinder plus two caps made of `cap_rings`
/// concentric rings (same `segments`) around a centre vertex, outward oriented.
inline Surface capped_cylinder(int segments, int rings, int cap_rings, double r = 1.0, double height = 1.0) {
    Surface s = open_cylinder(segments, rings, r, height);
    for (int top = 0; top < 2; ++top) {
        const double z = top ? height : 0.0;
        const std::int32_t rim = top ? static_cast<std::int32_t>(rings * segments) : 0;
        std::vector<std::int32_t> previous(static_cast<std::size_t>(segments));
        for (int i = 0; i < segments; ++i) previous[static_cast<std::size_t>(i)] = rim + i;
        for (int j = cap_rings - 1; j >= 0; --j) {
            std::vector<std::int32_t> ring(static_cast<std::size_t>(segments));
            if (j == 0) {
                s.points.push_back({0, 0, z});
                ring.assign(static_cast<std::size_t>(segments), static_cast<std::int32_t>(s.points.size() - 1));
            } else {
                for (int i = 0; i < segments; ++i) {
                    const double phi = 2 * std::numbers::pi * (i + 0.5 * ((cap_rings - j) % 2)) / segments,
                                 rr = r * j / cap_rings;
                    s.points.push_back({rr * std::cos(phi), rr * std::sin(phi), z});
                    ring[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(s.points.size() - 1);
                }
            }
            for (int i = 0; i < segments; ++i) {
                const auto i0 = static_cast<std::size_t>(i), i1 = static_cast<std::size_t>((i + 1) % segments);
                // Top cap faces +z: (outer i, outer i+1, inner) is ccw seen from above.
                std::array<std::int32_t, 3> t0{previous[i0], previous[i1], ring[i1]}, t1{previous[i0], ring[i1], ring[i0]};
                if (!top) std::swap(t0[1], t0[2]), std::swap(t1[1], t1[2]);
                s.triangles.insert(s.triangles.end(), t0.begin(), t0.end());
                if (j > 0) s.triangles.insert(s.triangles.end(), t1.begin(), t1.end());
            }
            previous = ring;
        }
    }
    return s;
}

/// A flat n x n grid of the square [0, size]^2 at height z (normal +z).
inline Surface flat_grid(int n, double size, double z) {
    Surface s;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) s.points.push_back({size * i / n, size * j / n, z});
    auto id = [&](int i, int j) { return static_cast<std::int32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            s.triangles.insert(s.triangles.end(),
                               {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    return s;
}

}  // namespace dmo::test
