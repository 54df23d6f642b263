// Point and cell data arrays through the VTK, VTU and Gmsh readers and
// writers: names, component counts, types and values bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "dmo/io.hpp"
#include "io/volume_io_helpers.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

DataArray ints(const std::string& name, ValueType type, std::vector<std::int64_t> values, int components = 1) {
    DataArray a;
    a.name = name;
    a.type = type;
    a.components = components;
    a.integers = std::move(values);
    return a;
}

DataArray reals(const std::string& name, ValueType type, std::vector<double> values, int components = 1) {
    DataArray a;
    a.name = name;
    a.type = type;
    a.components = components;
    a.reals = std::move(values);
    return a;
}

std::size_t element_count(const Mesh& m) {
    std::size_t n = 0;
    for (const ElementBlock& b : m.blocks) n += b.size();
    return n;
}

// A tet cube with three cell arrays (Int32, Float64, 3-component Float32)
// and two point arrays (Float64, UInt64 with a value above INT64_MAX).
Mesh mesh_with_arrays() {
    Mesh m = test::jittered_tet_cube(2, 0.2);
    const std::size_t cells = element_count(m), points = m.points.size();
    std::vector<std::int64_t> material;
    std::vector<double> heat, flux;
    for (std::size_t c = 0; c < cells; ++c) {
        material.push_back(static_cast<std::int64_t>(c % 3) * 1000003 - 7);
        heat.push_back(0.1 * static_cast<double>(c) + 1e-300);
        for (int k = 0; k < 3; ++k) flux.push_back(static_cast<double>(static_cast<float>(0.3f * static_cast<float>(c + k))));
    }
    heat[1] = -0.0;
    heat[2] = std::numeric_limits<double>::quiet_NaN();
    heat[3] = std::numeric_limits<double>::infinity();
    std::vector<double> temperature;
    std::vector<std::int64_t> ids;
    for (std::size_t p = 0; p < points; ++p) {
        temperature.push_back(std::sqrt(static_cast<double>(p)) / 3.0);
        ids.push_back(static_cast<std::int64_t>(p) - (p == 1 ? 10 : 0));  // p == 1: 2^64 - 9 as UInt64
    }
    m.cell_data = {ints("material", ValueType::Int32, material), reals("heat", ValueType::Float64, heat),
                   reals("flux", ValueType::Float32, flux, 3)};
    m.point_data = {reals("temperature", ValueType::Float64, temperature), ints("global id", ValueType::UInt64, ids)};
    return m;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Same names, components and values (bit for bit); types too unless `any_type`
// (Gmsh stores doubles: the values must then be equal as doubles).
void expect_same_arrays(const std::vector<DataArray>& a, const std::vector<DataArray>& b, bool any_type = false) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE("array '" + a[i].name + "'");
        EXPECT_EQ(a[i].name, b[i].name);
        EXPECT_EQ(a[i].components, b[i].components);
        ASSERT_EQ(a[i].value_count(), b[i].value_count());
        if (!any_type) {
            EXPECT_EQ(a[i].type, b[i].type);
            EXPECT_EQ(a[i].integers, b[i].integers);
            ASSERT_EQ(a[i].reals.size(), b[i].reals.size());
            for (std::size_t v = 0; v < a[i].reals.size(); ++v)
                EXPECT_TRUE(same_bits(a[i].reals[v], b[i].reals[v])) << v << ": " << a[i].reals[v] << " vs " << b[i].reals[v];
        } else {
            for (std::size_t v = 0; v < a[i].value_count(); ++v)
                EXPECT_TRUE(same_bits(a[i].value(v), b[i].value(v))) << v << ": " << a[i].value(v) << " vs " << b[i].value(v);
        }
    }
}

TEST(DataArrays, VtuAndVtkKeepEveryArrayWithItsType) {
    const Mesh mesh = mesh_with_arrays();
    test::TempDir dir;
    struct Case {
        const char* file;
        bool binary, compress;
    };
    for (const Case& c : {Case{"a.vtu", false, false}, Case{"b.vtu", true, false}, Case{"z.vtu", true, true},
                          Case{"a.vtk", false, false}, Case{"b.vtk", true, false}}) {
        SCOPED_TRACE(c.file);
        WriteOptions options;
        options.binary = c.binary;
        options.compress = c.compress;
        write_mesh(dir.file(c.file), mesh, Format::Auto, options);
        const Mesh back = read_mesh(dir.file(c.file));
        test::expect_same_points(mesh, back);
        expect_same_arrays(mesh.cell_data, back.cell_data);
        expect_same_arrays(mesh.point_data, back.point_data);
        EXPECT_TRUE(data_left_out(back, c.file).empty());
    }
}

