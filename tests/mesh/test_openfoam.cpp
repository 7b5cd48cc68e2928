#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "mesh/generators/generate.h"
#include "mesh/mesh_error.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/openfoam/openfoam_writer.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;
using testing::errorOf;

class HotRoomDual : public ::testing::Test {
protected:
    static void SetUpTestSuite() { mesh_ = new Mesh(readOpenFoamCase(testing::hotRoomDual())); }
    static void TearDownTestSuite() {
        delete mesh_;
        mesh_ = nullptr;
    }
    static const Mesh& mesh() { return *mesh_; }
    static Mesh* mesh_;
};
Mesh* HotRoomDual::mesh_ = nullptr;

TEST_F(HotRoomDual, CountsAgreeWithCheckMesh) {
    EXPECT_EQ(mesh().cellCount, 10547u);
    EXPECT_EQ(mesh().faceCount(), 73577u);
    EXPECT_EQ(std::count_if(mesh().neighbour.begin(), mesh().neighbour.end(), [](int32_t n) { return n != kNoCell; }), 68915);
    EXPECT_EQ(mesh().points.size(), 63281u);
    ASSERT_EQ(mesh().patches.size(), 3u);
    EXPECT_EQ(mesh().patches[0].name, "fixedWalls");
    EXPECT_EQ(mesh().patches[0].type, "wall");
    EXPECT_EQ(mesh().patches[0].start, 68915u);
    EXPECT_EQ(mesh().patches[0].size, 2348u);
    uint32_t boundary = 0;
    for (const BoundaryPatch& p : mesh().patches) boundary += p.size;
    EXPECT_EQ(boundary, 73577u - 68915u);
    const Bounds b = meshBounds(mesh());
    EXPECT_EQ(b.lo, glm::dvec3(0.0));
    EXPECT_EQ(b.hi, glm::dvec3(10.0, 5.0, 10.0));
}

TEST_F(HotRoomDual, CataloguesEveryTimeAndField) {
    const FieldCatalog& fields = mesh().fields;
    ASSERT_EQ(fields.timeSteps.size(), 21u);
    EXPECT_EQ(fields.timeSteps.front(), "0");
    EXPECT_EQ(fields.timeSteps[2], "100");  // numeric order, not text order
    EXPECT_EQ(fields.timeSteps.back(), "1000");
    std::set<std::string> names;
    for (const FieldInfo& f : fields.fields) names.insert(f.name);
    EXPECT_EQ(names, (std::set<std::string>{"T", "U", "alphat", "epsilon", "k", "nut", "p", "p_rgh"}));
    ASSERT_NE(fields.find("U"), nullptr);
    EXPECT_EQ(fields.find("U")->components, 3);
    EXPECT_EQ(fields.find("T")->components, 1);
    EXPECT_EQ(fields.find("T")->location, FieldLocation::Cell);
}

TEST_F(HotRoomDual, TemperatureAt500IsInTheReadmeRange) {
    const FieldData t = mesh().fields.load(mesh(), "T", "500");
    ASSERT_EQ(t.values.size(), 10547u);
    const auto [lo, hi] = std::minmax_element(t.values.begin(), t.values.end());
    EXPECT_GE(*lo, 298.405f - 1e-3f);
    EXPECT_LE(*hi, 310.575f + 1e-3f);
    EXPECT_GT(*hi - *lo, 1.0f);  // the plume is there
    EXPECT_FLOAT_EQ(t.values[0], 300.369f);  // first entry of 500/T
}

