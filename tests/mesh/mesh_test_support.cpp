#include "mesh_test_support.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "mesh/mesh_error.h"

namespace facetray::mesh::testing {

namespace fs = std::filesystem;

fs::path hotRoomDual() { return fs::path(FACETRAY_SHARED_DATA_DIR) / "hotRoomDual"; }

fs::path scratchFolder(const std::string& name) {
    const fs::path dir = fs::path(FACETRAY_TEST_OUTPUT_DIR) / "mesh" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeText(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void copyPolyMesh(const fs::path& from, const fs::path& to) {
    fs::create_directories(to / "constant" / "polyMesh");
    for (const char* name : {"points", "faces", "owner", "neighbour", "boundary"})
        fs::copy_file(from / "constant" / "polyMesh" / name, to / "constant" / "polyMesh" / name, fs::copy_options::overwrite_existing);
}

std::string errorOf(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const MeshError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than MeshError: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "did not throw";
    return {};
}

void expectSameMesh(const Mesh& a, const Mesh& b, double tolerance) {
    ASSERT_EQ(a.cellCount, b.cellCount);
    ASSERT_EQ(a.points.size(), b.points.size());
    EXPECT_EQ(a.faceOffsets, b.faceOffsets);
    EXPECT_EQ(a.faceVertices, b.faceVertices);
    EXPECT_EQ(a.owner, b.owner);
    EXPECT_EQ(a.neighbour, b.neighbour);
    double worst = 0.0;
    for (size_t p = 0; p < a.points.size(); ++p) worst = std::max(worst, glm::length(a.points[p] - b.points[p]));
    EXPECT_LE(worst, tolerance);
}

}  // namespace facetray::mesh::testing
