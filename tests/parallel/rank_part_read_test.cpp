// Reading a rank's part of an OpenFOAM case (parallel/rank_part.h readRankPart,
// mesh/openfoam/openfoam_part_reader.h) gives exactly the part cut from the whole mesh
// (cutRankPart): the same rank tree, cells, faces, points, field values and bricks, for
// K = 1, 2, 4 and every rank, on hotRoomDual and on cases the project's writer makes from
// generated meshes (ASCII, binary and gzipped binary), with and without the cells round the part's points
// that cell-to-point interpolation needs. A truncated faces file gives the whole-case
// reader's error, and a part never holds the whole mesh's faces.
#include <algorithm>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "job/mesh_scene.h"
#include "mesh/bricks/rank_partition.h"
#include "mesh/generators/generate.h"
#include "mesh/mesh_error.h"
#include "mesh/openfoam/openfoam_part_reader.h"
#include "mesh/openfoam/openfoam_reader.h"
#include "mesh/openfoam/openfoam_writer.h"
#include "parallel/rank_part.h"

namespace facetray::parallel {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kCellsPerBrick = 400;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(FACETRAY_TEST_OUTPUT_DIR) / "parallel" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A generated mesh written as an OpenFOAM case with its cell scalar and vector at time 2.
fs::path writeCase(const std::string& spec, mesh::FoamFormat format, const std::string& name, bool gzip = false) {
    const fs::path dir = scratch(name);
    const mesh::Mesh mesh = mesh::generateMesh(spec);
    mesh::writeOpenFoamMesh(mesh, dir, {format, gzip});
    for (const char* field : {"pressure", "velocity"}) mesh::writeOpenFoamField(mesh, dir, mesh.fields.load(mesh, field, "2"), {format, gzip});
    return dir;
}

scene::Scene sceneOf(const fs::path& dir, const std::string& field, const std::string& time, scene::Sampling sampling) {
    scene::Scene scene;
    scene.data.path = dir.string();
    scene.data.field = field;
    scene.data.time = time;
    scene.render.sampling = sampling;
    return scene;
}

void expectSameField(const std::optional<mesh::FieldData>& cut, const std::optional<mesh::FieldData>& read, const std::string& where) {
    ASSERT_EQ(cut.has_value(), read.has_value()) << where;
    if (!cut) return;
    EXPECT_EQ(cut->info.name, read->info.name) << where;
    EXPECT_EQ(cut->time, read->time) << where;
    EXPECT_EQ(cut->values, read->values) << where;
}

void expectSamePart(const RankPart& cut, const RankPart& read, const std::string& where) {
    ASSERT_EQ(cut.rankTree.nodes.size(), read.rankTree.nodes.size()) << where;
    for (size_t n = 0; n < cut.rankTree.nodes.size(); ++n) {
        const auto &a = cut.rankTree.nodes[n], &b = read.rankTree.nodes[n];
        EXPECT_TRUE(a.box.lo == b.box.lo && a.box.hi == b.box.hi && a.axis == b.axis && a.split == b.split &&
                    a.children[0] == b.children[0] && a.children[1] == b.children[1] && a.leaf == b.leaf)
            << where << ": rank tree node " << n;
    }
    EXPECT_EQ(cut.rankTree.leafNodes, read.rankTree.leafNodes) << where;
    EXPECT_EQ(cut.ownedCells, read.ownedCells) << where;
    EXPECT_EQ(cut.partCells, read.partCells) << where;
    EXPECT_EQ(cut.defaultStep, read.defaultStep) << where;
    EXPECT_EQ(cut.mesh.cellCount, read.mesh.cellCount) << where;
    EXPECT_EQ(cut.mesh.points, read.mesh.points) << where;
    EXPECT_EQ(cut.mesh.faceOffsets, read.mesh.faceOffsets) << where;
    EXPECT_EQ(cut.mesh.faceVertices, read.mesh.faceVertices) << where;
    EXPECT_EQ(cut.mesh.owner, read.mesh.owner) << where;
    EXPECT_EQ(cut.mesh.neighbour, read.mesh.neighbour) << where;
    EXPECT_EQ(cut.mesh.sourceName, read.mesh.sourceName) << where;
    expectSameField(cut.field.cell, read.field.cell, where + ", cell values");
    expectSameField(cut.field.point, read.field.point, where + ", point values");
    ASSERT_EQ(cut.bricked.bricks.size(), read.bricked.bricks.size()) << where;
    for (size_t b = 0; b < cut.bricked.bricks.size(); ++b) {
        EXPECT_EQ(cut.bricked.bricks[b].globalCells, read.bricked.bricks[b].globalCells) << where << ", brick " << b;
        EXPECT_EQ(cut.bricked.bricks[b].boundaryFaces, read.bricked.bricks[b].boundaryFaces) << where << ", brick " << b;
    }
}

// For K = 1, 2, 4 and every rank: the part read equals the part cut from the whole mesh, and
// the ranks' field ranges combine to the whole field's.
void expectPartsReadAsCut(const fs::path& dir, const std::string& field, const std::string& time) {
    for (scene::Sampling sampling : {scene::Sampling::Linear, scene::Sampling::Constant}) {
        scene::Scene wholeScene = sceneOf(dir, field, time, sampling);
        job::MeshScene whole{mesh::readOpenFoamCase(dir), {}};
        whole.field = job::loadSceneField(whole.mesh, wholeScene);
        const std::vector<float>& values = whole.field.cell->values;
        const float lowest = *std::min_element(values.begin(), values.end()), highest = *std::max_element(values.begin(), values.end());
        for (uint32_t ranks : {1u, 2u, 4u}) {
            glm::vec2 range(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest());
            for (uint32_t rank = 0; rank < ranks; ++rank) {
                const std::string where = dir.filename().string() + " " + field + (sampling == scene::Sampling::Linear ? " linear" : " constant") +
                                          ", rank " + std::to_string(rank) + " of " + std::to_string(ranks);
                const RankPart cut = cutRankPart(whole, rank, ranks, kCellsPerBrick);
                scene::Scene scene = sceneOf(dir, field, time, sampling);
                ASSERT_EQ(wholeMeshReason(scene), "") << where;
                const ReadRankPart read = readRankPart(scene, rank, ranks, kCellsPerBrick);
                expectSamePart(cut, read.part, where);
                EXPECT_TRUE(read.wholeBounds.lo == mesh::meshBounds(whole.mesh).lo && read.wholeBounds.hi == mesh::meshBounds(whole.mesh).hi) << where;
                range = glm::vec2(std::min(range.x, read.fieldRange.x), std::max(range.y, read.fieldRange.y));
            }
            EXPECT_EQ(range.x, lowest) << dir << " " << ranks << " ranks";
            EXPECT_EQ(range.y, highest) << dir << " " << ranks << " ranks";
        }
    }
}

TEST(RankPartRead, HotRoomDualPartsAreTheCutParts) {
    expectPartsReadAsCut(fs::path(FACETRAY_SHARED_DATA_DIR) / "hotRoomDual", "T", "500");
}

TEST(RankPartRead, WrittenPolyhedralCasesPartsAreTheCutParts) {
    expectPartsReadAsCut(writeCase("gen:poly?cells=1500&seed=5", mesh::FoamFormat::Ascii, "poly_ascii"), "pressure", "2");
    expectPartsReadAsCut(writeCase("gen:poly?cells=1500&seed=6", mesh::FoamFormat::Binary, "poly_binary"), "velocity", "2");
}

TEST(RankPartRead, WrittenMixedCellCasesPartsAreTheCutParts) {
    expectPartsReadAsCut(writeCase("gen:mixed", mesh::FoamFormat::Ascii, "mixed_ascii"), "velocity", "2");
    expectPartsReadAsCut(writeCase("gen:mixed", mesh::FoamFormat::Binary, "mixed_binary"), "pressure", "2");
    expectPartsReadAsCut(writeCase("gen:mixed", mesh::FoamFormat::Binary, "mixed_binary_gz", true), "velocity", "2");
}

TEST(RankPartRead, ATruncatedFacesFileGivesTheReadersError) {
    for (mesh::FoamFormat format : {mesh::FoamFormat::Ascii, mesh::FoamFormat::Binary}) {
        const fs::path dir = writeCase("gen:poly?cells=800&seed=7", format, "truncated");
        const fs::path faces = dir / "constant" / "polyMesh" / "faces";
        fs::resize_file(faces, fs::file_size(faces) / 2);
        std::string wholeError, partError;
        try {
            mesh::readOpenFoamCase(dir);
        } catch (const mesh::MeshError& e) {
            wholeError = e.what();
        }
        scene::Scene scene = sceneOf(dir, "pressure", "2", scene::Sampling::Linear);
        try {
            readRankPart(scene, 1, 2, kCellsPerBrick);
        } catch (const mesh::MeshError& e) {
            partError = e.what();
        }
        EXPECT_NE(partError.find(faces.string()), std::string::npos) << partError;
        EXPECT_NE(partError.find("truncated"), std::string::npos) << partError;
        EXPECT_EQ(partError, wholeError);
    }
}

// The arrays a rank holds: the pass of the cell boxes holds the points and a box per cell
// but no face, and on each of 4 ranks the part (its faces, points and the cells round its
// points) less than the whole mesh's faces alone.
TEST(RankPartRead, APartNeverHoldsTheWholeMeshsFaces) {
    const fs::path dir = writeCase("gen:poly?cells=12000&seed=8", mesh::FoamFormat::Binary, "memory");
    const mesh::Mesh whole = mesh::readOpenFoamCase(dir);
    const uint64_t faceBytes = sizeof(uint32_t) * (whole.faceOffsets.size() + whole.faceVertices.size()) +
                               sizeof(int32_t) * (whole.owner.size() + whole.neighbour.size());
    const uint64_t boxBytes = sizeof(glm::dvec3) * whole.points.size() + sizeof(mesh::Bounds) * whole.cellCount;
    const mesh::FoamCellBoxes boxes = [&] {
        mesh::PartReadMemory memory;
        mesh::FoamCellBoxes read = mesh::readOpenFoamCellBoxes(dir, &memory);
        EXPECT_EQ(memory.cellBoxBytes, boxBytes);
        EXPECT_LT(memory.cellBoxBytes, boxBytes + faceBytes / 10);
        return read;
    }();
    const mesh::bricks::RankPartition partition =
        mesh::bricks::partitionForRanks(boxes.cells, mesh::bricks::kdRootBox(boxes.points), 4);
    for (uint32_t rank = 0; rank < 4; ++rank) {
        std::vector<uint8_t> chosen(boxes.cells.size(), 0);
        for (uint32_t c : mesh::bricks::cellsReaching(boxes.cells, partition.tree.leafBox(rank))) chosen[c] = 1;
        mesh::PartReadMemory memory;
        const mesh::FoamCells cells = mesh::readOpenFoamCells(dir, chosen, true, &memory);
        EXPECT_LT(cells.mesh.faceCount(), whole.faceCount() / 2) << "rank " << rank;
        // Its points included, the part stays below the whole mesh's faces alone.
        EXPECT_LT(memory.partBytes, faceBytes) << "rank " << rank << ": " << memory.partBytes << " bytes against "
                                               << faceBytes << " of the whole mesh's faces";
    }
}

}  // namespace
}  // namespace facetray::parallel
