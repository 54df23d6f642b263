// Triangle metrics, signed by the area measured along the reference normal.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "dmo/error.hpp"
#include "dmo/metrics.hpp"
#include "mesh/vec.hpp"

namespace dmo {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// True area of the triangle, with the sign of its orientation along n: a
// surface triangle tilted against the surface keeps its size, a folded one
// becomes negative.
double signed_area(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
    const Vec3 cr = cross(b - a, c - a);
    return 0.5 * norm(cr) * sign_of(dot(cr, n));
}

}  // namespace

double triangle_quality(Metric metric, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
    const double area = signed_area(a, b, c, n);
    const Vec3 ab = b - a, bc = c - b, ca = a - c;
    const double l2ab = norm2(ab), l2bc = norm2(bc), l2ca = norm2(ca);
    const double sum_l2 = l2ab + l2bc + l2ca;
    if (!(sum_l2 > 0)) return 0.0;
    switch (metric) {
        case Metric::MeanRatio:
        case Metric::Condition:  // for triangles 1/kappa equals the mean ratio
            return 4.0 * kSqrt3 * area / sum_l2;
        case Metric::MinAngle: {
            // Unsigned corner angles (area sign applied once) stay continuous through a flip.
            const double twice = 2.0 * std::abs(area);
            const double alpha = std::atan2(twice, -dot(ca, ab));
            const double beta = std::atan2(twice, -dot(ab, bc));
            const double gamma = std::atan2(twice, -dot(bc, ca));
            return sign_of(area) * 3.0 * std::min({alpha, beta, gamma}) / std::numbers::pi;
        }
        case Metric::RadiusRatio: {
            const double la = std::sqrt(l2bc), lb = std::sqrt(l2ca), lc = std::sqrt(l2ab);
            const double s = 0.5 * (la + lb + lc);
            const double denom = s * la * lb * lc;
            return denom > 0 ? 8.0 * area * std::abs(area) / denom : 0.0;
        }
        case Metric::ScaledJacobian: {
            // sin of the smallest corner angle, scaled so that 60 degrees gives 1.
            const double pa = l2ab * l2ca, pb = l2ab * l2bc, pc = l2bc * l2ca;
            const double largest = std::sqrt(std::max({pa, pb, pc}));
            return largest > 0 ? (2.0 / kSqrt3) * 2.0 * area / largest : 0.0;
        }
    }
    throw OptionError("unknown triangle metric");
}

}  // namespace dmo
