// Uses the installed library: builds a jittered planar triangle grid, writes
// and reads it back through the mesh I/O (argv[1] names the file), optimises
// it and prints the minimum quality before and after. Fails unless it rose.
#include <dmo/io.hpp>
#include <dmo/optimize.hpp>
#include <dmo/quality.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <vector>

namespace {

dmo::Mesh jittered_grid(int n) {
    dmo::Mesh mesh;
    mesh.dimension = 2;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool interior = i > 0 && j > 0 && i < n && j < n;
            const double dx = interior ? 0.3 * ((i * 7 + j * 3) % 5 - 2) / 2.0 : 0.0;  // deterministic, < half a cell
            const double dy = interior ? 0.3 * ((i * 2 + j * 5) % 5 - 2) / 2.0 : 0.0;
            mesh.points.push_back({(i + dx) / n, (j + dy) / n, 0.0});
        }
    dmo::ElementBlock triangles;
    triangles.type = dmo::ElementType::Triangle;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::int32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            triangles.nodes.insert(triangles.nodes.end(), {a, b, d, a, d, c});
        }
    mesh.blocks.push_back(triangles);
    return mesh;
}

double min_quality(const dmo::Mesh& mesh) {
    const std::vector<double> q = dmo::element_qualities(mesh, dmo::Metric::MeanRatio);
    return *std::min_element(q.begin(), q.end());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s MESH_FILE (written, then read back)\n", argv[0]);
        return 2;
    }
    try {
        dmo::write_mesh(argv[1], jittered_grid(8));
        dmo::Mesh mesh = dmo::read_mesh(argv[1]);
        const double before = min_quality(mesh);
        dmo::OptimizeOptions options;
        options.boundary = dmo::BoundaryMode::Fixed;
        const dmo::OptimizeReport report = dmo::optimize(mesh, options).report;
        const double after = min_quality(mesh);
        std::printf("min quality %.4f -> %.4f (%d sweeps, %zu elements)\n", before, after, report.iterations,
                    mesh.count_of(dmo::ElementType::Triangle));
        return after > before ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
}
