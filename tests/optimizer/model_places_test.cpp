// The model a file names (Mesh::vertex_places): model points stay
// bit-identical, curve vertices slide along their curve only (also a seam
// that no crease shows), surface vertices on their surface; vertices inside
// the volume on a model entity without stored faces stay; places that do not
// fit the mesh are ignored, with a warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "dmo/optimize.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

constexpr int kCells = 6;

// Where a grid vertex of the unit cube lies on the cube's model: points at the
// cube corners and at the ends of a seam x = 0.5 on the face z = 1, curves on
// the cube edges (tag 10 + axis * 4 + which) and the seam (99), faces, volume.
// The seam ends are points 20 and 21, bounding the seam and splitting the two
// edges they lie on (those halves keep the edge's tag: enough here).
ModelPlace place_of(int i, int j, int k) {
    const auto at_side = [](int c) { return c == 0 || c == kCells; };
    const int sides = at_side(i) + at_side(j) + at_side(k);
    const bool seam = k == kCells && 2 * i == kCells;
    if (sides == 3) return {0, 1 + (i > 0) + 2 * (j > 0) + 4 * (k > 0)};
    if (seam && (j == 0 || j == kCells)) return {0, j == 0 ? 20 : 21};
    if (sides == 2) {
        const int axis = !at_side(i) ? 0 : !at_side(j) ? 1 : 2;
        const int a = axis == 0 ? j : i, b = axis == 2 ? j : k;
        return {1, 10 + 4 * axis + (a > 0) + 2 * (b > 0)};
    }
    if (seam) return {1, 99};
    if (sides == 1) return {2, 1};
    return {3, 1};
}

Mesh placed_cube() {
    Mesh m = test::jittered_tet_cube(kCells, 0.3, 4);
    // Jitter the boundary within its faces (off the seam), so that sliding has work to do.
    const double h = 1.0 / kCells;
    m.vertex_places.resize(m.points.size());
    for (int k = 0; k <= kCells; ++k)
        for (int j = 0; j <= kCells; ++j)
            for (int i = 0; i <= kCells; ++i) {
                const auto v = static_cast<std::size_t>(test::grid_index(i, j, k, kCells));
                const ModelPlace p = place_of(i, j, k);
                m.vertex_places[v] = p;
                if (p.dim == 2 && k == kCells) m.points[v][1] += 0.2 * h * ((i + j) % 3 - 1);
            }
    m.model_curves.push_back({99, {20, 21}});
    return m;
}

OptimizeReport run(Mesh& m) {
    OptimizeOptions o;
    o.threads = 1;
    return optimize(m, o).report;
}

TEST(ModelPlaces, PointsStayCurvesAndSeamsKeepTheirLine) {
    const Mesh input = placed_cube();
    Mesh out = input;
    const OptimizeReport r = run(out);
    std::size_t seam_moved = 0, face_moved = 0;
    for (std::size_t v = 0; v < input.points.size(); ++v) {
        const Vec3 &p = input.points[v], &q = out.points[v];
        const ModelPlace place = input.vertex_places[v];
        if (place.dim == 0) {
            EXPECT_EQ(q, p) << "model point vertex " << v;
        }
        if (place.dim == 1 && place.tag == 99) {
            EXPECT_EQ(q[0], 0.5) << "seam vertex " << v;
            EXPECT_EQ(q[2], 1.0) << "seam vertex " << v;
            seam_moved += q != p;
        }
        if (place.dim == 2 && p[2] == 1) {
            EXPECT_EQ(q[2], 1.0) << "face vertex " << v;
            face_moved += q != p;
        }
    }
    EXPECT_GT(seam_moved, 0u);
    EXPECT_GT(face_moved, 0u);
    EXPECT_EQ(r.inverted_after, 0u);
    // Without the places, nothing marks the seam: its vertices leave the line.
    Mesh unplaced = input;
    unplaced.vertex_places.clear();
    run(unplaced);
    bool left = false;
    for (std::size_t v = 0; v < input.points.size(); ++v)
        left = left || (input.vertex_places[v].tag == 99 && input.vertex_places[v].dim == 1 && unplaced.points[v][0] != 0.5);
    EXPECT_TRUE(left);
}

TEST(ModelPlaces, EmbeddedEntitiesWithoutFacesStay) {
    Mesh m = placed_cube();
    const auto centre = static_cast<std::size_t>(test::grid_index(kCells / 2, kCells / 2, kCells / 2, kCells));
    const auto beside = static_cast<std::size_t>(test::grid_index(kCells / 2 + 1, kCells / 2, kCells / 2, kCells));
    m.vertex_places[centre] = {2, 7};  // on an embedded surface whose faces the mesh does not store
    m.vertex_places[beside] = {1, 8};  // on an embedded curve
    const Mesh input = m;
    const OptimizeReport r = run(m);
    EXPECT_EQ(m.points[centre], input.points[centre]);
    EXPECT_EQ(m.points[beside], input.points[beside]);
    EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(),
                            [](const std::string& w) { return w.find("2 vertices inside the volume") != std::string::npos; }));
}

TEST(ModelPlaces, PlacesThatDoNotFitAreIgnoredWithAWarning) {
    Mesh m = placed_cube();
    Mesh unplaced = m;
    unplaced.vertex_places.clear();
    m.vertex_places[0] = {3, 1};  // a cube corner placed inside the volume
    const OptimizeReport r = run(m);
    run(unplaced);
    EXPECT_EQ(m.points, unplaced.points);
    EXPECT_TRUE(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
        return w.find("model entities of the vertices are not used: vertex 1 ") != std::string::npos;
    }));
}

}  // namespace
}  // namespace dmo
