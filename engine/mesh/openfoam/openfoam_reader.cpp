#include "mesh/openfoam/openfoam_reader.h"

#include <algorithm>

#include "mesh/mesh_error.h"
#include "mesh/openfoam/face_stream.h"
#include "mesh/openfoam/openfoam_case.h"
#include "mesh/validate.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;
using openfoam::FoamInput;
using openfoam::caseFolder;
using openfoam::noteValue;
using openfoam::requireClass;

std::vector<BoundaryPatch> readBoundary(const fs::path& file, uint32_t internalFaces, uint32_t faces) {
    FoamInput in = FoamInput::open(file);
    requireClass(in, {"polyBoundaryMesh"});
    std::vector<BoundaryPatch> patches;
    const int64_t count = in.readLabel();
    in.expect('(', "to open the patch list");
    for (int64_t i = 0; i < count; ++i) {
        BoundaryPatch patch;
        patch.name = in.readWord();
        in.expect('{', "after patch name '" + patch.name + "'");
        bool haveStart = false, haveSize = false;
        while (in.peek() != '}') {
            const std::string key = in.readWord();
            if (key == "type") patch.type = in.readWord();
            if (key == "startFace" || key == "nFaces") {
                const int64_t value = in.readLabel();
                if (value < 0) in.fail("patch '" + patch.name + "' has a negative " + key + ".");
                (key == "startFace" ? patch.start : patch.size) = uint32_t(value);
                (key == "startFace" ? haveStart : haveSize) = true;
            }
            in.skipValue();
        }
        in.expect('}', "to close patch '" + patch.name + "'");
        if (!haveStart || !haveSize) in.fail("patch '" + patch.name + "' lacks startFace or nFaces.");
        if (patch.size && (patch.start < internalFaces || uint64_t(patch.start) + patch.size > faces))
            in.fail("patch '" + patch.name + "' covers faces " + std::to_string(patch.start) + ".." +
                    std::to_string(uint64_t(patch.start) + patch.size - 1) + " but the boundary faces are " +
                    std::to_string(internalFaces) + ".." + std::to_string(faces - 1) + ".");
        patches.push_back(std::move(patch));
    }
    in.expect(')', "to close the patch list");
    return patches;
}

}  // namespace

bool isOpenFoamCase(const fs::path& path) {
    return openfoam::findFoamFile(caseFolder(path) / "constant" / "polyMesh" / "faces").has_value();
}

Mesh readOpenFoamCase(const fs::path& path) {
    const fs::path caseDir = caseFolder(path);
    const fs::path polyMesh = openfoam::polyMeshFolder(caseDir);

    openfoam::requireMeshMemory(polyMesh);  // the owner note gives the mesh's size before any list is read

    Mesh mesh;
    mesh.sourceName = polyMesh.string();
    mesh.points = openfoam::readPoints(polyMesh);
    openfoam::readFaces(polyMesh / "faces", mesh.faceOffsets, mesh.faceVertices);
    const size_t faceCount = mesh.faceOffsets.size() - 1;
    std::optional<uint64_t> noteCells;
    {
        FoamInput in = FoamInput::open(polyMesh / "owner");
        requireClass(in, {"labelList"});
        const std::vector<uint32_t> owner = in.readLabelList("owner");
        if (owner.size() != faceCount)
            in.fail("has " + std::to_string(owner.size()) + " owners but the faces file has " + std::to_string(faceCount) + " faces.");
        mesh.owner.assign(owner.begin(), owner.end());
        noteCells = noteValue(in.header().note, "nCells:");
    }
    {
        FoamInput in = FoamInput::open(polyMesh / "neighbour");
        requireClass(in, {"labelList"});
        const std::vector<uint32_t> neighbour = in.readLabelList("neighbour");
        if (neighbour.size() > faceCount)
            in.fail("has " + std::to_string(neighbour.size()) + " neighbours but there are only " + std::to_string(faceCount) + " faces.");
        mesh.neighbour.assign(faceCount, kNoCell);
        std::copy(neighbour.begin(), neighbour.end(), mesh.neighbour.begin());
        if (!noteCells) noteCells = noteValue(in.header().note, "nCells:");
    }
    int64_t maxCell = -1;
    for (size_t f = 0; f < faceCount; ++f) maxCell = std::max<int64_t>({maxCell, mesh.owner[f], mesh.neighbour[f]});
    mesh.cellCount = uint32_t(maxCell + 1);
    openfoam::checkNoteCells(polyMesh, noteCells, mesh.cellCount);

    const uint32_t internalFaces = uint32_t(std::count_if(mesh.neighbour.begin(), mesh.neighbour.end(), [](int32_t n) { return n != kNoCell; }));
    if (openfoam::findFoamFile(polyMesh / "boundary"))
        mesh.patches = readBoundary(polyMesh / "boundary", internalFaces, uint32_t(faceCount));

    validateMesh(mesh);
    openfoam::catalogFields(caseDir, mesh);
    return mesh;
}

}  // namespace facetray::mesh
