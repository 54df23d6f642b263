#pragma once
// Given surfaces: when the user knows the geometry (CAD, analytic), vertices
// of a surface mesh move exactly on it. A surface is given by a projector
// (closest point) and a unit normal; DMO's candidates are generated in the
// tangent plane of the vertex and mapped onto the surface by the projector, so
// every candidate -- and every accepted position -- lies on the surface.
#include <cstddef>
#include <functional>
#include <string>

#include "dmo/mesh.hpp"

namespace dmo {

struct GivenSurface {
    std::function<Vec3(const Vec3&)> project;  ///< closest point on the surface
    std::function<Vec3(const Vec3&)> normal;   ///< unit normal at a point on the surface
    /// Optional: projects `count` points at once (`out` may be `points`), for
    /// projectors that pay per call (Python): a candidate grid level is then
    /// one call. Empty: `project` is called per point.
    std::function<void(const Vec3* points, std::size_t count, Vec3* out)> project_many;
    std::string description;                   ///< e.g. "sphere(0,0,0; r=1)"

    static GivenSurface plane(const Vec3& point, const Vec3& normal);
    static GivenSurface sphere(const Vec3& center, double radius);
    /// Infinite circular cylinder through `point` along `axis`.
    static GivenSurface cylinder(const Vec3& point, const Vec3& axis, double radius);
    /// Zero set of f, with gradient `gradient`; points are projected by Newton
    /// steps along the gradient (converges for points near a regular surface).
    static GivenSurface implicit(std::function<double(const Vec3&)> f, std::function<Vec3(const Vec3&)> gradient);
    /// Parses the CLI form "plane:px,py,pz,nx,ny,nz", "sphere:cx,cy,cz,r" or
    /// "cylinder:px,py,pz,ax,ay,az,r"; throws OptionError on anything else.
    static GivenSurface parse(const std::string& spec);
};

}  // namespace dmo
