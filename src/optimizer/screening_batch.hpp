#pragma once
// Shared by the fast evaluators: candidates as a single-precision structure of
// arrays, relative to the vertex and scaled to its one-ring size, so that the
// screened values are O(1) whatever the mesh units.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

struct ScreeningBatch {
    std::vector<float> x, y, z, r2;  ///< scaled offsets and `quadratic` * |offset|^2

    void load(const Vec3* xs, std::size_t n, const Vec3& origin, double inv_scale, float quadratic) {
        x.resize(n), y.resize(n), z.resize(n), r2.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = static_cast<float>((xs[i][0] - origin[0]) * inv_scale);
            y[i] = static_cast<float>((xs[i][1] - origin[1]) * inv_scale);
            z[i] = static_cast<float>((xs[i][2] - origin[2]) * inv_scale);
            r2[i] = quadratic * (x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
        }
    }
};

/// 1 / sqrt of the largest `k` (the constant part of sum l^2) of the elements:
/// the inverse of the one-ring length scale.
template <class Elements>
double inverse_ring_scale(const Elements& elements) {
    double largest = 0;
    for (const auto& e : elements) largest = std::max(largest, e.k);
    return largest > 0 ? 1.0 / std::sqrt(largest) : 1.0;
}

}  // namespace dmo
