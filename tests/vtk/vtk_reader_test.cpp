#include <gtest/gtest.h>

#include "support/signed_volumes.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>

#include <nlohmann/json.hpp>

#include "mesh/cell_types.h"
#include "mesh/mesh_error.h"
#include "mesh/vtk/vtk_readers.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;

// Written at test time by tools/make_vtk_test_files.py (the CTest fixture), with VTK itself.
const fs::path kVtkFiles = FACETRAY_VTK_TEST_FILES;

Mesh readAny(const fs::path& path) { return path.extension() == ".vtu" ? readVtu(path) : readLegacyVtk(path); }

nlohmann::json expectations() {
    std::ifstream in(kVtkFiles / "expected.json");
    if (!in) return nullptr;
    return nlohmann::json::parse(in);
}

std::optional<CellType> standardType(int vtkType) {
    switch (vtkType) {
        case 10: return CellType::Tet;
        case 11:
        case 12: return CellType::Hex;
        case 13: return CellType::Prism;
        case 14: return CellType::Pyramid;
        default: return std::nullopt;  // a polyhedron's shape depends on its faces
    }
}

TEST(VtkFiles, EveryEncodingReadsAsVtkDescribesIt) {
    const nlohmann::json all = expectations();
    if (all.is_null()) GTEST_SKIP() << "no VTK test files in " << kVtkFiles << " (/usr/bin/python3 lacks vtk)";
    ASSERT_GE(all.size(), 20u);
    for (const auto& [file, expected] : all.items()) {
        SCOPED_TRACE(file);
        const Mesh mesh = readAny(kVtkFiles / file);
        EXPECT_EQ(mesh.points.size(), expected["points"].get<size_t>());
        ASSERT_EQ(mesh.cellCount, expected["cells"].get<uint32_t>());
        EXPECT_EQ(mesh.faceCount(), expected["faces"].get<uint32_t>());
        const auto interior = std::count_if(mesh.neighbour.begin(), mesh.neighbour.end(), [](int32_t n) { return n != kNoCell; });
        EXPECT_EQ(interior, expected["interior_faces"].get<long>());

        const CellFaces cellFaces = CellFaces::build(mesh);
        const std::vector<double> volumes = testing::signedCellVolumes(mesh);
        for (uint32_t c = 0; c < mesh.cellCount; ++c) {
            EXPECT_EQ(cellFaces.count(c), expected["faces_per_cell"][c].get<uint32_t>()) << "cell " << c;
            EXPECT_GT(volumes[c], 0.0) << "cell " << c;
            if (!expected["volumes"].is_null()) {
                EXPECT_NEAR(volumes[c], expected["volumes"][c].get<double>(), 1e-6) << "cell " << c;
            }
            if (auto type = standardType(expected["cell_types"][c].get<int>())) {
                EXPECT_EQ(classifyCell(mesh, cellFaces, c), *type) << "cell " << c;
            }
        }
        const double total = std::accumulate(volumes.begin(), volumes.end(), 0.0);
        EXPECT_NEAR(total, expected["total_volume"].get<double>(), 1e-6 * total);

        EXPECT_EQ(mesh.fields.timeSteps, std::vector<std::string>{"0"});
        EXPECT_EQ(mesh.fields.fields.size(), expected["arrays"].size());
        std::set<std::string> pointNames;
        for (const auto& array : expected["arrays"]) {
            const bool point = array["location"] == "point";
            std::string name = array["name"];
            // A cell array named like a point array is offered as NAME_cell.
            if (point) pointNames.insert(name);
            else if (pointNames.count(name)) name += "_cell";
            SCOPED_TRACE(name);
            const FieldInfo* info = mesh.fields.find(name);
            ASSERT_NE(info, nullptr);
            EXPECT_EQ(info->location, point ? FieldLocation::Point : FieldLocation::Cell);
            EXPECT_EQ(info->components, array["components"].get<int>());
            const FieldData data = mesh.fields.load(mesh, name, "0");
            ASSERT_EQ(data.values.size(), array["count"].get<size_t>());
            const double scale = std::max({1.0, std::abs(array["min"].get<double>()), std::abs(array["max"].get<double>())});
            EXPECT_NEAR(*std::min_element(data.values.begin(), data.values.end()), array["min"].get<double>(), 1e-6 * scale);
            EXPECT_NEAR(*std::max_element(data.values.begin(), data.values.end()), array["max"].get<double>(), 1e-6 * scale);
            EXPECT_NEAR(std::accumulate(data.values.begin(), data.values.end(), 0.0), array["sum"].get<double>(),
                        1e-6 * scale * double(data.values.size()));
            const auto& head = array["head"];
            for (size_t i = 0; i < head.size(); ++i)
                EXPECT_NEAR(data.values[i], head[i].get<double>(), 1e-6 * scale) << "value " << i;
        }
    }
}