TEST_F(HotRoomDual, VectorFieldOffersMagnitudeAndComponents) {
    const FieldData u = mesh().fields.load(mesh(), "U", "500");
    ASSERT_EQ(u.values.size(), 3u * 10547u);
    EXPECT_FLOAT_EQ(u.values[0], 0.0185566f);
    EXPECT_FLOAT_EQ(u.values[1], -0.0260455f);
    const FieldData mag = mesh().fields.load(mesh(), "U_mag", "500");
    const FieldData y = mesh().fields.load(mesh(), "U_y", "5e2");
    ASSERT_EQ(mag.values.size(), 10547u);
    EXPECT_EQ(y.time, "500");
    for (size_t c = 0; c < 10547; c += 997) {
        EXPECT_FLOAT_EQ(y.values[c], u.values[3 * c + 1]);
        EXPECT_NEAR(mag.values[c], std::hypot(u.values[3 * c], u.values[3 * c + 1], u.values[3 * c + 2]), 1e-6);
    }
    EXPECT_LE(*std::max_element(mag.values.begin(), mag.values.end()), 1.46319f + 1e-4f);
    const std::vector<FieldInfo> scalars = mesh().fields.scalarFields();
    EXPECT_EQ(scalars.size(), 7u + 4u);
}

TEST_F(HotRoomDual, UniformInternalFieldAtTimeZero) {
    const FieldData k = mesh().fields.load(mesh(), "k", "0");
    ASSERT_EQ(k.values.size(), 10547u);
    EXPECT_TRUE(std::all_of(k.values.begin(), k.values.end(), [&](float v) { return v == k.values[0]; }));
}

TEST_F(HotRoomDual, UnknownFieldOrTimeNamesIt) {
    EXPECT_NE(errorOf([&] { mesh().fields.load(mesh(), "Q", "500"); }).find("no field named 'Q'"), std::string::npos);
    const std::string noStep = errorOf([&] { mesh().fields.load(mesh(), "T", "501"); });
    EXPECT_NE(noStep.find("no time step '501'"), std::string::npos);
    // 21 steps: the first and last five named.
    EXPECT_NE(noStep.find("(it has: 0 50 100 150 200 ... (21 in all) 800 850 900 950 1000)"), std::string::npos) << noStep;
}

// The case in OpenFOAM's binary format (and gzipped ASCII) reads back to the same mesh and fields.
class RoundTrip : public HotRoomDual, public ::testing::WithParamInterface<std::pair<FoamFormat, bool>> {};

TEST_P(RoundTrip, ReadsBackTheSameMeshAndFields) {
    const auto [format, gzip] = GetParam();
    const fs::path dir = testing::scratchFolder(std::string("roundtrip_") + (format == FoamFormat::Binary ? "binary" : "ascii") + (gzip ? "_gz" : ""));
    const FoamWriteOptions options{format, gzip};
    writeOpenFoamMesh(mesh(), dir, options);
    writeOpenFoamField(mesh(), dir, mesh().fields.load(mesh(), "T", "500"), options);
    writeOpenFoamField(mesh(), dir, mesh().fields.load(mesh(), "U", "500"), options);
    EXPECT_EQ(fs::exists(dir / "constant/polyMesh/faces.gz"), gzip);
    if (format == FoamFormat::Binary && !gzip) {
        const std::string faces = testing::readText(dir / "constant/polyMesh/faces");
        EXPECT_NE(faces.find("faceCompactList"), std::string::npos);
        EXPECT_NE(faces.find("format      binary"), std::string::npos);
    }
    const Mesh back = readOpenFoamCase(dir);
    testing::expectSameMesh(mesh(), back, format == FoamFormat::Binary ? 0.0 : 1e-12);
    ASSERT_EQ(back.patches.size(), 3u);
    EXPECT_EQ(back.patches[2].name, mesh().patches[2].name);
    EXPECT_EQ(back.fields.timeSteps, std::vector<std::string>{"500"});
    EXPECT_EQ(back.fields.load(back, "T", "500").values, mesh().fields.load(mesh(), "T", "500").values);
    EXPECT_EQ(back.fields.load(back, "U", "500").values, mesh().fields.load(mesh(), "U", "500").values);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(std::pair{FoamFormat::Binary, false}, std::pair{FoamFormat::Binary, true},
                                           std::pair{FoamFormat::Ascii, true}));

