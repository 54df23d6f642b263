#pragma once
// Shared by the fast evaluators: candidates as a single-precision structure of
// arrays, relative to the vertex and scaled to its one-ring size, so that the
// screened values are O(1) whatever the mesh units; and the screening loop
// that prunes candidates which can no longer win.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <limits>
#include <vector>

#include "dmo/mesh.hpp"
#include "mesh/vec.hpp"

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace dmo {

/// Largest float not above `floor`, so that a screened value below it is below
/// `floor` in double too; -inf stays -inf.
inline float float_floor(double floor) {
    float f = static_cast<float>(floor);
    if (static_cast<double>(f) > floor) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

/// Per-axis offsets of a candidate grid (world units, relative to the grid's
/// origin): candidate (i, j, l) = origin + offsets[0][i] + offsets[1][j] + offsets[2][l].
template <int D>
using GridOffsets = std::array<std::array<Vec3, 64>, D>;

struct ScreeningBatch {
    std::vector<float> x, y, z, r2;  ///< scaled offsets and `quadratic` * |offset|^2

    void load(const Vec3* xs, std::size_t n, const Vec3& origin, double inv_scale, float quadratic) {
        resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = static_cast<float>((xs[i][0] - origin[0]) * inv_scale);
            y[i] = static_cast<float>((xs[i][1] - origin[1]) * inv_scale);
            z[i] = static_cast<float>((xs[i][2] - origin[2]) * inv_scale);
        }
        finish(quadratic);
    }

    /// The n^D candidates of a grid (last axis fastest), generated directly in
    /// single precision: no positions are formed in double for the screening.
    template <int D>
    void load_grid(const Vec3& base, const GridOffsets<D>& offsets, int n, double inv_scale, float quadratic) {
        const auto m = static_cast<std::size_t>(n);
        std::array<std::array<float, 64>, 3 * D> t{};  // t[3k + c][i]: component c of axis k's offset i
        for (int k = 0; k < D; ++k)
            for (std::size_t i = 0; i < m; ++i)
                for (int c = 0; c < 3; ++c)
                    t[static_cast<std::size_t>(3 * k + c)][i] =
                        static_cast<float>(((k == 0 ? base[c] : 0.0) + offsets[static_cast<std::size_t>(k)][i][c]) * inv_scale);
        std::size_t count = m;
        for (int k = 1; k < D; ++k) count *= m;
        resize(count);
        std::size_t c = 0;
        if constexpr (D == 1) {
            for (std::size_t i = 0; i < m; ++i, ++c) x[c] = t[0][i], y[c] = t[1][i], z[c] = t[2][i];
        } else if constexpr (D == 2) {
            for (std::size_t i = 0; i < m; ++i)
                for (std::size_t j = 0; j < m; ++j, ++c)
                    x[c] = t[0][i] + t[3][j], y[c] = t[1][i] + t[4][j], z[c] = t[2][i] + t[5][j];
        } else {
            for (std::size_t i = 0; i < m; ++i)
                for (std::size_t j = 0; j < m; ++j) {
                    const float bx = t[0][i] + t[3][j], by = t[1][i] + t[4][j], bz = t[2][i] + t[5][j];
                    for (std::size_t l = 0; l < m; ++l, ++c) x[c] = bx + t[6][l], y[c] = by + t[7][l], z[c] = bz + t[8][l];
                }
        }
        finish(quadratic);
    }

private:
    void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n), r2.resize(n); }
    void finish(float quadratic) {
        for (std::size_t i = 0; i < x.size(); ++i) r2[i] = quadratic * (x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
    }
};

/// Block of candidates whose running minima are still at or above `floor`?
template <std::size_t B>
bool any_alive(const float* best, float floor) {
    // One vector compare instead of a horizontal reduction (which compilers
    // emit as a chain of scalar steps).
#if defined(__AVX512F__)
    if constexpr (B % 16 == 0) {
        __mmask16 alive = 0;
        for (std::size_t i = 0; i < B; i += 16)
            alive |= _mm512_cmp_ps_mask(_mm512_loadu_ps(best + i), _mm512_set1_ps(floor), _CMP_GE_OQ);
        return alive != 0;
    }
#endif
#if defined(__AVX__)
    if constexpr (B % 8 == 0) {
        __m256 alive = _mm256_setzero_ps();
        for (std::size_t i = 0; i < B; i += 8)
            alive = _mm256_or_ps(alive, _mm256_cmp_ps(_mm256_loadu_ps(best + i), _mm256_set1_ps(floor), _CMP_GE_OQ));
        return _mm256_movemask_ps(alive) != 0;
    }
#endif
    float largest = best[0];
#pragma omp simd reduction(max : largest)
    for (std::size_t i = 0; i < B; ++i) largest = std::max(largest, best[i]);
    return largest >= floor;
}

struct ScreenedWinner {
    int index = -1;  ///< best candidate at or above the floor (lowest index among equals); -1 if none
    float value = -std::numeric_limits<float>::infinity();
};