// Cut or damaged copies of every VTK-written file: each either reads (if the damage only
// hit values) or fails with a MeshError naming the file; the half-length cut always fails.
TEST(VtkFiles, TruncatedAndDamagedFilesFailCleanly) {
    const nlohmann::json all = expectations();
    if (all.is_null()) GTEST_SKIP() << "no VTK test files in " << kVtkFiles;
    const fs::path dir = fs::path(FACETRAY_TEST_OUTPUT_DIR) / "vtk_damaged";
    fs::create_directories(dir);
    for (const auto& [file, expected] : all.items()) {
        std::ifstream in(kVtkFiles / file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (bytes.size() > (1u << 20)) continue;  // the small files cover every layout; keeps this quick
        for (double cut : {0.05, 0.5, 0.9, 0.995}) {
            const fs::path damaged = dir / ("cut_" + std::to_string(int(cut * 1000)) + "_" + file);
            std::ofstream(damaged, std::ios::binary) << bytes.substr(0, size_t(bytes.size() * cut));
            SCOPED_TRACE(damaged.string());
            try {
                readAny(damaged);
                EXPECT_NE(cut, 0.5) << "half a file read without an error";
            } catch (const MeshError& e) {
                EXPECT_NE(std::string(e.what()).find(damaged.string()), std::string::npos) << e.what();
            }
        }
        for (size_t at : {bytes.size() / 3, bytes.size() / 2, bytes.size() * 3 / 4}) {
            std::string garbage = bytes;
            for (size_t k = at; k < std::min(at + 24, garbage.size()); ++k) garbage[k] = char(0x9b ^ (k * 37));
            const fs::path damaged = dir / ("garbage_" + std::to_string(at) + "_" + file);
            std::ofstream(damaged, std::ios::binary) << garbage;
            SCOPED_TRACE(damaged.string());
            try {
                readAny(damaged);
            } catch (const MeshError& e) {
                EXPECT_NE(std::string(e.what()).find(damaged.string()), std::string::npos) << e.what();
            }
        }
    }
}

// Hand-written files for each kind of bad content, with the message each must give.
fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(FACETRAY_TEST_OUTPUT_DIR) / "vtk_bad";
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
}

