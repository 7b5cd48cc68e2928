// The less common encodings OpenFOAM files use: faceCompactList in ASCII, uniform lists
// "N{v}", 64-bit labels and 32-bit scalars in binary, comments, and fields in .gz files.
#include <cstring>
#include <sstream>

#include <gtest/gtest.h>

#include "mesh/generators/generate.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/openfoam/openfoam_writer.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;

std::string header(const std::string& format, const std::string& className, const std::string& object, const std::string& arch = "") {
    std::ostringstream s;
    s << "/* a banner comment */\nFoamFile\n{\n    format " << format << ";\n    class " << className << ";\n";
    if (!arch.empty()) s << "    arch \"" << arch << "\";\n";
    s << "    object " << object << "; // trailing comment\n}\n";
    return s.str();
}

template <typename T>
std::string binaryList(const std::vector<T>& values) {
    std::string raw(values.size() * sizeof(T), '\0');
    std::memcpy(raw.data(), values.data(), raw.size());
    return std::to_string(values.size()) + "\n(" + raw + ")\n";
}

class Variants : public ::testing::Test {
protected:
    void SetUp() override {
        cube_ = generateMesh("gen:hexbox?nx=1&ny=1&nz=1&sx=2");
        dir_ = testing::scratchFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
        writeOpenFoamMesh(cube_, dir_, {});
    }
    fs::path file(const char* name) const { return dir_ / "constant" / "polyMesh" / name; }
    Mesh cube_;
    fs::path dir_;
};

TEST_F(Variants, AsciiFaceCompactListAndUniformList) {
    const Mesh ordered = toOpenFoamOrder(cube_);
    std::ostringstream faces;
    faces << header("ascii", "faceCompactList", "faces") << "7\n(";
    for (uint32_t o : ordered.faceOffsets) faces << ' ' << o;
    faces << ")\n24\n(";
    for (uint32_t v : ordered.faceVertices) faces << ' ' << v;
    faces << ")\n";
    testing::writeText(file("faces"), faces.str());
    testing::writeText(file("owner"), header("ascii", "labelList", "owner") + "6{0}\n");
    const Mesh back = readOpenFoamCase(dir_);
    testing::expectSameMesh(ordered, back, 1e-15);
}

TEST_F(Variants, SixtyFourBitLabelsAndThirtyTwoBitScalars) {
    const Mesh ordered = toOpenFoamOrder(cube_);
    std::vector<float> xyz;
    for (const glm::dvec3& p : ordered.points) xyz.insert(xyz.end(), {float(p.x), float(p.y), float(p.z)});
    std::string points = header("binary", "vectorField", "points", "LSB;label=64;scalar=32") + "8\n(";
    points += std::string(reinterpret_cast<const char*>(xyz.data()), xyz.size() * 4) + ")\n";
    testing::writeText(file("points"), points);
    const std::vector<int64_t> offsets(ordered.faceOffsets.begin(), ordered.faceOffsets.end());
    const std::vector<int64_t> vertices(ordered.faceVertices.begin(), ordered.faceVertices.end());
    testing::writeText(file("faces"), header("binary", "faceCompactList", "faces", "LSB;label=64;scalar=32") + binaryList(offsets) +
                                          binaryList(vertices));
    testing::writeText(file("owner"), header("binary", "labelList", "owner", "LSB;label=64;scalar=32") + binaryList(std::vector<int64_t>(6, 0)));
    const Mesh back = readOpenFoamCase(dir_);
    testing::expectSameMesh(ordered, back, 0.0);  // the cube's coordinates are exact in float
}

TEST_F(Variants, BinaryFaceListOfBinaryLists) {
    const Mesh ordered = toOpenFoamOrder(cube_);
    std::string faces = header("binary", "faceList", "faces", "LSB;label=32;scalar=64") + "6\n(";
    for (uint32_t f = 0; f < ordered.faceCount(); ++f)
        faces += binaryList(std::vector<int32_t>(ordered.faceBegin(f), ordered.faceBegin(f) + ordered.faceSize(f)));
    faces += ")\n";
    testing::writeText(file("faces"), faces);
    testing::expectSameMesh(ordered, readOpenFoamCase(dir_), 1e-15);
}

TEST_F(Variants, UniformListsMayBeLongerThanTheirFile) {
    const Mesh box = generateMesh("gen:hexbox?nx=20&ny=20&nz=20");
    writeOpenFoamMesh(box, dir_, {FoamFormat::Binary, false});
    const std::string field = header("ascii", "volScalarField", "big") + "internalField nonuniform List<scalar> 8000{4.5};\n";
    ASSERT_LT(field.size(), 8000u);
    testing::writeText(dir_ / "0" / "big", field);
    const Mesh back = readOpenFoamCase(dir_);
    EXPECT_EQ(back.fields.load(back, "big", "0").values, std::vector<float>(8000, 4.5f));
    // A corrupt count is an error, not a huge allocation.
    testing::writeText(file("owner"), header("ascii", "labelList", "owner") + "6000000000000\n(0 0 0)\n");
    const std::string e = testing::errorOf([&] { readOpenFoamCase(dir_); });
    EXPECT_NE(e.find("claims 6000000000000 entries"), std::string::npos) << e;
}

TEST_F(Variants, BigEndianIsRejected) {
    testing::writeText(file("owner"), header("binary", "labelList", "owner", "MSB;label=32;scalar=64") + "0()\n");
    const std::string e = testing::errorOf([&] { readOpenFoamCase(dir_); });
    EXPECT_NE(e.find("is big-endian"), std::string::npos) << e;
}

TEST_F(Variants, GzippedFieldsAndUniformVectors) {
    writeOpenFoamField(cube_, dir_, cube_.fields.load(cube_, "pressure", "2"), {FoamFormat::Binary, true});
    testing::writeText(dir_ / "2" / "U",
                       header("ascii", "volVectorField", "U") + "dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (1 2 3);\n"
                                                                 "boundaryField { walls { type zeroGradient; } }\n");
    testing::writeText(dir_ / "2" / "notes", "not an OpenFOAM object at all\n");
    const Mesh back = readOpenFoamCase(dir_);
    EXPECT_EQ(back.fields.fields.size(), 2u);  // "notes" is skipped
    EXPECT_EQ(back.fields.load(back, "pressure", "2").values, cube_.fields.load(cube_, "pressure", "2").values);
    EXPECT_EQ(back.fields.load(back, "U", "2").values, (std::vector<float>{1, 2, 3}));
    EXPECT_EQ(back.fields.load(back, "U_mag", "2").values, std::vector<float>{std::sqrt(14.0f)});
}

}  // namespace
}  // namespace facetray::mesh
