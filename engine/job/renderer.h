// What the command line and the viewer drive: a renderer built for one scene, rendering
// frames into an RGBA image and reporting the time of every frame-graph pass.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "graph/frame_graph.h"
#include "io/image_file.h"
#include "scene/scene.h"
#include "volume/march_params.h"

namespace facetray::gpu {
class Context;
}
namespace facetray::mesh {
class FieldCatalog;
}

namespace facetray::job {

struct FrameReport {
    double frameMs = 0.0;                    // host clock, submission to completion
    std::vector<graph::PassTiming> passes;   // timestamp queries, in execution order
    std::vector<graph::DumpedImage> dumps;   // with dumpImages: every image every pass wrote
    // Rays that met a brick's mesh again after its last depth layer (render.depth_layers):
    // their pixels miss what lies behind.
    uint32_t raysPastLastLayer = 0;
};

// Adds `part`'s host time and pass timings to `total`: one frame rendered in several
// submissions (batches, or again with more traversal dispatches). The dumps stay apart.
void addTimings(FrameReport& total, const FrameReport& part);

// What to tell the user of a frame whose rays met the mesh again after the last of the
// scene's depth layers (empty where none did).
std::string depthLayerWarning(const FrameReport& frame, const scene::Scene& scene);

// How the bricks are held (thesis §2.3.1): their original cells, resampled voxels, or nothing
// (DOI 0 everywhere: only the mesh boundary can show).
struct BrickCounts {
    uint32_t unstructured = 0;
    uint32_t structured = 0;
    uint32_t empty = 0;
};

struct MemoryReport {
    VkDeviceSize budgetBytes = 0;    // 0: no budget set
    VkDeviceSize residentBytes = 0;  // data resident on the device (bricks, tables)
    BrickCounts bricks;
};

// Called during a progressive frame with the image composited so far (thesis §2.3.3.2: the
// accumulated colour is shown every n bricks); the last call holds the whole frame.
using ProgressCallback = std::function<void(const io::RgbaImage& partial, uint32_t bricksDone, uint32_t bricksTotal)>;

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual FrameReport renderFrame(io::RgbaImage& image, bool dumpImages) = 0;
    // The frame in batches of bricksPerUpdate bricks, front to back, `show` after each batch.
    // Renderers without bricks show the whole frame once.
    virtual FrameReport renderProgressive(io::RgbaImage& image, uint32_t bricksPerUpdate, const ProgressCallback& show) {
        (void)bricksPerUpdate;
        FrameReport report = renderFrame(image, false);
        show(image, 1, 1);
        return report;
    }
    // The same image from the plain C++ reference of every pass (the specification).
    virtual void renderReference(io::RgbaImage& image, unsigned threads) const = 0;
    virtual MemoryReport memory() const = 0;
    // Another view of the same data at the same size (the viewer's orbit, pan and zoom): only
    // what depends on the camera is redone (brick order, per-brick sampling, splat bins); the
    // bricks, TSFSL and tables stay. The next frame equals a new renderer's with this camera.
    // Attribute views have no 3D camera and ignore it.
    virtual void setCamera(const scene::Camera& camera) = 0;
    // The scene's optics (copyOptics: transfer function, composite mode, boundary, ...) on the
    // same data, camera, sampling, step and size: the table and frame are uploaded again and
    // only what depends on them is redone (empty-space occupancy; hybrid bricks re-planned where
    // the range or the boundary changes the plan). The next frame equals a new renderer's with
    // this scene. Throws what a new renderer would throw for optics its data cannot take.
    virtual void setOptics(const scene::Scene& scene) = 0;
    // The picture while the camera moves (thesis §2.3.3.2): where a renderer has a cheaper one
    // (the mesh ray caster: half the resolution, one depth layer, linear sampling) it renders
    // it from the bricks it holds, so the low-quality picture needs no device memory of its
    // own. The next frame equals a new renderer's with render.quality = quality; renderers
    // without a cheaper picture render alike at both qualities and ignore it.
    virtual void setQuality(scene::Quality quality) { (void)quality; }
    // The fields and time steps of the mesh it draws (the viewer offers them), or nullptr
    // where it draws no mesh (volumes, tables).
    virtual const mesh::FieldCatalog* meshFields() const { return nullptr; }
};

// What Renderer::setOptics takes from a scene: the transfer function and render.mode,
// focus_opacity, context_luminance, boundary, termination_transparency and background.
void copyOptics(const scene::Scene& from, scene::Scene& to);

// Command-line overrides of a scene (DESIGN.md: --data, --field, --time, --size).
struct SceneOverrides {
    std::optional<std::string> data;
    std::optional<std::string> field;
    std::optional<std::string> time;
    std::optional<uint32_t> width, height;
    std::optional<double> gpuBudgetMib;  // --gpu-budget
};

void applyOverrides(scene::Scene& scene, const SceneOverrides& overrides);

// What the scene asks of a volume frame (mode, termination, background, step); a scene
// without a step gets `defaultStep`, which each renderer derives from its data.
volume::MarchSettings marchSettings(const scene::Scene& scene, float defaultStep);

// `frame` under the scene's optics with a table of `tableEntries`: its camera, step and size stay
// (what setOptics keeps).
volume::MarchFrame withOptics(const volume::MarchFrame& frame, const scene::Scene& scene, size_t tableEntries);

// Loads the scene's data and builds the renderer that fits it. Fills in what the scene
// left to the data (camera framing, transfer-function range, sample step).
std::unique_ptr<Renderer> makeRenderer(gpu::Context& context, scene::Scene& scene);

}  // namespace facetray::job
