// Turns VTK-style cells (standard types by point list, polyhedra by face list) into the
// face-based Mesh: every cell's faces are oriented outward, faces shared by two cells are
// matched by vertex set and stored once, owner = the cell that listed it first.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/mesh.h"
#include "mesh/mesh_error.h"

namespace facetray::mesh {

// VTK's cell type codes (vtkCellType.h) for the 3D cells the builder understands.
enum class VtkCellType : uint8_t {
    Tetra = 10,
    Voxel = 11,
    Hexahedron = 12,
    Wedge = 13,
    Pyramid = 14,
    Polyhedron = 42,
};

// The type for a VTK cell type code, or nothing if the builder does not handle it.
std::optional<VtkCellType> vtkCellTypeFromCode(int code);
std::string_view vtkCellTypeName(VtkCellType type);
// Number of points of a standard (non-polyhedron) type: 4, 8, 8, 6 or 5.
uint32_t vtkCellPointCount(VtkCellType type);

// Bad cells: wrong point count, too-short faces, shared faces that do not match, open cells.
class CellBuildError : public MeshError {
public:
    using MeshError::MeshError;
};

class CellBuilder {
public:
    // sourceName names the file (or generator) in error messages and in the Mesh.
    explicit CellBuilder(std::string sourceName);

    // Optional capacity hint: cells and total face-vertex entries expected.
    void reserve(uint32_t cells, size_t faceVertexEntries);

    // A standard cell with VTK's point order; Polyhedron is not accepted here.
    void addCell(VtkCellType type, std::span<const uint32_t> pointIds);

    // A polyhedron as its faces, each a point-id list of at least 3; the face orientation
    // given is not trusted: finish() orients the surface consistently and outward.
    void addPolyhedron(std::span<const std::vector<uint32_t>> faces);
    // The same with faces in compressed rows: face k is faceVertices[faceOffsets[k] ..
    // faceOffsets[k + 1]), faceOffsets has one entry more than there are faces.
    void addPolyhedron(std::span<const uint32_t> faceOffsets, std::span<const uint32_t> faceVertices);

    uint32_t cellCount() const { return static_cast<uint32_t>(cellFaceBegin_.size() - 1); }

    // Checks point ids against points, orients and matches faces, and returns the mesh
    // (fields empty). The builder is left empty.
    Mesh finish(std::vector<glm::dvec3> points);

private:
    void addFace(const uint32_t* vertices, uint32_t count);
    void closeCell(VtkCellType type);
    void orientCell(uint32_t cell, const std::vector<glm::dvec3>& points);
    void orientPolyhedronSurface(uint32_t cell);
    void reverseFace(uint32_t instance);
    [[noreturn]] void fail(const std::string& message) const;

    std::string sourceName_;
    // Face instances, cell by cell: instance i has vertices
    // vertices_[vertexBegin_[i] .. vertexBegin_[i + 1]); cell c owns instances
    // cellFaceBegin_[c] .. cellFaceBegin_[c + 1].
    std::vector<uint32_t> vertices_;
    std::vector<uint32_t> vertexBegin_{0};
    std::vector<uint32_t> cellFaceBegin_{0};
    std::vector<VtkCellType> cellTypes_;
};

}  // namespace facetray::mesh
