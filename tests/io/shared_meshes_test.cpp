// Every mesh of ../shared/meshes reads with the counts of its MANIFEST.md
// (vertices = all vertex records; elements = those of the primary type).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "io/volume_io_helpers.hpp"

namespace dmo {
namespace {

struct SharedMesh {
    const char* file;
    std::size_t vertices;
    std::size_t elements;  ///< of the primary type
    ElementType primary;
    std::size_t triangles_stored = 0;  ///< boundary triangles stored beside the tets, where the MANIFEST names them
};

constexpr ElementType kTri = ElementType::Triangle;
constexpr ElementType kTet = ElementType::Tetrahedron;

// From the "Meshes" and "Planar meshes" tables of MANIFEST.md.
const SharedMesh kSharedMeshes[] = {
    {"armadillo.obj", 43243, 86482, kTri},
    {"armadillo13k_tet.msh", 13230, 54985, kTet},
    {"box3d_tet_jigsaw.msh", 1197, 5860, kTet, 920},
    {"bunny_tet.mesh", 5433, 34055, kTet, 6966},
    {"bunny_tet_jigsaw.msh", 15556, 84449, kTet, 7623},
    {"camelhead.off", 11381, 22704, kTri},
    {"cube_tet.msh", 2169, 9799, kTet},
    {"elephant.obj", 6034, 12064, kTri},
    {"face.obj", 25905, 51712, kTri},
    {"fandisk_aimatshape.off", 7229, 14454, kTri},
    {"fandisk_jigsaw.msh", 6475, 12946, kTri},
    {"fertility.off", 4494, 9000, kTri},
    {"flat-tet-sphere.vtk", 4793, 23636, kTet},
    {"hand_tet.mesh", 7234, 29998, kTet, 9556},
    {"hemisphere.off", 1861, 3600, kTri},
    {"house2.node", 400, 1389, kTet},
    {"input_wheel.off", 27925, 55890, kTri},
    {"joint.obj", 20902, 41808, kTri},
    {"max-planck-decimated.obj", 5272, 10540, kTri},
    {"piece_jigsaw.msh", 7329, 14663, kTri},
    {"rocker-arm.off", 10044, 20088, kTri},
    {"screw_tet.msh", 1732, 6059, kTet},
    {"sphere5k_tet.msh", 7034, 27792, kTet},
    {"stanford-bunny.off", 34835, 69666, kTri},
    {"tire.vtk", 2570, 11098, kTet},
    {"wheel_jigsaw.msh", 6342, 12067, kTri},
    {"transition4to1.off", 812, 1512, kTri},
    {"annulus_jittered.off", 5486, 10392, kTri},
    {"lquad_jittered.off", 1177, 1083, ElementType::Quad},
};

std::string shared_path(const std::string& file) { return std::string(DMO_SHARED_MESHES) + "/" + file; }

class SharedMeshes : public ::testing::TestWithParam<SharedMesh> {};

TEST_P(SharedMeshes, ReadsWithManifestCounts) {
    const SharedMesh& expected = GetParam();
    const std::string path = shared_path(expected.file);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not available";
    const Mesh mesh = read_mesh(path);
    EXPECT_EQ(mesh.points.size(), expected.vertices);
    EXPECT_EQ(mesh.primary_type(), expected.primary);
    EXPECT_EQ(mesh.count_of(expected.primary), expected.elements);
    if (expected.triangles_stored > 0) {
        EXPECT_EQ(mesh.count_of(ElementType::Triangle), expected.triangles_stored);
    }
}

std::string test_name(const ::testing::TestParamInfo<SharedMesh>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Shared, SharedMeshes, ::testing::ValuesIn(kSharedMeshes), test_name);

// The volume formats of the shared set survive write + read unchanged.
struct RoundTrip {
    const char* file;
    const char* out_name;
    const char* msh_version;
    bool binary;
};

std::vector<std::int32_t> refs_of(const Mesh& mesh, ElementType type) {
    std::vector<std::int32_t> out;
    for (const ElementBlock& b : mesh.blocks) {
        if (b.type != type) continue;
        if (b.ref.size() == b.size())
            out.insert(out.end(), b.ref.begin(), b.ref.end());
        else
            out.insert(out.end(), b.size(), 0);
    }
    return out;
}

class SharedRoundTrip : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(SharedRoundTrip, WriteThenReadGivesTheSameMesh) {
    const RoundTrip& rt = GetParam();
    const std::string path = shared_path(rt.file);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not available";
    const Mesh mesh = read_mesh(path);
    test::TempDir dir;
    WriteOptions options;
    options.msh_version = rt.msh_version;
    options.binary = rt.binary;
    write_mesh(dir.file(rt.out_name), mesh, Format::Auto, options);
    const Mesh back = read_mesh(dir.file(rt.out_name));
    test::expect_same_points(mesh, back);
    // Compared per element kind: a format may split or merge blocks (MSH 4.1
    // groups by entity), and "no references" reads back as zeros or nothing.
    for (ElementType type :
         {ElementType::Point, ElementType::Line, ElementType::Triangle, ElementType::Quad, ElementType::Tetrahedron}) {
        EXPECT_EQ(back.elements_of(type), mesh.elements_of(type)) << element_type_name(type);
        EXPECT_EQ(refs_of(back, type), refs_of(mesh, type)) << element_type_name(type);
    }
}

std::string round_trip_name(const ::testing::TestParamInfo<RoundTrip>& info) {
    std::string name = std::string(info.param.file) + "_to_" + info.param.out_name + "_" + info.param.msh_version +
                       (info.param.binary ? "_binary" : "_ascii");
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

const RoundTrip kRoundTrips[] = {
    {"cube_tet.msh", "a.msh", "4.1", false},   {"cube_tet.msh", "b.msh", "2.2", true},
    {"screw_tet.msh", "c.msh", "4.1", true},   {"screw_tet.msh", "d.msh", "2.2", false},
    {"hand_tet.mesh", "e.mesh", "4.1", false}, {"hand_tet.mesh", "f.msh", "4.1", true},
    {"house2.node", "g.node", "4.1", false},   {"box3d_tet_jigsaw.msh", "h.mesh", "4.1", false},
};

INSTANTIATE_TEST_SUITE_P(Shared, SharedRoundTrip, ::testing::ValuesIn(kRoundTrips), round_trip_name);

}  // namespace
}  // namespace dmo