void expectError(const fs::path& path, const std::string& fragment) {
    try {
        readAny(path);
        ADD_FAILURE() << path << " read without an error; expected '" << fragment << "'";
    } catch (const MeshError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
}

struct VtuParts {
    std::string points = "0 0 0  1 0 0  0 1 0  0 0 1";
    std::string pointCount = "4", cellCount = "1";
    std::string connectivity = "0 1 2 3", offsets = "4", types = "10";
    std::string extraCells, cellData;
};

std::string vtu(const VtuParts& p) {
    return R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    <Piece NumberOfPoints=")" + p.pointCount + R"(" NumberOfCells=")" + p.cellCount + R"(">
      <CellData>)" + p.cellData + R"(</CellData>
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">)" + p.points + R"(</DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">)" + p.connectivity + R"(</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">)" + p.offsets + R"(</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">)" + p.types + R"(</DataArray>)" + p.extraCells + R"(
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";
}

TEST(VtuErrors, HandWrittenFileReads) {
    const Mesh mesh = readVtu(writeFile("good.vtu", vtu({})));
    EXPECT_EQ(mesh.cellCount, 1u);
    EXPECT_EQ(mesh.faceCount(), 4u);
    EXPECT_NEAR(testing::signedCellVolumes(mesh)[0], 1.0 / 6.0, 1e-12);
}

TEST(VtuErrors, EachProblemIsNamed) {
    expectError(writeFile("garbage.vtu", "\x01\x02 this is not xml <<<"), "is not well-formed XML");
    const std::string good = vtu({});
    expectError(writeFile("truncated.vtu", good.substr(0, good.size() / 2)), "line ");
    expectError(writeFile("polydata.vtu", R"(<VTKFile type="PolyData"><PolyData/></VTKFile>)"), "not an UnstructuredGrid");
    VtuParts p;
    p.connectivity = "0 1 2";
    expectError(writeFile("short_connectivity.vtu", vtu(p)), "offsets entry 0 is 4, not between the previous offset 0 and the connectivity size 3");
    p = {};
    p.points = "0 0 0  1 0 0  0 1 0";
    expectError(writeFile("few_points.vtu", vtu(p)), "line 7: DataArray '' has 9 values but 12 are expected");
    p = {};
    p.connectivity = "0 1 2 9";
    expectError(writeFile("out_of_range.vtu", vtu(p)), "cell 0 refers to point 9, outside 0..3");
    p = {};
    p.types = "5";
    expectError(writeFile("triangle.vtu", vtu(p)), "cell 0 has VTK cell type 5");
    p = {};
    p.points = "0 0 0  1 0 x  0 1 0  0 0 1";
    expectError(writeFile("not_a_number.vtu", vtu(p)), "value 5 is 'x', not a number");
    p = {};
    p.cellData = R"(<DataArray type="Float64" Name="T" format="ascii">1 2</DataArray>)";
    expectError(writeFile("field_count.vtu", vtu(p)), "DataArray 'T' has 2 values but 1 are expected");
    p = {};
    p.cellData = R"(<DataArray type="Float64" Name="T" format="binary">AAAA$$$$</DataArray>)";
    expectError(writeFile("bad_base64.vtu", vtu(p)), "DataArray 'T' (binary): the base64 data holds the character '$'");
    p = {};
    p.cellData = R"(<DataArray type="Float64" Name="T" format="binary">QAAAAAAAAAA=</DataArray>)";  // header says 64 bytes
    expectError(writeFile("short_binary.vtu", vtu(p)), "its header announces 64 bytes");
    p = {};
    p.cellData = R"(<DataArray type="Float64" Name="T" format="appended" offset="0"/>)";
    expectError(writeFile("no_appended.vtu", vtu(p)), "the file has no AppendedData element");
    // Connectivity stored as Float32 0 1 2.5 3 (a UInt64 byte count of 16, then the floats).
    std::string fractional = vtu({});
    const std::string asciiConnectivity = R"(<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3</DataArray>)";
    fractional.replace(fractional.find(asciiConnectivity), asciiConnectivity.size(),
                       R"(<DataArray type="Float32" Name="connectivity" format="binary">EAAAAAAAAAAAAAAAAACAPwAAIEAAAEBA</DataArray>)");
    expectError(writeFile("fractional_connectivity.vtu", fractional),
                "DataArray 'connectivity': value 2 is not a whole number an index can hold");
}

TEST(VtuErrors, PolyhedronFaceStreams) {
    VtuParts p;
    p.types = "42";
    // A tetrahedron as a polyhedron: 4 faces, each 3 points.
    p.extraCells = R"(<DataArray type="Int64" Name="faces" format="ascii">4 3 0 1 2 3 0 1 3 3 1 2 3 3 2 0 3</DataArray>
        <DataArray type="Int64" Name="faceoffsets" format="ascii">17</DataArray>)";
    const Mesh mesh = readVtu(writeFile("poly_good.vtu", vtu(p)));
    EXPECT_NEAR(testing::signedCellVolumes(mesh)[0], 1.0 / 6.0, 1e-12);

    p.extraCells = R"(<DataArray type="Int64" Name="faces" format="ascii">4 3 0 1 2 2 0 1 3 1 2 3 3 2 0 3</DataArray>
        <DataArray type="Int64" Name="faceoffsets" format="ascii">16</DataArray>)";
    expectError(writeFile("poly_short_face.vtu", vtu(p)), "cell 0 (polyhedron): face 1 has 2 points; a face needs at least 3");
    p.extraCells = R"(<DataArray type="Int64" Name="faces" format="ascii">4 3 0 1 2 3 0 1 3 3 1 2 3 3 2 0 3</DataArray>
        <DataArray type="Int64" Name="faceoffsets" format="ascii">40</DataArray>)";
    expectError(writeFile("poly_offset.vtu", vtu(p)), "faceoffsets entry 0 is 40");
    p.extraCells = R"(<DataArray type="Int64" Name="faces" format="ascii">4 3 0 1 2 3 0 1 3 3 1 2 3 3 2 0</DataArray>
        <DataArray type="Int64" Name="faceoffsets" format="ascii">16</DataArray>)";
    expectError(writeFile("poly_cut.vtu", vtu(p)), "face 3 claims 3 points but the face stream ends after 2");
    p.extraCells = "";
    expectError(writeFile("poly_no_faces.vtu", vtu(p)), "cell 0 (polyhedron): the file gives no faces for it");
}

