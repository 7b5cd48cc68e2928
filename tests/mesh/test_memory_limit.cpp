// Resource limits on hostile input: a count in a header is checked against the file and
// the memory limit (FACETRAY_MEMORY_LIMIT, else 80% of physical memory) before anything is
// allocated, and a refusal states what was needed and the limit.
#include <cstdlib>
#include <optional>

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include "mesh/generators/generate.h"
#include "mesh/memory_limit.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/openfoam/openfoam_writer.h"
#include "mesh/vtk/vtk_readers.h"
#include "mesh_test_support.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;

// Sets FACETRAY_MEMORY_LIMIT for one test (or unsets it) and restores it afterwards.
class ScopedMemoryLimit {
public:
    explicit ScopedMemoryLimit(const char* value) {
        if (const char* old = std::getenv("FACETRAY_MEMORY_LIMIT")) previous_ = old;
        value ? ::setenv("FACETRAY_MEMORY_LIMIT", value, 1) : ::unsetenv("FACETRAY_MEMORY_LIMIT");
    }
    ~ScopedMemoryLimit() {
        previous_ ? ::setenv("FACETRAY_MEMORY_LIMIT", previous_->c_str(), 1) : ::unsetenv("FACETRAY_MEMORY_LIMIT");
    }

private:
    std::optional<std::string> previous_;
};

std::string foamHeader(const std::string& className, const std::string& object, const std::string& note = "") {
    return "FoamFile\n{\n    format ascii;\n    class " + className + ";\n" + (note.empty() ? "" : "    note \"" + note + "\";\n") +
           "    object " + object + ";\n}\n";
}

void expectMemoryRefusal(const std::string& error, const std::string& file) {
    EXPECT_EQ(error.rfind(file, 0), 0u) << error;
    EXPECT_NE(error.find("of memory, more than the limit of"), std::string::npos) << error;
}

TEST(MemoryLimit, ComesFromTheEnvironmentOrPhysicalMemory) {
    {
        ScopedMemoryLimit limit("512M");
        EXPECT_EQ(memoryLimitBytes(), 512ull << 20);
        EXPECT_NE(memoryLimitExcess(1ull << 30, "this").find("this needs 1.0 GiB of memory, more than the limit of 0.5 GiB (set by FACETRAY_MEMORY_LIMIT)"),
                  std::string::npos);
        EXPECT_EQ(memoryLimitExcess(1ull << 20, "this"), "");
    }
    {
        ScopedMemoryLimit limit("1.5g");
        EXPECT_EQ(memoryLimitBytes(), 3ull << 29);
    }
    {
        ScopedMemoryLimit limit("4096");
        EXPECT_EQ(memoryLimitBytes(), 4096u);
    }
    const uint64_t physical = uint64_t(::sysconf(_SC_PHYS_PAGES)) * uint64_t(::sysconf(_SC_PAGE_SIZE));
    for (const char* value : {static_cast<const char*>(nullptr), "lots", "-3G", "12Q"}) {
        ScopedMemoryLimit limit(value);
        EXPECT_EQ(memoryLimitBytes(), physical / 5 * 4) << (value ? value : "unset");
    }
    EXPECT_EQ(saturatingProduct(1ull << 40, 1ull << 40), UINT64_MAX);
    EXPECT_EQ(saturatingProduct(3, 7), 21u);
}

class HostileOpenFoam : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = testing::scratchFolder("memory_limit_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        writeOpenFoamMesh(generateMesh("gen:hexbox?nx=2&ny=2&nz=2"), dir_, {});
    }
    fs::path file(const std::string& name) const { return dir_ / "constant" / "polyMesh" / name; }
    fs::path dir_;
};

TEST_F(HostileOpenFoam, AUniformListLongerThanMemoryIsRefusedBeforeItIsAllocated) {
    testing::writeText(file("owner"), foamHeader("labelList", "owner") + "1000000000000{0}\n");
    expectMemoryRefusal(testing::errorOf([&] { readOpenFoamCase(dir_); }), file("owner").string());
}