/// Screens `count` candidates in blocks of B. `eval.template minima<L>(i0,
/// floor, best)` writes the running minima of candidates i0..i0+L-1 and may
/// stop early once all are below `floor`, returning false: a candidate's
/// minimum over the elements only decreases, so it can no longer win. With
/// `only_best` the floor rises to the best candidate so far (only the winner
/// is needed), and a block that stopped early is not looked at again (most
/// blocks: the candidate-by-candidate look costs more than their screening);
/// otherwise every candidate at or above the floor gets its exact screened
/// value in `out`.
template <std::size_t B, class Evaluator>
ScreenedWinner screen_candidates(const Evaluator& eval, std::size_t count, double floor, bool only_best,
                                 double* out = nullptr) {
    ScreenedWinner w;
    float f = float_floor(floor);
    float best[B];
    const auto take = [&](std::size_t i0, std::size_t len) {
        for (std::size_t i = 0; i < len; ++i) {
            if (out) out[i0 + i] = static_cast<double>(best[i]);
            if (best[i] >= f && best[i] > w.value) w = {static_cast<int>(i0 + i), best[i]};
        }
        if (only_best) f = std::max(f, w.value);
    };
    std::size_t i0 = 0;
    for (; i0 + B <= count; i0 += B)
        if (eval.template minima<B>(i0, f, best) || out) take(i0, B);
    for (; i0 < count; ++i0)
        if (eval.template minima<1>(i0, f, best) || out) take(i0, 1);
    return w;
}

/// The screening entry points shared by the fast evaluators. `Derived`
/// provides `static constexpr float kQuadratic` (the |y|^2 coefficient of
/// sum l^2) and `template <std::size_t B> bool minima(i0, floor, best) const`
/// over `batch_` (false: all stopped below the floor), and sets `origin_` and
/// `inv_scale_` when it gathers a vertex.
template <class Derived>
class ScreenedEvaluator {
public:
    /// Screening scores of all candidates in single precision, in coordinates
    /// relative to the vertex and scaled to the one-ring size (scale-free).
    /// A candidate below `floor` (or, with `only_best`, below the best candidate
    /// before it) may be reported with any value below that bound.
    void batch(const Vec3* xs, int count, double* out, double floor = -std::numeric_limits<double>::infinity(),
               bool only_best = false) {
        batch_.load(xs, static_cast<std::size_t>(count), origin_, inv_scale_, Derived::kQuadratic);
        screen_candidates<kBlock>(self(), static_cast<std::size_t>(count), floor, only_best, out);
    }

    /// The best candidate of the grid `origin + offsets` (see GridOffsets) at or
    /// above `floor`, screened in single precision.
    template <int D>
    ScreenedWinner grid_best(const Vec3& origin, const GridOffsets<D>& offsets, int n, double floor) {
        batch_.template load_grid<D>(origin - origin_, offsets, n, inv_scale_, Derived::kQuadratic);
        return screen_candidates<kBlock>(self(), batch_.x.size(), floor, true);
    }

protected:
    static constexpr std::size_t kBlock = 16;  ///< candidates per register block (one AVX-512 / two AVX vectors)
    Vec3 origin_{};
    double inv_scale_ = 1.0;
    ScreeningBatch batch_;

private:
    const Derived& self() const { return static_cast<const Derived&>(*this); }
};

/// Element indices ordered worst first (by `score` at the current position),
/// so that candidates which lose are pruned after few elements. Any order gives
/// the same screened minima (a minimum rounds nothing), so the scores are
/// compared in single precision, packed with the index into one integer key:
/// one integer sort, no comparison function (one-rings of a hundred elements
/// occur, too many for an insertion sort).
template <class Elements, class Score>
void worst_first(const Elements& elements, Score&& score, std::vector<std::uint64_t>& order) {
    order.resize(elements.size());
    for (std::size_t i = 0; i < elements.size(); ++i) {
        // IEEE order as unsigned order: flip all bits of negatives, the sign bit of the rest.
        const float s = static_cast<float>(score(elements[i]));
        std::uint32_t bits;
        std::memcpy(&bits, &s, sizeof bits);
        bits = (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
        order[i] = static_cast<std::uint64_t>(bits) << 32 | static_cast<std::uint32_t>(i);
    }
    std::sort(order.begin(), order.end());
}

/// The element index of a worst_first() key.
inline std::uint32_t worst_first_index(std::uint64_t key) { return static_cast<std::uint32_t>(key); }

/// 1 / sqrt of the largest `k` (the constant part of sum l^2) of the elements:
/// the inverse of the one-ring length scale.
template <class Elements>
double inverse_ring_scale(const Elements& elements) {
    double largest = 0;
    for (const auto& e : elements) largest = std::max(largest, e.k);
    return largest > 0 ? 1.0 / std::sqrt(largest) : 1.0;
}

}  // namespace dmo