std::string legacy(const std::string& cells, const std::string& types = "CELL_TYPES 1\n10\n", const std::string& tail = "") {
    return "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0\n0 1 0 0 0 1\n" +
           cells + types + tail;
}

TEST(LegacyVtkErrors, HandWrittenFileReads) {
    const Mesh mesh = readLegacyVtk(writeFile("good.vtk", legacy("CELLS 1 5\n4 0 1 2 3\n", "CELL_TYPES 1\n10\n",
                                                                 "CELL_DATA 1\nSCALARS T double 1\nLOOKUP_TABLE default\n7.5\n")));
    EXPECT_EQ(mesh.cellCount, 1u);
    EXPECT_EQ(mesh.fields.load(mesh, "T", "0").values, std::vector<float>{7.5f});
    const Mesh poly = readLegacyVtk(writeFile("poly.vtk", legacy("CELLS 1 18\n17 4 3 0 1 2 3 0 1 3 3 1 2 3 3 2 0 3\n", "CELL_TYPES 1\n42\n")));
    EXPECT_NEAR(testing::signedCellVolumes(poly)[0], 1.0 / 6.0, 1e-12);
}

// The less common attribute sections: read (tensors and colour tables skipped), in order.
TEST(LegacyVtkErrors, EveryAttributeSectionReads) {
    const std::string tail =
        "FIELD FieldData 1\nTIME 1 1 double\n2.5\n"  // data set field data: not a field
        "POINT_DATA 4\n"
        "SCALARS twoComponents float 2\n0 1 2 3 4 5 6 7\n"  // no LOOKUP_TABLE line
        "NORMALS n float\n1 0 0 0 1 0 0 0 1 1 1 1\n"
        "METADATA\nINFORMATION 0\n\n"
        "TENSORS stress double\n"
        "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8 9\n"
        "GLOBAL_IDS ids vtktypeint64\n10 11 12 13\n"
        "LOOKUP_TABLE colours 2\n0 0 0 1 1 1 1 1\n"
        "CELL_DATA 1\n"
        "COLOR_SCALARS rgb 3\n0.5 0.25 1\n"
        "SCALARS ids int 1\nLOOKUP_TABLE default\n42\n";
    const Mesh mesh = readLegacyVtk(writeFile("attributes.vtk", legacy("CELLS 1 5\n4 0 1 2 3\n", "CELL_TYPES 1\n10\n", tail)));
    std::vector<std::string> names;
    for (const FieldInfo& f : mesh.fields.fields) names.push_back(f.name);
    EXPECT_EQ(names, (std::vector<std::string>{"n", "ids", "rgb", "ids_cell"}));
    EXPECT_EQ(mesh.fields.load(mesh, "n", "0").values[9], 1.0f);
    EXPECT_EQ(mesh.fields.load(mesh, "ids", "0").values, (std::vector<float>{10, 11, 12, 13}));
    EXPECT_EQ(mesh.fields.load(mesh, "rgb", "0").values, (std::vector<float>{0.5f, 0.25f, 1.0f}));
    EXPECT_EQ(mesh.fields.load(mesh, "ids_cell", "0").values, std::vector<float>{42});
    EXPECT_EQ(mesh.fields.find("ids_cell")->location, FieldLocation::Cell);
}

