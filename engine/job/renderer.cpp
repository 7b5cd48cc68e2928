#include "job/renderer.h"

#include <stdexcept>

#include "job/structured_renderer.h"
#include "job/volume_source.h"

namespace facetray::job {

namespace {

// The view a scene without a camera gets: an oblique look from the front-right-top.
scene::Camera defaultCamera() {
    scene::Camera camera;
    camera.focal_point = glm::vec3(0.0f);
    camera.position = glm::vec3(0.55f, 0.45f, 1.0f);
    camera.view_up = glm::vec3(0.0f, 1.0f, 0.0f);
    return camera;
}

// Camera and transfer range the scene left open are taken from the data.
void fitSceneToData(scene::Scene& scene, const glm::vec3& boundsMin, const glm::vec3& boundsMax, glm::vec2 range) {
    if (!scene.cameraGiven) {
        scene.camera = defaultCamera();
        scene.camera.frameBounds(boundsMin, boundsMax);
        scene.cameraGiven = true;
    } else if (scene.reframeCamera) {
        scene.camera.frameBounds(boundsMin, boundsMax);
    }
    scene.reframeCamera = false;
    if (!scene.transferRangeGiven) {
        if (range.y <= range.x) range.y = range.x + 1.0f;  // a constant field still renders
        scene.transfer.s_min = range.x;
        scene.transfer.s_max = range.y;
        scene.transferRangeGiven = true;
    }
}

}  // namespace

void applyOverrides(scene::Scene& scene, const SceneOverrides& overrides) {
    if (overrides.data) {
        scene.data.path = *overrides.data;
        scene.data.field.clear();
        scene.data.time.clear();
        // Keep the view direction, up and angle; move to frame the new data.
        scene.reframeCamera = true;
        scene.transferRangeGiven = false;
    }
    if (overrides.field) {
        scene.data.field = *overrides.field;
        scene.transferRangeGiven = false;
    }
    if (overrides.time) scene.data.time = *overrides.time;
    if (overrides.width) scene.render.width = *overrides.width;
    if (overrides.height) scene.render.height = *overrides.height;
}

std::unique_ptr<Renderer> makeRenderer(gpu::Context& context, scene::Scene& scene) {
    if (isVolumeSource(scene.data.path)) {
        volume::ScalarGrid grid = loadVolume(scene.data.path);
        grid.validate(scene.data.path);
        fitSceneToData(scene, grid.boundsMin(), grid.boundsMax(), grid.valueRange());
        return std::make_unique<StructuredRenderer>(context, scene, std::move(grid));
    }
    throw std::runtime_error(scene.data.path + ": not a volume this renderer reads (.nrrd, gen:marschner_lobb, gen:blobs)");
}

}  // namespace facetray::job
