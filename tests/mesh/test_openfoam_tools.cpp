// Interoperability with OpenFOAM's own tools (Debian's openfoam package); skipped where the
// tools are not installed.
#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

#include "mesh/cell_types.h"
#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/openfoam/openfoam_writer.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;

constexpr const char* kOpenFoamEnvironment = "/usr/share/openfoam/etc/bashrc";

// Runs an OpenFOAM utility in caseDir, its output in caseDir/log.<utility>; true on exit status 0.
bool runUtility(const fs::path& caseDir, const std::string& utility) {
    const std::string command = "bash -c 'source " + std::string(kOpenFoamEnvironment) + " >/dev/null 2>&1; cd \"" + caseDir.string() +
                                "\" && " + utility + " > log." + utility.substr(0, utility.find(' ')) + " 2>&1'";
    return std::system(command.c_str()) == 0;
}

// A case folder holding only system/ (controlDict and friends), for a mesher to fill.
void writeCaseSystemFolder(const fs::path& dir) {
    writeOpenFoamMesh(generateMesh("gen:hexbox?nx=1&ny=1&nz=1"), dir, {});
    fs::remove_all(dir / "constant");
}

class OpenFoamTools : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(kOpenFoamEnvironment)) GTEST_SKIP() << "OpenFOAM is not installed (Debian package openfoam)";
    }
};

// foamFormatConvert rewrites the real case in binary (faceCompactList, binary fields); the
// reader gets the same topology, the same fields bit for bit, and points within an ulp
// (OpenFOAM's own ASCII parsing rounds a few of them differently).
TEST_F(OpenFoamTools, ReadsWhatFoamFormatConvertWrites) {
    const fs::path dir = testing::scratchFolder("foamFormatConvert");
    testing::copyPolyMesh(testing::hotRoomDual(), dir);
    fs::copy(testing::hotRoomDual() / "system", dir / "system");
    fs::copy(testing::hotRoomDual() / "500", dir / "500");
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        fs::permissions(entry.path(), fs::perms::owner_write, fs::perm_options::add);
    std::string control = testing::readText(dir / "system/controlDict");
    const size_t format = control.find("writeFormat");
    ASSERT_NE(format, std::string::npos);
    control.replace(format, control.find(';', format) - format, "writeFormat binary");
    testing::writeText(dir / "system/controlDict", control);
    ASSERT_TRUE(runUtility(dir, "foamFormatConvert")) << testing::readText(dir / "log.foamFormatConvert");
    ASSERT_NE(testing::readText(dir / "constant/polyMesh/faces").find("faceCompactList"), std::string::npos);
    ASSERT_NE(testing::readText(dir / "500/T").find("format      binary"), std::string::npos);

    const Mesh original = readOpenFoamCase(testing::hotRoomDual());
    const Mesh converted = readOpenFoamCase(dir);
    testing::expectSameMesh(original, converted, 1e-15);
    for (const char* field : {"T", "U", "p", "k"})
        EXPECT_EQ(converted.fields.load(converted, field, "500").values, original.fields.load(original, field, "500").values) << field;
}

// checkMesh finds no topological problem in what the generators make, and counts the same
// cell types.
TEST_F(OpenFoamTools, CheckMeshAcceptsTheGeneratorsTopology) {
    for (const char* spec : {"gen:hexbox?nx=5&ny=4&nz=3", "gen:mixed?nx=8&ny=3&nz=8", "gen:poly?cells=1500"}) {
        const fs::path dir = testing::scratchFolder(std::string("checkMesh_") + (spec + 4));
        writeOpenFoamMesh(generateMesh(spec), dir, {FoamFormat::Binary, false});
        runUtility(dir, "checkMesh -allTopology");  // the exit status also counts geometric complaints
        const std::string log = testing::readText(dir / "log.checkMesh");
        const size_t topology = log.find("Checking topology...");
        const size_t geometry = log.find("Checking geometry...");
        ASSERT_NE(topology, std::string::npos) << log;
        ASSERT_NE(geometry, std::string::npos) << log;
        const std::string section = log.substr(topology, geometry - topology);
        EXPECT_EQ(section.find("***"), std::string::npos) << spec << "\n" << section;
        EXPECT_NE(section.find("Topological cell zip-up check OK."), std::string::npos) << spec << "\n" << section;
        if (std::string(spec).starts_with("gen:mixed")) {
            EXPECT_NE(log.find("hexahedra:     48"), std::string::npos) << log;
            EXPECT_NE(log.find("tetrahedra:    312"), std::string::npos) << log;
        }
    }
}

// The number after `label` in a checkMesh log ("    cells:            462"), or -1.
long checkMeshCount(const std::string& log, const std::string& label) {
    const size_t at = log.find(label);
    return at == std::string::npos ? -1 : std::stol(log.substr(at + label.size()));
}

