#include <cmath>
#include <sstream>
#include <vector>

#include "dmo/error.hpp"
#include "dmo/given_surface.hpp"
#include "mesh/vec.hpp"

namespace dmo {

GivenSurface GivenSurface::plane(const Vec3& point, const Vec3& normal) {
    const Vec3 n = normalized(normal);
    if (norm2(n) == 0) throw OptionError("plane normal must not be zero");
    GivenSurface s;
    s.project = [point, n](const Vec3& x) { return x - dot(x - point, n) * n; };
    s.normal = [n](const Vec3&) { return n; };
    s.description = "plane";
    return s;
}

GivenSurface GivenSurface::sphere(const Vec3& center, double radius) {
    if (!(radius > 0)) throw OptionError("sphere radius must be positive");
    GivenSurface s;
    s.project = [center, radius](const Vec3& x) {
        const Vec3 d = x - center;
        const double l = norm(d);
        return l > 0 ? center + (radius / l) * d : center + Vec3{radius, 0, 0};
    };
    s.normal = [center](const Vec3& x) { return normalized(x - center); };
    s.description = "sphere";
    return s;
}

GivenSurface GivenSurface::cylinder(const Vec3& point, const Vec3& axis, double radius) {
    const Vec3 a = normalized(axis);
    if (norm2(a) == 0 || !(radius > 0)) throw OptionError("cylinder needs a non-zero axis and a positive radius");
    GivenSurface s;
    s.project = [point, a, radius](const Vec3& x) {
        const Vec3 d = x - point;
        const Vec3 foot = point + dot(d, a) * a;
        const Vec3 radial = x - foot;
        const double l = norm(radial);
        return l > 0 ? foot + (radius / l) * radial : foot;
    };
    s.normal = [point, a](const Vec3& x) {
        const Vec3 d = x - point;
        return normalized(d - dot(d, a) * a);
    };
    s.description = "cylinder";
    return s;
}

GivenSurface GivenSurface::implicit(std::function<double(const Vec3&)> f, std::function<Vec3(const Vec3&)> gradient) {
    GivenSurface s;
    s.project = [f, gradient](const Vec3& x0) {
        Vec3 x = x0;
        for (int it = 0; it < 50; ++it) {
            const double value = f(x);
            const Vec3 g = gradient(x);
            const double g2 = norm2(g);
            if (!(g2 > 0)) break;
            const Vec3 step = (value / g2) * g;
            x = x - step;
            if (norm2(step) <= 1e-32 * (1 + norm2(x))) break;
        }
        return x;
    };
    s.normal = [gradient](const Vec3& x) { return normalized(gradient(x)); };
    s.description = "implicit";
    return s;
}

GivenSurface GivenSurface::parse(const std::string& spec) {
    const auto colon = spec.find(':');
    const std::string kind = spec.substr(0, colon);
    std::vector<double> v;
    if (colon != std::string::npos) {
        std::stringstream ss(spec.substr(colon + 1));
        std::string item;
        while (std::getline(ss, item, ',')) {
            try {
                std::size_t used = 0;
                v.push_back(std::stod(item, &used));
                if (used != item.size()) throw std::invalid_argument(item);
                if (!std::isfinite(v.back()) || std::abs(v.back()) > 1e100) throw std::invalid_argument(item);
            } catch (const std::exception&) {
                throw OptionError("--surface '" + spec + "': '" + item + "' is not a finite number of magnitude at most 1e100");
            }
        }
    }
    auto need = [&](std::size_t n, const char* form) {
        if (v.size() != n) throw OptionError("--surface '" + spec + "': expected " + form);
    };
    GivenSurface s;
    if (kind == "plane") {
        need(6, "plane:px,py,pz,nx,ny,nz");
        s = plane({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    } else if (kind == "sphere") {
        need(4, "sphere:cx,cy,cz,r");
        s = sphere({v[0], v[1], v[2]}, v[3]);
    } else if (kind == "cylinder") {
        need(7, "cylinder:px,py,pz,ax,ay,az,r");
        s = cylinder({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]);
    } else {
        throw OptionError("--surface '" + spec + "': unknown surface (plane, sphere, cylinder)");
    }
    s.description = spec;
    return s;
}

}  // namespace dmo
