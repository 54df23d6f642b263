// Material interfaces and embedded surfaces of volume meshes: faces between
// elements of different regions (references, entities, material arrays) and
// stored interior faces are surfaces of the model. Their vertices slide on
// them (flat ones exactly in their plane, curves where three regions meet
// along the curve), in both boundary modes; nothing inverts; the result
// does not depend on how the regions are given or on the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

constexpr int kCells = 6;  // even: the planes x = 0.5 and y = 0.5 are grid planes

double min_quality(const Mesh& m) {
    const auto q = element_qualities(m, Metric::MeanRatio);
    return *std::min_element(q.begin(), q.end());
}

Vec3 centroid(const Mesh& m, const ElementBlock& b, std::size_t e) {
    Vec3 c{};
    for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) c[k] += 0.25 * m.points[b.nodes[4 * e + j]][k];
    return c;
}

// Three regions of the jittered unit cube: A (x < 0.5), B (x > 0.5, y < 0.5),
// C (x > 0.5, y > 0.5). The grid vertices on x = 0.5 and on y = 0.5 (x >= 0.5)
// keep that coordinate exactly, so the interfaces are exact planes, meeting
// along the line x = y = 0.5 (three regions).
Mesh three_regions() {
    Mesh m = test::jittered_tet_cube(kCells, 0.3, 5);
    const double h = 1.0 / kCells;
    for (int k = 0; k <= kCells; ++k)
        for (int j = 0; j <= kCells; ++j)
            for (int i = 0; i <= kCells; ++i) {
                Vec3& p = m.points[test::grid_index(i, j, k, kCells)];
                if (2 * i == kCells) p[0] = i * h;
                if (2 * j == kCells && 2 * i >= kCells) p[1] = j * h;
            }
    ElementBlock& tets = m.blocks[0];
    tets.ref.resize(tets.size());
    for (std::size_t e = 0; e < tets.size(); ++e) {
        const Vec3 c = centroid(m, tets, e);
        tets.ref[e] = c[0] < 0.5 ? 1 : c[1] < 0.5 ? 2 : 3;
    }
    return m;
}

bool on_x_plane(const Vec3& p) { return p[0] == 0.5 && p[1] > 0 && p[1] < 1 && p[2] > 0 && p[2] < 1; }
bool on_y_plane(const Vec3& p) { return p[1] == 0.5 && p[0] > 0.5 && p[0] < 1 && p[2] > 0 && p[2] < 1; }

struct Outcome {
    Mesh mesh;
    OptimizeReport report;
};
Outcome run(Mesh m, BoundaryMode mode, int threads = 1) {
    OptimizeOptions o;
    o.boundary = mode;
    o.threads = threads;
    OptimizeReport r = optimize(m, o).report;
    return {std::move(m), r};
}

TEST(MaterialInterfaces, InterfaceVerticesSlideOnTheirPlanesExactly) {
    const Mesh input = three_regions();
    const double before = min_quality(input);
    for (const BoundaryMode mode : {BoundaryMode::Slide, BoundaryMode::Fixed}) {
        const Outcome out = run(input, mode);
        std::size_t moved = 0, on_planes = 0;
        for (std::size_t v = 0; v < input.points.size(); ++v) {
            const Vec3 &p = input.points[v], &q = out.mesh.points[v];
            if (on_x_plane(p)) {
                EXPECT_EQ(q[0], 0.5) << "vertex " << v;
            }
            if (on_y_plane(p)) {
                EXPECT_EQ(q[1], 0.5) << "vertex " << v;
            }
            if (on_x_plane(p) || on_y_plane(p)) on_planes++, moved += q != p;
            // Where the three regions meet (x = y = 0.5), vertices slide along that line only.
            if (on_x_plane(p) && p[1] == 0.5) {
                EXPECT_EQ(q[1], 0.5) << "vertex " << v;
            }
        }
        EXPECT_GT(moved, on_planes / 2) << "interface vertices frozen";
        EXPECT_EQ(out.report.inverted_after, 0u);
        EXPECT_GE(min_quality(out.mesh), before);
    }
}

