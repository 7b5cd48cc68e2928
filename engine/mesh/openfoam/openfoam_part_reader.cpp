#include "mesh/openfoam/openfoam_part_reader.h"

#include <memory>
#include <optional>
#include <string>

#include "mesh/mesh_error.h"
#include "mesh/openfoam/face_stream.h"
#include "mesh/openfoam/openfoam_case.h"

namespace facetray::mesh {
namespace {

namespace fs = std::filesystem;
using openfoam::FoamInput;
using openfoam::LabelStream;

template <typename T>
uint64_t bytesOf(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

// The faces file with owner and neighbour, read side by side: one face at a time, with the
// checks the whole-case reader makes of the lists (and validation of the vertex indices).
class PolyMeshFaces {
public:
    PolyMeshFaces(const fs::path& polyMesh, size_t pointCount)
        : polyMesh_(polyMesh), pointCount_(pointCount), faces_(polyMesh / "faces"),
          ownerInput_(FoamInput::open(polyMesh / "owner")), neighbourInput_(FoamInput::open(polyMesh / "neighbour")) {
        openfoam::requireClass(ownerInput_, {"labelList"});
        owner_.emplace(ownerInput_, "owner");
        if (owner_->size() != faces_.size())
            ownerInput_.fail("has " + std::to_string(owner_->size()) + " owners but the faces file has " +
                             std::to_string(faces_.size()) + " faces.");
        openfoam::requireClass(neighbourInput_, {"labelList"});
        neighbour_.emplace(neighbourInput_, "neighbour");
        if (neighbour_->size() > faces_.size())
            neighbourInput_.fail("has " + std::to_string(neighbour_->size()) + " neighbours but there are only " +
                                 std::to_string(faces_.size()) + " faces.");
        noteCells_ = openfoam::noteValue(ownerInput_.header().note, "nCells:");
        if (!noteCells_) noteCells_ = openfoam::noteValue(neighbourInput_.header().note, "nCells:");
    }

    size_t size() const { return faces_.size(); }
    std::optional<uint64_t> noteCells() const { return noteCells_; }

    struct Face {
        const std::vector<uint32_t>& vertices;
        int32_t owner, neighbour;
    };
    Face next() {
        const std::vector<uint32_t>& vertices = faces_.next();
        for (uint32_t v : vertices)
            if (v >= pointCount_)
                faces_.fail("face " + std::to_string(face_) + " uses point " + std::to_string(v) + " but there are only " +
                            std::to_string(pointCount_) + " points.");
        const int32_t owner = int32_t(owner_->next());
        const int32_t neighbour = face_ < neighbour_->size() ? int32_t(neighbour_->next()) : kNoCell;
        cells_ = std::max<int64_t>({cells_, int64_t(owner) + 1, int64_t(neighbour) + 1});
        ++face_;
        return {vertices, owner, neighbour};
    }

    // After the last face: the lists close, and the cells agree with the note.
    uint32_t finish() {
        faces_.finish();
        owner_->finish();
        neighbour_->finish();
        openfoam::checkNoteCells(polyMesh_, noteCells_, uint32_t(cells_));
        return uint32_t(cells_);
    }

private:
    fs::path polyMesh_;
    size_t pointCount_;
    openfoam::FaceStream faces_;
    FoamInput ownerInput_, neighbourInput_;
    std::optional<LabelStream> owner_, neighbour_;
    std::optional<uint64_t> noteCells_;
    size_t face_ = 0;
    int64_t cells_ = 0;
};

size_t pointCount(const fs::path& polyMesh) {
    FoamInput in = FoamInput::open(polyMesh / "points");
    openfoam::requireClass(in, {"vectorField"});
    return in.beginList("points").count;
}

// Every face once; `visit(face, faceIndex)`. Returns the case's cell count.
template <typename Visit>
uint32_t streamFaces(PolyMeshFaces&& faces, Visit&& visit) {
    for (size_t f = 0; f < faces.size(); ++f) visit(faces.next(), uint32_t(f));
    return faces.finish();
}

void requireCellCount(const fs::path& polyMesh, uint32_t cells, size_t flags) {
    if (cells != flags)
        throw MeshError(polyMesh.string() + ": the case has " + std::to_string(cells) + " cells but " + std::to_string(flags) +
                        " were chosen from.");
}

}  // namespace

FoamCellBoxes readOpenFoamCellBoxes(const fs::path& caseDir, PartReadMemory* memory) {
    const fs::path polyMesh = openfoam::polyMeshFolder(caseDir);
    const std::vector<glm::dvec3> points = openfoam::readPoints(polyMesh);
    FoamCellBoxes boxes;
    for (const glm::dvec3& p : points) boxes.points.extend(p);
    PolyMeshFaces faces(polyMesh, points.size());
    if (faces.noteCells()) boxes.cells.reserve(size_t(std::min<uint64_t>(*faces.noteCells(), faces.size())));
    streamFaces(std::move(faces), [&](const PolyMeshFaces::Face& face, uint32_t) {
        const size_t cells = size_t(std::max(face.owner, face.neighbour)) + 1;
        if (cells > boxes.cells.size()) boxes.cells.resize(cells);
        for (uint32_t v : face.vertices) {
            boxes.cells[size_t(face.owner)].extend(points[v]);
            if (face.neighbour != kNoCell) boxes.cells[size_t(face.neighbour)].extend(points[v]);
        }
    });
    if (memory) memory->cellBoxBytes = bytesOf(points) + bytesOf(boxes.cells);
    return boxes;
}

FoamCells readOpenFoamCells(const fs::path& caseDir, const std::vector<uint8_t>& chosen, bool pointNeighbours,
                            PartReadMemory* memory) {
    const fs::path polyMesh = openfoam::polyMeshFolder(caseDir);
    const size_t points = pointCount(polyMesh);
    const uint32_t caseCells = uint32_t(chosen.size());
    auto has = [](const std::vector<uint8_t>& flags, int32_t cell) { return cell != kNoCell && flags[size_t(cell)]; };
    auto checkCells = [&](const PolyMeshFaces::Face& face) {
        if (size_t(std::max(face.owner, face.neighbour)) >= chosen.size())
            throw MeshError(polyMesh.string() + ": a face refers to cell " + std::to_string(std::max(face.owner, face.neighbour)) +
                            " but " + std::to_string(caseCells) + " cells were chosen from.");
    };

    std::vector<uint8_t> kept = chosen;
    if (pointNeighbours) {
        // The chosen cells' points, then every cell with a face on one of them.
        std::vector<uint8_t> chosenPoints(points, 0);
        const uint32_t cells = streamFaces(PolyMeshFaces(polyMesh, points), [&](const PolyMeshFaces::Face& face, uint32_t) {
            checkCells(face);
            if (has(chosen, face.owner) || has(chosen, face.neighbour))
                for (uint32_t v : face.vertices) chosenPoints[v] = 1;
        });
        requireCellCount(polyMesh, cells, chosen.size());
        if (memory) memory->notePart(bytesOf(kept) + bytesOf(chosenPoints));
        streamFaces(PolyMeshFaces(polyMesh, points), [&](const PolyMeshFaces::Face& face, uint32_t) {
            for (uint32_t v : face.vertices)
                if (chosenPoints[v]) {
                    kept[size_t(face.owner)] = 1;
                    if (face.neighbour != kNoCell) kept[size_t(face.neighbour)] = 1;
                    break;
                }
        });
    }

    FoamCells part;
    std::vector<int32_t> keptIndex(caseCells, kNoCell);
    for (uint32_t c = 0; c < caseCells; ++c)
        if (kept[c]) {
            keptIndex[c] = int32_t(part.cells.size());
            part.cells.push_back(c);
        }
    for (uint32_t c = 0; c < caseCells; ++c)
        if (chosen[c]) part.chosen.push_back(uint32_t(keptIndex[c]));
    const int32_t outside = int32_t(part.cells.size());
    auto local = [&](int32_t cell) { return cell == kNoCell ? kNoCell : (kept[size_t(cell)] ? keptIndex[size_t(cell)] : outside); };

    Mesh& mesh = part.mesh;
    std::vector<uint8_t> usedPoints(points, 0);
    const uint64_t flagBytes = bytesOf(kept) + bytesOf(keptIndex) + bytesOf(usedPoints) + bytesOf(part.cells) + bytesOf(part.chosen);
    // The kept faces are counted first, so that their arrays never grow by copying.
    size_t keptFaces = 0, keptVertices = 0;
    const uint32_t cells = streamFaces(PolyMeshFaces(polyMesh, points), [&](const PolyMeshFaces::Face& face, uint32_t) {
        checkCells(face);
        if (!has(kept, face.owner) && !has(kept, face.neighbour)) return;
        ++keptFaces;
        keptVertices += face.vertices.size();
    });
    requireCellCount(polyMesh, cells, chosen.size());
    mesh.faceOffsets.reserve(keptFaces + 1);
    mesh.owner.reserve(keptFaces);
    mesh.neighbour.reserve(keptFaces);
    mesh.faceVertices.reserve(keptVertices);
    streamFaces(PolyMeshFaces(polyMesh, points), [&](const PolyMeshFaces::Face& face, uint32_t) {
        if (!has(kept, face.owner) && !has(kept, face.neighbour)) return;
        mesh.addFace(face.vertices.data(), uint32_t(face.vertices.size()), local(face.owner), local(face.neighbour));
        for (uint32_t v : face.vertices) usedPoints[v] = 1;
    });
    const uint64_t meshBytes = bytesOf(mesh.faceOffsets) + bytesOf(mesh.faceVertices) + bytesOf(mesh.owner) + bytesOf(mesh.neighbour);
    if (memory) memory->notePart(flagBytes + meshBytes);
    kept = {};
    keptIndex = {};

    // Points in case order, renumbered to the kept ones.
    std::vector<uint32_t> pointIndex(points, 0);
    for (uint32_t p = 0; p < points; ++p)
        if (usedPoints[p]) {
            pointIndex[p] = uint32_t(part.points.size());
            part.points.push_back(p);
        }
    usedPoints = {};
    for (uint32_t& v : mesh.faceVertices) v = pointIndex[v];
    pointIndex = {};
    {
        FoamInput in = FoamInput::open(polyMesh / "points");
        openfoam::requireClass(in, {"vectorField"});
        openfoam::TupleStream list(in, 3, "points");
        mesh.points.resize(part.points.size());
        size_t next = 0;
        glm::dvec3 p;
        for (size_t i = 0; i < list.size(); ++i) {
            list.next(&p.x);
            if (next < part.points.size() && part.points[next] == i) mesh.points[next++] = p;
        }
        list.finish();
        if (memory) memory->notePart(meshBytes + bytesOf(mesh.points) + bytesOf(part.points) + bytesOf(part.cells));
    }

    mesh.cellCount = uint32_t(outside) + 1;
    mesh.sourceName = polyMesh.string();
    openfoam::catalogFields(openfoam::caseFolder(caseDir), mesh, caseCells, std::make_shared<const std::vector<uint32_t>>(part.cells));
    return part;
}

}  // namespace facetray::mesh