TEST(LegacyVtkErrors, EachProblemIsNamed) {
    expectError(writeFile("garbage.vtk", "\x7f\x45LF garbage"), "line 1: is not a legacy VTK file");
    expectError(writeFile("truncated.vtk", legacy("CELLS 1 5\n4 0 1\n", "")), "line 8: the file ends after 3 of the 5 values of CELLS");
    expectError(writeFile("few_points.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 float\n0 0 0\n"),
                "the file ends after 3 of the 15 values of POINTS");
    expectError(writeFile("bad_number.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 1 float\n0\n0 zero\n"),
                "line 7: value 2 of POINTS is 'zero', not a number");
    expectError(writeFile("row_too_long.vtk", legacy("CELLS 1 5\n9 0 1 2 3\n")), "line 8: cell 0 claims 9 entries but only 4 remain");
    expectError(writeFile("count_mismatch.vtk", legacy("CELLS 1 5\n4 0 1 2 3\n", "CELL_TYPES 2\n10 10\n")),
                "CELLS describes 1 cells but CELL_TYPES lists 2");
    expectError(writeFile("out_of_range.vtk", legacy("CELLS 1 5\n4 0 1 2 4\n")), "cell 0 refers to point 4, outside 0..3");
    expectError(writeFile("unknown_type.vtk", legacy("CELLS 1 5\n4 0 1 2 3\n", "CELL_TYPES 1\n9\n")), "cell 0 has VTK cell type 9");
    expectError(writeFile("short_face.vtk", legacy("CELLS 1 17\n16 4 3 0 1 2 2 0 1 3 1 2 3 3 2 0 3\n", "CELL_TYPES 1\n42\n")),
                "cell 0 (polyhedron): face 1 has 2 points");
    expectError(writeFile("cell_data_count.vtk", legacy("CELLS 1 5\n4 0 1 2 3\n", "CELL_TYPES 1\n10\n", "CELL_DATA 2\n")),
                "line 12: CELL_DATA has 2 tuples but the file has 1 cells");
    expectError(writeFile("unknown_section.vtk", legacy("CELLS 1 5\n4 0 1 2 3\n", "CELL_TYPES 1\n10\n", "BANANAS 3\n")),
                "line 12: 'BANANAS' is not a section");
    expectError(writeFile("polydata.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\n"), "line 4: the data set is 'POLYDATA'");
    expectError(writeFile("no_cells.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 1 float\n0 0 0\n"),
                "has no CELLS section");
    expectError(writeFile("offsets.vtk", legacy("CELLS 2 4\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2 3\n")),
                "the OFFSETS run from 0 to 3, not from 0 to the 4 CONNECTIVITY entries");
    std::string binary = "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
    binary += std::string(20, '\0');
    expectError(writeFile("binary_short.vtk", binary), "POINTS needs 48 bytes of binary data but the file ends after 20");
    // Offsets as big-endian doubles 0 and 1e27: past what an index holds (converting it was undefined).
    std::string huge = "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n";
    huge += std::string(48, '\0') + "\nCELLS 2 4\nOFFSETS double\n" + std::string(8, '\0') + "\x45\x89\xd9\x71\xe4\xfe\x84\x02\n";
    expectError(writeFile("binary_huge_offset.vtk", huge), "binary value 1 of OFFSETS is not a whole number an index can hold");
}

}  // namespace
}  // namespace facetray::mesh