TEST(MaterialInterfaces, SlidingInterfacesBeatFrozenOnes) {
    const Mesh input = three_regions();
    Mesh frozen = input;
    for (std::size_t v = 0; v < input.points.size(); ++v)
        if (on_x_plane(input.points[v]) || on_y_plane(input.points[v])) frozen.required_vertices.push_back(static_cast<std::int32_t>(v));
    // Jitter the interfaces within their planes, so that sliding has work to do there.
    Mesh rough = input;
    for (std::size_t v = 0; v < rough.points.size(); ++v) {
        Vec3& p = rough.points[v];
        const double s = 0.25 / kCells * std::sin(37.0 * static_cast<double>(v));
        if (on_x_plane(p) && p[1] != 0.5) p[1] += s, p[2] -= s;
        else if (on_y_plane(p)) p[2] += s;
    }
    frozen.points = rough.points;
    const Outcome sliding = run(rough, BoundaryMode::Fixed), held = run(frozen, BoundaryMode::Fixed);
    EXPECT_GT(min_quality(sliding.mesh), min_quality(held.mesh) + 0.01);
    EXPECT_EQ(sliding.report.inverted_after, 0u);
}

TEST(MaterialInterfaces, RegionsFromReferencesEntitiesOrMaterialArraysAgree) {
    const Mesh by_ref = three_regions();
    Mesh by_entity = by_ref, by_array = by_ref;
    std::swap(by_entity.blocks[0].ref, by_entity.blocks[0].entity);
    by_array.blocks[0].ref.clear();
    DataArray material;
    material.name = "MaterialIds";
    material.type = ValueType::Int32;
    for (std::int32_t r : by_ref.blocks[0].ref) material.integers.push_back(r);
    by_array.cell_data.push_back(material);
    const Outcome a = run(by_ref, BoundaryMode::Slide), b = run(by_entity, BoundaryMode::Slide),
                  c = run(by_array, BoundaryMode::Slide);
    EXPECT_EQ(a.mesh.points, b.mesh.points);
    EXPECT_EQ(a.mesh.points, c.mesh.points);
    // A cell array that is not a material id does not split the mesh; nor does a
    // material-named one whose values are not all exact integers.
    Mesh by_other = by_array;
    by_other.cell_data[0].name = "temperature";
    const Outcome other = run(by_other, BoundaryMode::Slide);
    EXPECT_NE(other.mesh.points, a.mesh.points);
    for (const double bad : {std::nan(""), 1e300, 2.5}) {
        Mesh by_bad = by_array;
        DataArray& values = by_bad.cell_data[0];
        values.type = ValueType::Float64;
        for (std::int64_t r : values.integers) values.reals.push_back(static_cast<double>(r));
        values.integers.clear();
        values.reals[3] = bad;
        EXPECT_EQ(run(by_bad, BoundaryMode::Slide).mesh.points, other.mesh.points) << bad;
    }
}

TEST(MaterialInterfaces, StoredInteriorFacesAreSurfacesToo) {
    // One region, with the faces on x = 0.5 stored as triangles: they slide in their plane.
    Mesh m = three_regions();
    m.blocks[0].ref.clear();
    ElementBlock faces;
    faces.type = ElementType::Triangle;
    const ElementBlock& tets = m.blocks[0];
    for (std::size_t e = 0; e < tets.size(); ++e)
        for (int skip = 0; skip < 4; ++skip) {
            std::vector<std::int32_t> f;
            for (int j = 0; j < 4; ++j)
                if (j != skip) f.push_back(tets.nodes[4 * e + j]);
            if (std::all_of(f.begin(), f.end(), [&](std::int32_t v) { return m.points[v][0] == 0.5; }) && centroid(m, tets, e)[0] < 0.5)
                faces.nodes.insert(faces.nodes.end(), f.begin(), f.end());
        }
    ASSERT_EQ(faces.size(), 2u * kCells * kCells);
    m.blocks.push_back(faces);
    const Outcome out = run(m, BoundaryMode::Slide);
    std::size_t moved = 0;
    for (std::size_t v = 0; v < m.points.size(); ++v)
        if (on_x_plane(m.points[v])) {
            EXPECT_EQ(out.mesh.points[v][0], 0.5);
            moved += out.mesh.points[v] != m.points[v];
        }
    EXPECT_GT(moved, 0u);
}

TEST(MaterialInterfaces, IdenticalForOneAndTwoThreads) {
    const Mesh input = three_regions();
    EXPECT_EQ(run(input, BoundaryMode::Slide, 1).mesh.points, run(input, BoundaryMode::Slide, 2).mesh.points);
}

}  // namespace
}  // namespace dmo