TEST(DataArrays, CompressedVtuIsSmallerAndSaysSo) {
    Mesh mesh = test::jittered_tet_cube(4, 0.0);
    mesh.point_data = {reals("zero", ValueType::Float64, std::vector<double>(mesh.points.size(), 0.0))};
    test::TempDir dir;
    WriteOptions options;
    options.binary = true;
    write_mesh(dir.file("z.vtu"), mesh, Format::Auto, options);
    options.compress = false;
    write_mesh(dir.file("raw.vtu"), mesh, Format::Auto, options);
    const std::string z = test::read_file(dir.file("z.vtu")), raw = test::read_file(dir.file("raw.vtu"));
    EXPECT_NE(z.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_EQ(raw.find("compressor"), std::string::npos);
    EXPECT_LT(z.size(), raw.size() / 2);
    expect_same_arrays(read_mesh(dir.file("z.vtu")).point_data, mesh.point_data);
}

// A Gmsh 4.1 file with a plain $NodeData and $ElementData (they become
// arrays), a second time step and an $ElementNodeData (kept verbatim).
const char* kGmshWithData = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Nodes
1 4 1 4
3 1 0 4
11
12
13
14
0 0 0
1 0 0
0 1 0
0 0 1
$EndNodes
$Elements
1 1 7 7
3 1 4 1
7 11 12 13 14
$EndElements
$NodeData
1
"temperature"
1
0
3
0
1
4
14 4.5
11 1.25
12 0.1
13 -3e-310
$EndNodeData
$ElementData
1
"velocity"
1
0.0
3
0
3
1
7 1 2.5 0.30000000000000004
$EndElementData
$NodeData
1
"temperature"
1
0.5
3
1
1
2
11 2
12 3
$EndNodeData
$ElementNodeData
1
"strain"
1
0
3
0
1
1
7 4 1 2 3 4
$EndElementNodeData
)";

TEST(DataArrays, GmshDataSectionsBecomeArraysOrAreKept) {
    test::TempDir dir;
    test::write_file(dir.file("in.msh"), kGmshWithData);
    const Mesh mesh = read_mesh(dir.file("in.msh"));
    ASSERT_EQ(mesh.point_data.size(), 1u);
    EXPECT_EQ(mesh.point_data[0].name, "temperature");
    EXPECT_EQ(mesh.point_data[0].type, ValueType::Float64);
    EXPECT_EQ(mesh.point_data[0].reals, (std::vector<double>{1.25, 0.1, -3e-310, 4.5}));  // in node order
    ASSERT_EQ(mesh.cell_data.size(), 1u);
    EXPECT_EQ(mesh.cell_data[0].components, 3);
    EXPECT_EQ(mesh.cell_data[0].reals, (std::vector<double>{1, 2.5, 0.30000000000000004}));
    int kept = 0;
    for (const auto& [key, text] : mesh.passthrough) kept += key == "gmsh:NodeData" || key == "gmsh:ElementNodeData";
    EXPECT_EQ(kept, 2);
    for (const char* version : {"4.1", "2.2"})
        for (bool binary : {false, true}) {
            SCOPED_TRACE(std::string(version) + (binary ? " binary" : " ascii"));
            WriteOptions options;
            options.msh_version = version;
            options.binary = binary;
            write_mesh(dir.file("out.msh"), mesh, Format::Auto, options);
            const Mesh back = read_mesh(dir.file("out.msh"));
            expect_same_arrays(mesh.point_data, back.point_data);
            expect_same_arrays(mesh.cell_data, back.cell_data);
            for (const char* key : {"gmsh:NodeData", "gmsh:ElementNodeData"}) {
                std::vector<std::string> before, after;
                for (const auto& [k, text] : mesh.passthrough)
                    if (k == key) before.push_back(text);
                for (const auto& [k, text] : back.passthrough)
                    if (k == key) after.push_back(text);
                EXPECT_EQ(before, after) << key;
            }
        }
    // Other formats cannot carry the kept sections: named in data_left_out.
    const std::vector<std::string> lost = data_left_out(mesh, "out.vtu");
    ASSERT_EQ(lost.size(), 2u);
    EXPECT_NE(lost[0].find("$NodeData 'temperature'"), std::string::npos) << lost[0];
    EXPECT_NE(lost[1].find("$ElementNodeData 'strain'"), std::string::npos) << lost[1];
    EXPECT_NE(lost[1].find("vtu"), std::string::npos) << lost[1];
}

