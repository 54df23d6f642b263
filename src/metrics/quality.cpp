#include "dmo/quality.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/mesh_utils.hpp"
#include "mesh/vec.hpp"

namespace dmo {

QualityStats summarize(std::span<const double> q, int bins) {
    QualityStats s;
    s.count = q.size();
    s.histogram.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
    if (q.empty()) return s;
    std::vector<double> sorted(q.begin(), q.end());
    std::sort(sorted.begin(), sorted.end());
    s.min = sorted.front();
    s.max = sorted.back();
    s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    for (int p : {1, 5, 25, 50, 75, 95, 99}) {
        const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
        s.percentiles.emplace_back(p, sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1]);
    }
    const double nbins = static_cast<double>(s.histogram.size());
    for (double v : sorted) {
        if (v <= 0) ++s.inverted;
        const double bin = std::floor(std::clamp(v, 0.0, 1.0) * nbins);
        ++s.histogram[std::min(static_cast<std::size_t>(bin), s.histogram.size() - 1)];
    }
    return s;
}

namespace {

Vec3 newell_normal(const Mesh& mesh, ElementType type) {
    const std::vector<std::int32_t> cells = mesh.elements_of(type);
    const int k = nodes_per_element(type);
    Vec3 sum{0, 0, 0};
    for (std::size_t e = 0; e + k <= cells.size(); e += k) {
        const Vec3& a = mesh.points[cells[e]];
        for (int j = 1; j + 1 < k; ++j) sum = sum + cross(mesh.points[cells[e + j]] - a, mesh.points[cells[e + j + 1]] - a);
    }
    return sum;
}

bool all_in_plane(const Mesh& mesh, const Vec3& n) {
    if (mesh.points.empty()) return true;
    const double diag = bounding_diagonal(mesh.points);
    const double d0 = dot(mesh.points[0], n);
    for (const Vec3& p : mesh.points)
        if (std::abs(dot(p, n) - d0) > 1e-12 * diag) return false;
    return true;
}

}  // namespace

MeshFrame detect_frame(const Mesh& mesh) {
    MeshFrame frame;
    frame.type = mesh.primary_type();
    if (frame.type == ElementType::Tetrahedron) {
        const std::vector<std::int32_t> cells = mesh.elements_of(frame.type);
        double total = 0;
        for (std::size_t e = 0; e + 4 <= cells.size(); e += 4) {
            const Vec3& a = mesh.points[cells[e]];
            total += det3(mesh.points[cells[e + 1]] - a, mesh.points[cells[e + 2]] - a, mesh.points[cells[e + 3]] - a);
        }
        frame.mirrored = total < 0;
        return frame;
    }
    // Exactly axis-aligned planes keep an exact normal (no rounding of z = 0 meshes).
    bool flat_z = true;
    for (const Vec3& p : mesh.points) flat_z = flat_z && p[2] == mesh.points[0][2];
    const Vec3 newell = newell_normal(mesh, frame.type);
    if (flat_z || mesh.dimension == 2) {
        frame.planar = true;
        frame.normal = {0, 0, newell[2] < 0 ? -1.0 : 1.0};
        return frame;
    }
    const Vec3 n = normalized(newell);
    if (norm2(n) > 0 && all_in_plane(mesh, n)) {
        frame.planar = true;
        frame.normal = n;
    }
    return frame;
}

std::vector<double> element_qualities(const Mesh& mesh, Metric metric) {
    return element_qualities(mesh, detect_frame(mesh), metric);
}

std::vector<double> element_qualities(const Mesh& mesh, const MeshFrame& frame, Metric metric) {
    const std::vector<std::int32_t> cells = mesh.elements_of(frame.type);
    const int k = nodes_per_element(frame.type);
    std::vector<double> out(cells.size() / static_cast<std::size_t>(k));
    for (std::size_t e = 0; e < out.size(); ++e) {
        Vec3 p[4];
        for (int j = 0; j < k; ++j) p[j] = mesh.points[cells[e * k + j]];
        if (frame.mirrored) std::swap(p[1], p[2]);
        Vec3 n = frame.normal;
        if (!frame.planar && frame.type != ElementType::Tetrahedron) {
            n = normalized(cross(p[1] - p[0], p[k - 1] - p[0]));
            if (k == 4) n = normalized(cross(p[2] - p[0], p[3] - p[1]));
        }
        out[e] = element_quality(metric, frame.type, std::span<const Vec3>(p, static_cast<std::size_t>(k)), n);
    }
    return out;
}

}  // namespace dmo
