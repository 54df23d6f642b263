// Quad metrics: minima over the four corners, each corner signed by the
// determinant of its two edges along the reference normal.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dmo/error.hpp"
#include "dmo/metrics.hpp"
#include "mesh/vec.hpp"

namespace dmo {

double quad_quality(Metric metric, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n) {
    if (metric == Metric::RadiusRatio) throw OptionError("the radius_ratio metric is not defined for quads");
    const Vec3 p[4] = {a, b, c, d};
    double q = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
        const Vec3 e1 = p[(k + 1) % 4] - p[k];
        const Vec3 e2 = p[(k + 3) % 4] - p[k];
        const double det = dot(cross(e1, e2), n);
        const double l1 = norm2(e1), l2 = norm2(e2);
        double corner = 0.0;
        switch (metric) {
            case Metric::MeanRatio:
            case Metric::Condition:  // 1/kappa of the corner Jacobian: the same expression
                corner = (l1 + l2) > 0 ? 2.0 * det / (l1 + l2) : 0.0;
                break;
            case Metric::ScaledJacobian: corner = (l1 * l2) > 0 ? det / std::sqrt(l1 * l2) : 0.0; break;
            case Metric::MinAngle:
                // min(theta, pi - theta): 1 at 90 degrees, 0 for a straight or
                // collapsed corner, negative once the corner turns reflex.
                corner = 2.0 / std::numbers::pi * std::atan2(det, std::abs(dot(e1, e2)));
                break;
            case Metric::RadiusRatio: break;
        }
        q = std::min(q, corner);
    }
    return q;
}

}  // namespace dmo