TEST(OpenFoamReader, GeneratedMeshRoundTripsInOpenFoamOrder) {
    const Mesh poly = generateMesh("gen:poly?cells=300&seed=4");
    const fs::path dir = testing::scratchFolder("roundtrip_poly");
    writeOpenFoamMesh(poly, dir, {FoamFormat::Binary, false});
    const Mesh back = readOpenFoamCase(dir);
    testing::expectSameMesh(toOpenFoamOrder(poly), back);
    EXPECT_EQ(back.patches.size(), 6u);
}

TEST(OpenFoamReader, FieldsAreReadOnlyWhenAsked) {
    const fs::path dir = testing::scratchFolder("lazy");
    const Mesh box = generateMesh("gen:hexbox?nx=3&ny=3&nz=3");
    writeOpenFoamMesh(box, dir, {});
    writeOpenFoamField(box, dir, box.fields.load(box, "pressure", "0"), {});
    writeOpenFoamField(box, dir, box.fields.load(box, "pressure", "1"), {});
    const Mesh back = readOpenFoamCase(dir);
    // Corrupting a time step after the case was opened only shows when that step is loaded.
    testing::writeText(dir / "1" / "pressure",
                       "FoamFile { format ascii; class volScalarField; object pressure; }\ninternalField nonuniform List<scalar> 27 (1 2 3);\n");
    EXPECT_EQ(back.fields.load(back, "pressure", "0").values.size(), 27u);
    const std::string error = errorOf([&] { back.fields.load(back, "pressure", "1"); });
    EXPECT_NE(error.find((dir / "1" / "pressure").string()), std::string::npos) << error;
}

// Bad files: each error names the file and what is wrong.
class BadCase : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::scratchFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
        const Mesh box = generateMesh("gen:hexbox?nx=2&ny=2&nz=2");
        writeOpenFoamMesh(box, dir_, {});
        binary_ = testing::scratchFolder(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_binary");
        writeOpenFoamMesh(box, binary_, {FoamFormat::Binary, false});
    }
    fs::path file(const char* name) const { return dir_ / "constant" / "polyMesh" / name; }
    std::string error() const { return errorOf([&] { readOpenFoamCase(dir_); }); }
    fs::path dir_, binary_;
};

