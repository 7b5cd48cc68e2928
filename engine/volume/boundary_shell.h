// The boundary shell of a brick: its submesh boundary faces alone, in the TSFSL face record
// layout (docs/tsfsl-layout.md) but without links or cells, so that the ray setup passes and
// referenceRaySetup run on it unchanged. Structured and empty bricks keep only this of their
// cells (thesis §2.3.1.5): the entry shell (normals into the submesh) peels where rays enter
// the mesh, the exit shell (the same faces turned around) where they leave it, each depth
// layer separately, so interface faces present twice (a front and a back face at one place)
// end one interval and start the next. Both shells share one face array and one vertex
// array: the exit shell's boundary entries only mark each face turned around
// (kBoundaryEntryTurnedAroundBit), so a shell costs its faces once. Plain C++.
#pragma once

#include <cstdint>

#include "mesh/bricks/bricked_mesh.h"

namespace facetray::volume {

struct BoundaryShell {
    // words, vertices and boundaryFaces set (tsfsl.pointCount = every vertex); box and
    // maxCellDiameter copied; the rest empty. The exit shell's words and vertices are the
    // entry shell's (the device holds them once), its entries marked turned around.
    mesh::bricks::Brick entry, exit;
    // Device bytes of both shells as ShellBuffers holds them (one face and vertex array).
    uint64_t bytes() const;
};

// Throws std::runtime_error when a boundary entry names a face outside the brick's words.
BoundaryShell makeBoundaryShell(const mesh::bricks::Brick& brick);

// Device bytes of the two shells of this many words, faces and vertices.
uint64_t shellBytes(uint64_t words, uint64_t faces, uint64_t vertices);
// Device bytes makeBoundaryShell(brick) will take, without building it.
uint64_t boundaryShellBytes(const mesh::bricks::Brick& brick);

}  // namespace facetray::volume