TEST(DataArrays, VtuToGmshAndBackKeepsTheArrays) {
    const Mesh mesh = mesh_with_arrays();
    test::TempDir dir;
    write_mesh(dir.file("a.vtu"), mesh);
    for (bool binary : {false, true}) {
        WriteOptions options;
        options.binary = binary;
        write_mesh(dir.file("b.msh"), read_mesh(dir.file("a.vtu")), Format::Auto, options);
        const Mesh msh = read_mesh(dir.file("b.msh"));
        expect_same_arrays(mesh.cell_data, msh.cell_data, true);
        expect_same_arrays(mesh.point_data, msh.point_data, true);
        write_mesh(dir.file("c.vtu"), msh);
        Mesh back = read_mesh(dir.file("c.vtu"));
        // The physical tags of the .msh come back as the VTU's "ref" array (and as block refs).
        ASSERT_EQ(back.cell_data.back().name, "ref");
        back.cell_data.pop_back();
        expect_same_arrays(mesh.cell_data, back.cell_data, true);
        expect_same_arrays(mesh.point_data, back.point_data, true);
        test::expect_same_points(mesh, back);
    }
}

TEST(DataArrays, FormatsWithoutArraysNameWhatTheyLeaveOut) {
    Mesh mesh = mesh_with_arrays();
    const std::vector<std::string> lost = data_left_out(mesh, "out.off");
    ASSERT_EQ(lost.size(), 5u);
    EXPECT_EQ(lost[0], "point array 'temperature' (Float64, 1 component): off files have no place for it");
    EXPECT_EQ(lost[4], "cell array 'flux' (Float32, 3 components): off files have no place for it");
    EXPECT_EQ(data_left_out(mesh, "out.stl").size(), 5u);
    EXPECT_TRUE(data_left_out(mesh, "out.msh").empty());
    EXPECT_TRUE(data_left_out(mesh, "out.vtk").empty());
    mesh.point_data.clear();
    mesh.cell_data.clear();
    EXPECT_TRUE(data_left_out(mesh, "out.off").empty());
}

TEST(DataArrays, ReferenceArraysStillGiveTheRefsAndAreNotRepeated) {
    Mesh mesh = test::jittered_tet_cube(1, 0.0);
    const std::size_t cells = element_count(mesh);
    std::vector<std::int64_t> ids;
    for (std::size_t c = 0; c < cells; ++c) ids.push_back(static_cast<std::int64_t>(c % 2) + 5);
    mesh.cell_data = {ints("CellEntityIds", ValueType::Int32, ids)};
    for (ElementBlock& b : mesh.blocks) b.ref.clear();
    test::TempDir dir;
    write_mesh(dir.file("a.vtu"), mesh);
    const std::string text = test::read_file(dir.file("a.vtu"));
    EXPECT_EQ(text.find("Name=\"ref\""), std::string::npos);  // CellEntityIds carries them
    const Mesh back = read_mesh(dir.file("a.vtu"));
    ASSERT_EQ(back.blocks.size(), 1u);
    EXPECT_EQ(back.blocks[0].ref, (std::vector<std::int32_t>(ids.begin(), ids.end())));
    expect_same_arrays(mesh.cell_data, back.cell_data);
    write_mesh(dir.file("a.vtu"), back);  // read refs and the array agree: still no "ref"
    EXPECT_EQ(test::read_file(dir.file("a.vtu")).find("Name=\"ref\""), std::string::npos);
    // Gmsh carries them as physical tags, not as $ElementData.
    write_mesh(dir.file("b.msh"), back);
    const std::string msh = test::read_file(dir.file("b.msh"));
    EXPECT_EQ(msh.find("$ElementData"), std::string::npos);
    std::vector<std::int32_t> refs;
    for (const ElementBlock& b : read_mesh(dir.file("b.msh")).blocks) refs.insert(refs.end(), b.ref.begin(), b.ref.end());
    EXPECT_EQ(refs, back.blocks[0].ref);
}

TEST(DataArrays, LegacyVtkAttributesAndSplitCells) {
    // SCALARS with a lookup table, VECTORS, a FIELD array with an encoded
    // name, and a polyline cell whose data goes to both its segments.
    const std::string text =
        "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\n"
        "CELLS 2 7\n3 0 1 2\n2 0 1\nCELL_TYPES 2\n5\n3\n"
        "CELL_DATA 2\nSCALARS mat int 1\nLOOKUP_TABLE default\n4 -9\n"
        "POINT_DATA 3\nVECTORS v float\n0.1 0.2 0.3 1 2 3 4 5 6\nFIELD FieldData 1\nmy%20name 2 3 unsigned_char\n1 2 3 4 5 255\n";
    test::TempDir dir;
    test::write_file(dir.file("in.vtk"), text);
    const Mesh mesh = read_mesh(dir.file("in.vtk"));
    ASSERT_EQ(mesh.cell_data.size(), 1u);
    EXPECT_EQ(mesh.cell_data[0].integers, (std::vector<std::int64_t>{4, -9}));
    ASSERT_EQ(mesh.point_data.size(), 2u);
    EXPECT_EQ(mesh.point_data[0].type, ValueType::Float32);
    EXPECT_EQ(mesh.point_data[0].reals[0], static_cast<double>(0.1f));
    EXPECT_EQ(mesh.point_data[1].name, "my name");
    EXPECT_EQ(mesh.point_data[1].type, ValueType::UInt8);
    EXPECT_EQ(mesh.point_data[1].integers.back(), 255);
    for (bool binary : {false, true}) {
        WriteOptions options;
        options.binary = binary;
        write_mesh(dir.file("out.vtk"), mesh, Format::Auto, options);
        const Mesh back = read_mesh(dir.file("out.vtk"));
        expect_same_arrays(mesh.point_data, back.point_data);
        expect_same_arrays(mesh.cell_data, back.cell_data);
    }

    const std::string polyline =
        "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\n"
        "CELLS 2 8\n3 0 1 2\n3 0 1 2\nCELL_TYPES 2\n5\n4\nCELL_DATA 2\nSCALARS w double 1\nLOOKUP_TABLE default\n1.5 2.5\n";
    test::write_file(dir.file("poly.vtk"), polyline);
    const Mesh split = read_mesh(dir.file("poly.vtk"));
    ASSERT_EQ(split.cell_data.size(), 1u);
    EXPECT_EQ(split.cell_data[0].reals, (std::vector<double>{1.5, 2.5, 2.5}));  // triangle, then two segments
}