// Meshes made by OpenFOAM itself: hexahedra from blockMesh, then their dual polyhedra from
// polyDualMesh; the reader agrees with checkMesh's counts.
TEST_F(OpenFoamTools, ReadsBlockMeshAndPolyDualMesh) {
    const fs::path dir = testing::scratchFolder("blockMesh");
    writeCaseSystemFolder(dir);
    testing::writeText(dir / "system/blockMeshDict",
                       "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n"
                       "convertToMeters 1;\n"
                       "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
                       "blocks (hex (0 1 2 3 4 5 6 7) (10 6 5) simpleGrading (1 1 1));\n"
                       "edges ();\n"
                       "boundary (walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); });\n"
                       "mergePatchPairs ();\n");
    ASSERT_TRUE(runUtility(dir, "blockMesh")) << testing::readText(dir / "log.blockMesh");
    const Mesh hexes = readOpenFoamCase(dir);
    EXPECT_EQ(hexes.cellCount, 300u);
    EXPECT_EQ(hexes.points.size(), 11u * 7 * 6);
    ASSERT_EQ(hexes.patches.size(), 1u);
    EXPECT_EQ(hexes.patches[0].name, "walls");
    EXPECT_EQ(hexes.patches[0].size, 2u * (10 * 6 + 10 * 5 + 6 * 5));

    ASSERT_TRUE(runUtility(dir, "polyDualMesh 60 -overwrite")) << testing::readText(dir / "log.polyDualMesh");
    runUtility(dir, "checkMesh");
    const std::string log = testing::readText(dir / "log.checkMesh");
    const Mesh dual = readOpenFoamCase(dir);
    EXPECT_EQ(long(dual.cellCount), checkMeshCount(log, "cells:"));
    EXPECT_EQ(long(dual.cellCount), 11 * 7 * 6);  // one dual cell per hex-mesh point
    EXPECT_EQ(long(dual.faceCount()), checkMeshCount(log, "faces:"));
    EXPECT_EQ(long(dual.points.size()), checkMeshCount(log, "points:"));
    EXPECT_EQ(std::count_if(dual.neighbour.begin(), dual.neighbour.end(), [](int32_t n) { return n != kNoCell; }),
              checkMeshCount(log, "internal faces:"));
}

// Tetrahedra from gmsh (a non-convex box with a bore, the kind of mesh VTK's ray casters are
// measured on), converted by gmshToFoam: the reader agrees with checkMesh and sees only
// tetrahedra; their polyDualMesh dual reads as general polyhedra.
TEST_F(OpenFoamTools, ReadsGmshTetrahedraAndTheirDual) {
    if (std::system("command -v gmsh >/dev/null 2>&1") != 0) GTEST_SKIP() << "gmsh is not installed (Debian package gmsh)";
    const fs::path dir = testing::scratchFolder("gmshBore");
    writeCaseSystemFolder(dir);
    testing::writeText(dir / "bore.geo",
                       "SetFactory(\"OpenCASCADE\");\n"
                       "Box(1) = {0, 0, 0, 2, 1, 1};\n"
                       "Cylinder(2) = {0.6, -0.1, 0.5, 0, 1.2, 0, 0.25};\n"
                       "BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };\n"
                       "Physical Surface(\"walls\") = Surface{:};\n"
                       "Physical Volume(\"solid\") = {3};\n"
                       "Mesh.CharacteristicLengthMax = 0.15;\n");
    const std::string gmsh = "cd \"" + dir.string() + "\" && gmsh -3 bore.geo -o bore.msh -format msh22 -nt 1 > log.gmsh 2>&1";
    ASSERT_EQ(std::system(gmsh.c_str()), 0) << testing::readText(dir / "log.gmsh");
    ASSERT_TRUE(runUtility(dir, "gmshToFoam bore.msh")) << testing::readText(dir / "log.gmshToFoam");
    runUtility(dir, "checkMesh");
    std::string log = testing::readText(dir / "log.checkMesh");
    const Mesh tets = readOpenFoamCase(dir);
    EXPECT_GT(tets.cellCount, 500u);
    EXPECT_EQ(long(tets.cellCount), checkMeshCount(log, "cells:"));
    EXPECT_EQ(long(tets.faceCount()), checkMeshCount(log, "faces:"));
    EXPECT_EQ(long(tets.points.size()), checkMeshCount(log, "points:"));
    EXPECT_EQ(countCellTypes(tets)[size_t(CellType::Tet)], tets.cellCount);

    // polyDualMesh leaves the gmsh cell zone empty; drop it as the shared data's recipe does.
    fs::remove_all(dir / "constant/polyMesh/cellZones");
    fs::remove_all(dir / "constant/polyMesh/sets");
    ASSERT_TRUE(runUtility(dir, "polyDualMesh 60 -overwrite -concaveMultiCells")) << testing::readText(dir / "log.polyDualMesh");
    fs::remove_all(dir / "constant/polyMesh/cellZones");
    runUtility(dir, "checkMesh");
    log = testing::readText(dir / "log.checkMesh");
    const Mesh dual = readOpenFoamCase(dir);
    EXPECT_EQ(long(dual.cellCount), checkMeshCount(log, "cells:"));
    EXPECT_EQ(long(dual.faceCount()), checkMeshCount(log, "faces:"));
    EXPECT_GT(countCellTypes(dual)[size_t(CellType::Polyhedron)], dual.cellCount / 2);
}

}  // namespace
}  // namespace facetray::mesh
