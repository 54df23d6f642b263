#pragma once
// Element quality metrics. Every metric is signed: 1 for the ideal element
// (equilateral triangle, square, regular tetrahedron), > 0 for valid elements,
// <= 0 for degenerate or inverted ones, and continuous through zero, so the
// max-min search of DMO can untangle inverted elements.
//
// 2D elements (triangle, quad) take a reference normal `n`: their signed area
// is measured along n (for planar meshes the plane normal, for surfaces the
// surface normal). Tetrahedra are positive when (b-a, c-a, d-a) is right-handed.
//
// References: P. Knupp, "Algebraic mesh quality metrics", SIAM J. Sci. Comput.
// 23 (2001); C. Stimpson et al., "The Verdict geometric quality library",
// Sandia SAND2007-1751 (unsigned forms, ideal values, normalisations).
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "dmo/mesh.hpp"

namespace dmo {

enum class Metric {
    MeanRatio,       ///< default. tri 4√3·A/Σl²; quad min over corners 2·det(a,b)/(|a|²+|b|²); tet 12·∛9·sign(V)|V|^(2/3)/Σl²
    MinAngle,        ///< tri 3·θmin/π; quad 2·θmin/π; tet θmin(dihedral)/arccos(1/3); negated when inverted
    RadiusRatio,     ///< tri 2r/R; tet 3r/R; signed by A or V (not defined for quads)
    Condition,       ///< 1/κ of the Jacobian mapped to the ideal element (tri: equals mean ratio); signed by det
    ScaledJacobian,  ///< min over corners of det/(product of edge lengths), normalised to 1 for the ideal; signed
};

/// Parses "mean_ratio", "min_angle", "radius_ratio", "condition", "scaled_jacobian".
Metric parse_metric(const std::string& name);
const char* metric_name(Metric metric);
/// One-line definition printed next to the name in reports.
const char* metric_definition(Metric metric);
/// False when `metric` is not defined for `type` (radius ratio of a quad).
bool metric_supports(Metric metric, ElementType type);

// Element kernels. Points are 3D; `n` is the unit reference normal for 2D elements.
double triangle_quality(Metric metric, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n);
double quad_quality(Metric metric, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n);
double tet_quality(Metric metric, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Quality of one element given its points (3 for triangles, 4 for quads and
/// tetrahedra) and, for 2D elements, the reference normal.
double element_quality(Metric metric, ElementType type, std::span<const Vec3> points, const Vec3& normal);

/// A user-supplied metric: quality of one element from its points (in element
/// node order) and the reference normal (zero for tetrahedra). Must be signed
/// like the built-ins (<= 0 for inverted) for untangling to work.
using UserMetric = std::function<double(ElementType, std::span<const Vec3>, const Vec3& normal)>;

}  // namespace dmo