TEST_F(HostileOpenFoam, AMeshBiggerThanTheLimitIsRefusedFromItsOwnerNote) {
    const std::string owner = testing::readText(file("owner"));
    const size_t note = owner.find("note");
    ASSERT_NE(note, std::string::npos);
    testing::writeText(file("owner"), owner.substr(0, note) + "note \"nPoints:900000000 nCells:800000000 nFaces:1 nInternalFaces:0\";\n" +
                                          owner.substr(owner.find('\n', note) + 1));
    ScopedMemoryLimit limit("1G");
    const std::string e = testing::errorOf([&] { readOpenFoamCase(dir_); });
    expectMemoryRefusal(e, file("owner").string());
    EXPECT_NE(e.find("a mesh of 900000000 points and 800000000 cells"), std::string::npos) << e;
}

TEST_F(HostileOpenFoam, AGzipBombIsStreamedThroughAWindowBelowTheLimit) {
    // 64 MiB of spaces compress to about 64 KiB; the reader holds a window of the inflated
    // file, never the file, so a 16 MiB limit reads through to the real problem at its end.
    fs::remove(file("points"));
    gzFile out = gzopen((file("points").string() + ".gz").c_str(), "wb9");
    const std::string head = foamHeader("vectorField", "points") + "1\n(\n";
    gzwrite(out, head.data(), unsigned(head.size()));
    const std::string spaces(1 << 20, ' ');
    for (int i = 0; i < 64; ++i) gzwrite(out, spaces.data(), unsigned(spaces.size()));
    gzclose(out);
    ScopedMemoryLimit limit("16M");
    const std::string e = testing::errorOf([&] { readOpenFoamCase(dir_); });
    EXPECT_EQ(e.rfind(file("points").string() + ".gz:", 0), 0u) << e;
    EXPECT_NE(e.find("ends unexpectedly (is it truncated?)"), std::string::npos) << e;
    EXPECT_EQ(e.find("of memory"), std::string::npos) << e;
}

class HostileVtk : public ::testing::Test {
protected:
    fs::path write(const std::string& name, const std::string& text) {
        const fs::path path = testing::scratchFolder("memory_limit_vtk") / name;
        testing::writeText(path, text);
        return path;
    }
};

TEST_F(HostileVtk, AVtuPieceClaimingHugeCountsIsRefused) {
    const fs::path path = write("huge.vtu", R"(<VTKFile type="UnstructuredGrid"><UnstructuredGrid>
<Piece NumberOfPoints="100000000000000" NumberOfCells="1"><Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0</DataArray></Points>
</Piece></UnstructuredGrid></VTKFile>)");
    const std::string e = testing::errorOf([&] { readVtu(path); });
    expectMemoryRefusal(e, path.string());
    EXPECT_NE(e.find("a mesh of 100000000000000 points and 1 cells"), std::string::npos) << e;
}

TEST_F(HostileVtk, ACompressionHeaderWhoseSizesWrapRoundIsRefused) {
    // Two blocks of 2^63 bytes: (blocks - 1) * blockSize + blockSize wraps to 0 in 64 bits.
    const std::string header = std::string("\x02\0\0\0\0\0\0\0" "\0\0\0\0\0\0\0\x80" "\0\0\0\0\0\0\0\0"
                                           "\x08\0\0\0\0\0\0\0" "\x08\0\0\0\0\0\0\0", 40) + std::string(16, 'x');
    const fs::path path = write("wrap.vtu", R"(<VTKFile type="UnstructuredGrid" header_type="UInt64" compressor="vtkZLibDataCompressor"><UnstructuredGrid>
<Piece NumberOfPoints="1" NumberOfCells="1"><Points><DataArray type="Float32" NumberOfComponents="3" format="appended" offset="0"/></Points>
</Piece></UnstructuredGrid><AppendedData encoding="raw">_)" + header + "</AppendedData></VTKFile>");
    const std::string e = testing::errorOf([&] { readVtu(path); });
    EXPECT_EQ(e.rfind(path.string(), 0), 0u) << e;
    EXPECT_NE(e.find("does not fit the data"), std::string::npos) << e;
}

TEST_F(HostileVtk, ALegacyCountWhoseProductWrapsRoundIsRefused) {
    // 6148914691236517206 * 3 wraps to 2 in 64 bits.
    const fs::path path = write("wrap.vtk", "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                            "POINTS 6148914691236517206 float\n0 0\n");
    const std::string e = testing::errorOf([&] { readLegacyVtk(path); });
    EXPECT_EQ(e.rfind(path.string(), 0), 0u) << e;
    EXPECT_NE(e.find("POINTS"), std::string::npos) << e;
}

}  // namespace
}  // namespace facetray::mesh
