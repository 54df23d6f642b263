// Tetrahedron metrics, signed by the volume (positive when (b-a, c-a, d-a) is right-handed).
#include <algorithm>
#include <cmath>

#include "dmo/error.hpp"
#include "dmo/metrics.hpp"
#include "mesh/vec.hpp"

namespace dmo {
namespace {

double sign_of(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

double mean_ratio(double six_v, double sum_l2) {
    // 12 (3|V|)^(2/3) / sum l^2 with 3V = six_v / 2.
    if (!(sum_l2 > 0)) return 0.0;
    return sign_of(six_v) * 12.0 * std::cbrt(0.25 * six_v * six_v) / sum_l2;
}

// Smallest dihedral angle: at edge e = (i, j) with the other vertices k, l, the
// angle between e x (k - i) and e x (l - i); |u x w| = |e| |6V| keeps it stable.
double min_dihedral(const Vec3 p[4], double six_v) {
    static constexpr int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};
    double best = 1e300;
    for (const auto& e : edges) {
        const Vec3 ev = p[e[1]] - p[e[0]];
        const Vec3 u = cross(ev, p[e[2]] - p[e[0]]);
        const Vec3 w = cross(ev, p[e[3]] - p[e[0]]);
        best = std::min(best, std::atan2(norm(ev) * std::abs(six_v), dot(u, w)));
    }
    return best;
}

double radius_ratio(const Vec3 p[4], double six_v) {
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
    if (six_v == 0.0) return 0.0;
    const Vec3 offset = (1.0 / (2.0 * six_v)) * (norm2(e1) * cross(e2, e3) + norm2(e2) * cross(e3, e1) +
                                                 norm2(e3) * cross(e1, e2));
    const double circumradius = norm(offset);
    const double faces = norm(cross(e1, e2)) + norm(cross(e2, e3)) + norm(cross(e3, e1)) +
                         norm(cross(p[2] - p[1], p[3] - p[1]));
    const double inradius = std::abs(six_v) / faces;  // 3|V| / (sum of face areas), areas = |cross|/2
    return sign_of(six_v) * 3.0 * inradius / circumradius;
}

// 1/kappa of T = [e1 e2 e3] W^-1, W the regular reference tet with unit edges.
double inverse_condition(const Vec3 p[4]) {
    constexpr double s3 = 1.7320508075688772, s6 = 2.449489742783178;
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
    // Columns of T: W^-1 applied to the edge matrix (closed form of the inverse).
    const Vec3 t1 = e1;
    const Vec3 t2 = (2.0 / s3) * e2 - (1.0 / s3) * e1;
    const Vec3 t3 = (3.0 / s6) * e3 - (1.0 / s6) * e1 - (1.0 / s6) * e2;
    const double det = det3(t1, t2, t3);
    const double frob = std::sqrt(norm2(t1) + norm2(t2) + norm2(t3));
    const double cof = std::sqrt(norm2(cross(t2, t3)) + norm2(cross(t3, t1)) + norm2(cross(t1, t2)));
    const double denom = frob * cof;
    return denom > 0 ? 3.0 * det / denom : 0.0;
}

double scaled_jacobian(const Vec3 p[4], double six_v) {
    double largest = 0.0;
    for (int i = 0; i < 4; ++i) {
        double product = 1.0;
        for (int j = 0; j < 4; ++j)
            if (j != i) product *= norm(p[j] - p[i]);
        largest = std::max(largest, product);
    }
    return largest > 0 ? std::sqrt(2.0) * six_v / largest : 0.0;
}

}  // namespace

double tet_quality(Metric metric, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const Vec3 p[4] = {a, b, c, d};
    const double six_v = det3(b - a, c - a, d - a);
    switch (metric) {
        case Metric::MeanRatio: {
            const double sum_l2 = norm2(b - a) + norm2(c - a) + norm2(d - a) + norm2(c - b) + norm2(d - b) + norm2(d - c);
            return mean_ratio(six_v, sum_l2);
        }
        case Metric::MinAngle: return sign_of(six_v) * min_dihedral(p, six_v) / std::acos(1.0 / 3.0);
        case Metric::RadiusRatio: return radius_ratio(p, six_v);
        case Metric::Condition: return inverse_condition(p);
        case Metric::ScaledJacobian: return scaled_jacobian(p, six_v);
    }
    throw OptionError("unknown tetrahedron metric");
}

}  // namespace dmo