TEST_F(BadCase, TruncatedAsciiPoints) {
    const std::string text = testing::readText(file("points"));
    testing::writeText(file("points"), text.substr(0, text.size() / 2));
    const std::string e = error();
    EXPECT_NE(e.find(file("points").string()), std::string::npos) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(BadCase, TruncatedBinaryFaces) {
    const fs::path faces = binary_ / "constant/polyMesh/faces";
    const std::string text = testing::readText(faces);
    testing::writeText(faces, text.substr(0, text.size() - 40));
    const std::string e = errorOf([&] { readOpenFoamCase(binary_); });
    EXPECT_NE(e.find(faces.string()), std::string::npos) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(BadCase, TruncatedGzip) {
    const fs::path gzDir = testing::scratchFolder("truncated_gz");
    writeOpenFoamMesh(generateMesh("gen:hexbox?nx=8&ny=8&nz=8"), gzDir, {FoamFormat::Ascii, true});
    const fs::path owner = gzDir / "constant/polyMesh/owner.gz";
    const std::string bytes = testing::readText(owner);
    testing::writeText(owner, bytes.substr(0, bytes.size() / 2));
    const std::string e = errorOf([&] { readOpenFoamCase(gzDir); });
    EXPECT_NE(e.find(owner.string()), std::string::npos) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(BadCase, GarbageInsteadOfAFoamFile) {
    testing::writeText(file("faces"), "this is not an OpenFOAM file\n");
    const std::string e = error();
    EXPECT_NE(e.find(file("faces").string()), std::string::npos) << e;
    EXPECT_NE(e.find("FoamFile header"), std::string::npos) << e;
}

TEST_F(BadCase, GarbageNumberNamesTheLine) {
    std::string text = testing::readText(file("points"));
    const size_t list = text.find("\n(\n");
    const size_t secondPoint = text.find('\n', list + 3) + 1;
    text.replace(secondPoint, 1, "(x");
    testing::writeText(file("points"), text);
    const std::string e = error();
    const size_t line = 1 + size_t(std::count(text.begin(), text.begin() + secondPoint, '\n'));
    EXPECT_NE(e.find(file("points").string() + ":" + std::to_string(line) + ": expected a number"), std::string::npos) << e;
}

TEST_F(BadCase, OwnerCountDisagreesWithFaces) {
    std::string text = testing::readText(file("owner"));
    const size_t count = text.find("\n36\n");
    ASSERT_NE(count, std::string::npos);
    text.replace(count, 4, "\n35\n");
    testing::writeText(file("owner"), text);
    const std::string e = error();
    EXPECT_NE(e.find(file("owner").string()), std::string::npos) << e;
}

TEST_F(BadCase, FaceVertexOutOfRangeIsCaughtByValidation) {
    std::string text = testing::readText(file("faces"));
    const size_t first = text.find("4(");
    text.replace(first, 3, "4(999");
    testing::writeText(file("faces"), text);
    const std::string e = error();
    EXPECT_NE(e.find("face 0 uses vertex 999"), std::string::npos) << e;
    EXPECT_NE(e.find("polyMesh"), std::string::npos) << e;
}

TEST_F(BadCase, WrongClass) {
    std::string text = testing::readText(file("neighbour"));
    text.replace(text.find("labelList"), 9, "scalarList");
    testing::writeText(file("neighbour"), text);
    const std::string e = error();
    EXPECT_NE(e.find("class 'scalarList' where labelList"), std::string::npos) << e;
}

TEST_F(BadCase, MissingFile) {
    fs::remove(file("owner"));
    const std::string e = error();
    EXPECT_NE(e.find(file("owner").string() + ": does not exist"), std::string::npos) << e;
}

TEST_F(BadCase, NotACase) {
    const std::string e = errorOf([&] { readOpenFoamCase(dir_ / "constant"); });
    EXPECT_NE(e.find("no constant/polyMesh"), std::string::npos) << e;
    EXPECT_FALSE(isOpenFoamCase(dir_ / "constant"));
    EXPECT_TRUE(isOpenFoamCase(dir_));
    testing::writeText(dir_ / "case.foam", "");  // ParaView's marker file names its case
    EXPECT_TRUE(isOpenFoamCase(dir_ / "case.foam"));
    EXPECT_EQ(readOpenFoamCase(dir_ / "case.foam").cellCount, 8u);
}

TEST_F(BadCase, NanInAFieldIsReported) {
    const Mesh box = readOpenFoamCase(dir_);
    testing::writeText(dir_ / "7" / "q",
                       "FoamFile { format ascii; class volScalarField; object q; }\ninternalField nonuniform List<scalar> 8 (1 2 3 nan 5 6 7 8);\n");
    const Mesh withField = readOpenFoamCase(dir_);
    const std::string e = errorOf([&] { withField.fields.load(withField, "q", "7"); });
    EXPECT_NE(e.find("field 'q' at time 7 has the non-finite value"), std::string::npos) << e;
    EXPECT_NE(e.find("at cell 3"), std::string::npos) << e;
}

TEST_F(BadCase, FieldOfTheWrongLength) {
    testing::writeText(dir_ / "7" / "q",
                       "FoamFile { format ascii; class volScalarField; object q; }\ninternalField nonuniform List<scalar> 3 (1 2 3);\n");
    const Mesh withField = readOpenFoamCase(dir_);
    const std::string e = errorOf([&] { withField.fields.load(withField, "q", "7"); });
    EXPECT_NE(e.find("has 3 values but the mesh needs 8"), std::string::npos) << e;
}

}  // namespace
}  // namespace facetray::mesh
