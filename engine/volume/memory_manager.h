// The memory manager's decisions (thesis §2.3.1.2, Figure 2.8), plain C++: given a device
// budget for brick data, which bricks keep their original cells (TSFSL), which are resampled
// into structured bricks, and which are empty (DOI 0 everywhere, or cells the transfer
// function hides: only their mesh boundary is drawn). Bricks are taken in order of importance
// (brick_importance.h): the original form as long as the budget lasts, resampled voxels for
// the rest. The budget is a hard limit: the plan's bytes, scratch for resampling included,
// never exceed it. The device side that follows a plan is job/hybrid_bricks.h.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

namespace facetray::volume {

enum class BrickKind : uint8_t { Unstructured, Structured, Empty };

// Bytes of a structured brick's voxels: (scalar, DOI) as two floats.
inline constexpr uint64_t kBytesPerVoxel = 8;
// Resampling scratch: three 32-bit fixed-point sums per voxel and one splat (8 floats) per cell.
inline constexpr uint64_t kScratchBytesPerVoxel = 12;
inline constexpr uint64_t kScratchBytesPerCell = 32;

uint64_t voxelCount(glm::uvec3 resolution);
// Bytes of a device buffer of `count` elements (at least one: empty buffers cannot be bound).
inline uint64_t bufferBytes(uint64_t count, uint64_t elementBytes) { return (count > 0 ? count : 1) * elementBytes; }

// What a brick needs in each form.
struct BrickDemand {
    bool interest = true;           // some DOI above 0, and not hidden by the transfer function
    float importance = 0.0f;        // BrickImportance::value()
    uint64_t unstructuredBytes = 0;  // TSFSL words, vertices, boundary list and values
    uint64_t shellBytes = 0;         // its boundary shell (drawn for structured and empty bricks)
    glm::uvec3 resolution{2};        // resampling resolution (resampleResolution)
    uint32_t cells = 0;              // cells splatted when resampled
};

struct BrickPlan {
    BrickKind kind = BrickKind::Unstructured;
    glm::uvec3 resolution{0};  // structured bricks: the voxels per axis
    uint64_t bytes = 0;        // device bytes of this form
};

struct MemoryPlan {
    std::vector<BrickPlan> bricks;
    uint64_t brickBytes = 0;    // sum of the bricks' bytes
    uint64_t scratchBytes = 0;  // resampling scratch for the largest structured brick
    uint64_t totalBytes() const { return brickBytes + scratchBytes; }
};

class BudgetError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// budgetBytes 0: no budget (every brick with interest keeps its cells). drawBoundary: empty
// bricks keep their shell, otherwise they cost nothing and are not drawn. When even every
// brick resampled does not fit, resampling resolutions are halved (down to 2 per axis);
// throws BudgetError when that still does not fit. allResampled: no brick keeps its cells
// (to compare resampling against the original, thesis Table 2.4), budget or not.
MemoryPlan planMemory(std::span<const BrickDemand> demand, uint64_t budgetBytes, bool drawBoundary,
                      bool allResampled = false);

}  // namespace facetray::volume