TEST(DataArrays, VtuPiecesAreJoinedByName) {
    // Two pieces; the second has no "w" cell array and no point data: fill values.
    auto piece = [](const std::string& point_data, const std::string& cell_data) {
        return "<Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">" + point_data +
               "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\">0 0 0 1 0 0 0 1 0</DataArray></Points>"
               "<Cells><DataArray type=\"Int32\" Name=\"connectivity\">0 1 2</DataArray><DataArray type=\"Int32\" "
               "Name=\"offsets\">3</DataArray><DataArray type=\"UInt8\" Name=\"types\">5</DataArray></Cells>" +
               cell_data + "</Piece>";
    };
    const std::string vtu =
        "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>" +
        piece("<PointData><DataArray type=\"Float64\" Name=\"T\">1 2 3</DataArray></PointData>",
              "<CellData><DataArray type=\"Int16\" Name=\"m\">-4</DataArray><DataArray type=\"Float64\" "
              "Name=\"w\">0.5</DataArray><DataArray type=\"String\" Name=\"s\">abc</DataArray></CellData>") +
        piece("", "<CellData><DataArray type=\"Int16\" Name=\"m\">9</DataArray></CellData>") +
        "</UnstructuredGrid></VTKFile>";
    test::TempDir dir;
    test::write_file(dir.file("p.vtu"), vtu);
    const Mesh mesh = read_mesh(dir.file("p.vtu"));
    ASSERT_EQ(mesh.cell_data.size(), 2u);
    EXPECT_EQ(mesh.cell_data[0].type, ValueType::Int16);
    EXPECT_EQ(mesh.cell_data[0].integers, (std::vector<std::int64_t>{-4, 9}));
    ASSERT_EQ(mesh.cell_data[1].reals.size(), 2u);
    EXPECT_EQ(mesh.cell_data[1].reals[0], 0.5);
    EXPECT_TRUE(std::isnan(mesh.cell_data[1].reals[1]));
    ASSERT_EQ(mesh.point_data.size(), 1u);
    EXPECT_EQ(mesh.point_data[0].reals.size(), 6u);
    EXPECT_TRUE(std::isnan(mesh.point_data[0].reals[5]));
    // The String array cannot be kept: every output names it.
    const std::vector<std::string> lost = data_left_out(mesh, "out.vtu");
    ASSERT_EQ(lost.size(), 1u);
    EXPECT_EQ(lost[0], "cell array 's' (type String): not read (unsupported type)");
}

TEST(DataArrays, BadArraysGiveClearErrors) {
    test::TempDir dir;
    const std::string vtu =
        "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">"
        "<PointData><DataArray type=\"Int8\" Name=\"small\" format=\"ascii\">1 2 300</DataArray></PointData>"
        "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points>"
        "<Cells><DataArray type=\"Int32\" Name=\"connectivity\">0 1 2</DataArray><DataArray type=\"Int32\" Name=\"offsets\">3</DataArray>"
        "<DataArray type=\"UInt8\" Name=\"types\">5</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>";
    test::write_file(dir.file("bad.vtu"), vtu);
    try {
        read_mesh(dir.file("bad.vtu"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("array 'small': invalid Int8 value '300'"), std::string::npos) << e.what();
    }
    Mesh mesh = test::jittered_tet_cube(1, 0.0);
    mesh.point_data = {reals("short", ValueType::Float64, {1.0, 2.0})};
    EXPECT_THROW(validate(mesh, "m"), InputError);
    EXPECT_THROW(write_mesh(dir.file("short.vtu"), mesh), OutputError);
}

}  // namespace
}  // namespace dmo
