// The faces of a polyMesh "faces" file read one at a time, from a faceList "N ( n(a b c) ... )"
// or a faceCompactList (a list of offsets, then the list of vertices, read side by side with
// two cursors on the file), ASCII or binary: the whole-case reader collects them, the part
// reader keeps only those of its cells.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "mesh/openfoam/foam_input.h"

namespace facetray::mesh::openfoam {

class FaceStream {
public:
    explicit FaceStream(const std::filesystem::path& facesFile);
    FaceStream(const FaceStream&) = delete;
    FaceStream& operator=(const FaceStream&) = delete;

    size_t size() const { return count_; }
    // The next face's vertices (valid until the next call); size() calls in all.
    const std::vector<uint32_t>& next();
    // The end of the list, checked (and for a compact list, that the offsets end at its last vertex).
    void finish();
    // Fails naming the faces file at the cursor.
    [[noreturn]] void fail(const std::string& what) const { in_.fail(what); }
    size_t bufferedBytes() const;

private:
    FoamInput in_;                                // the face list, or the compact list's offsets
    std::optional<LabelStream> offsets_;          // compact: the offsets (count + 1 of them)
    std::optional<FoamInput> vertexInput_;        // compact: a second cursor at the vertex list
    std::optional<LabelStream> vertexList_;
    std::optional<FoamInput::ListStart> list_;    // faceList: the list of faces
    size_t count_ = 0, face_ = 0;
    uint32_t offset_ = 0;  // compact: where the next face starts
    std::vector<uint32_t> vertices_;
};

// Every face of the file as offsets and vertices (Mesh::faceOffsets, Mesh::faceVertices).
void readFaces(const std::filesystem::path& facesFile, std::vector<uint32_t>& offsets, std::vector<uint32_t>& vertices);

}  // namespace facetray::mesh::openfoam
