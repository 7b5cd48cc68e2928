#include "job/renderer.h"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "job/line_renderer.h"
#include "job/mesh_scene.h"
#include "job/mesh_source.h"
#include "job/progress.h"
#include "job/point_view_renderer.h"
#include "job/scene_doi.h"
#include "job/scene_surfaces.h"
#include "job/splat_renderer.h"
#include "job/structured_renderer.h"
#include "job/unstructured_renderer.h"
#include "job/view_layout_renderer.h"
#include "mesh/point_interpolation.h"
#include "job/volume_source.h"

namespace facetray::job {

namespace {

glm::vec2 finiteRange(const std::vector<float>& values) {
    glm::vec2 range(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest());
    for (float v : values)
        if (std::isfinite(v)) range = glm::vec2(std::min(range.x, v), std::max(range.y, v));
    return range.x <= range.y ? range : glm::vec2(0.0f, 1.0f);
}

volume::BoundaryStyle boundaryStyle(scene::BoundaryStyle style) {
    switch (style) {
        case scene::BoundaryStyle::None: return volume::BoundaryStyle::None;
        case scene::BoundaryStyle::Silhouette: return volume::BoundaryStyle::Silhouette;
        case scene::BoundaryStyle::Shaded: return volume::BoundaryStyle::Shaded;
        case scene::BoundaryStyle::ShadedBackSilhouetteFront: return volume::BoundaryStyle::ShadedBackSilhouetteFront;
    }
    return volume::BoundaryStyle::None;
}

// The view a scene without a camera gets: an oblique look from the front-right-top.
scene::Camera defaultCamera() {
    scene::Camera camera;
    camera.focal_point = glm::vec3(0.0f);
    camera.position = glm::vec3(0.55f, 0.45f, 1.0f);
    camera.view_up = glm::vec3(0.0f, 1.0f, 0.0f);
    return camera;
}

}  // namespace

void fitSceneToData(scene::Scene& scene, const glm::vec3& boundsMin, const glm::vec3& boundsMax, glm::vec2 range) {
    if (!scene.cameraGiven) {
        scene.camera = defaultCamera();
        scene.camera.frameBounds(boundsMin, boundsMax);
        scene.cameraGiven = true;
    } else if (scene.reframeCamera) {
        scene.camera.frameBounds(boundsMin, boundsMax);
    }
    scene.reframeCamera = false;
    if (const std::string warning = constantFieldWarning(scene, range); !warning.empty()) printWarning(warning);
    if (!scene.transferRangeGiven) {
        if (range.y <= range.x) range.y = range.x + 1.0f;  // a constant field still renders
        scene.transfer.s_min = range.x;
        scene.transfer.s_max = range.y;
        scene.transferRangeGiven = true;
    }
}

std::string constantFieldWarning(const scene::Scene& scene, glm::vec2 range) {
    if (scene.transferRangeGiven || range.y > range.x) return {};
    std::ostringstream text;
    text << scene.data.path << ": " << (scene.data.field.empty() ? "the field" : "field '" + scene.data.field + "'")
         << " is " << range.x << " everywhere" << (scene.data.time.empty() ? "" : " at time " + scene.data.time)
         << ", so every sample takes the first entry of the transfer function (fitted to [" << range.x << ", "
         << range.x + 1.0f << "]); give transfer_function.range to choose";
    return text.str();
}

SceneField loadSceneField(const mesh::Mesh& mesh, scene::Scene& scene) {
    const std::string& source = scene.data.path;
    if (mesh.fields.timeSteps.empty() || mesh.fields.fields.empty())
        throw std::runtime_error(source + ": the mesh has no fields to render");
    std::string name = scene.data.field;
    if (name.empty()) name = mesh.fields.scalarFields().front().name;
    std::optional<mesh::FieldInfo> info = mesh.fields.resolve(name);
    if (!info) {
        std::string names;
        for (const auto& f : mesh.fields.scalarFields()) names += " " + f.name;
        throw std::runtime_error(source + ": no field '" + name + "' (it has:" + names + ")");
    }
    if (info->components != 1) name += "_mag";  // a vector renders as its magnitude
    const std::string time = scene.data.time.empty() ? mesh.fields.timeSteps.back() : scene.data.time;
    mesh::FieldData loaded = mesh.fields.load(mesh, name, time);
    const bool constant = scene.render.sampling == scene::Sampling::Constant;
    SceneField field;
    if (loaded.info.location == mesh::FieldLocation::Point) {
        if (constant)
            throw std::runtime_error(source + ": field '" + name +
                                     "' is point data; constant sampling needs cell data (use linear sampling)");
        field.point = std::move(loaded);
        return field;
    }
    if (!constant) field.point = mesh::cellToPoint(mesh, loaded, mesh::PointWeighting::CellVolume);
    field.cell = std::move(loaded);
    return field;
}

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
    if (overrides.gpuBudgetMib) scene.render.gpu_budget_mib = *overrides.gpuBudgetMib;
}

void addTimings(FrameReport& total, const FrameReport& part) {
    total.frameMs += part.frameMs;
    total.passes.insert(total.passes.end(), part.passes.begin(), part.passes.end());
}

std::string depthLayerWarning(const FrameReport& frame, const scene::Scene& scene) {
    if (frame.raysPastLastLayer == 0) return {};
    const bool low = scene.render.quality == scene::Quality::Low;
    const uint32_t layers = low ? 1u : scene.render.depth_layers;
    const std::string limit = low ? "the one depth layer of render.quality low"
                              : layers == 1 ? "the one depth layer of render.depth_layers"
                                            : "the last of " + std::to_string(layers) + " depth layers (render.depth_layers)";
    std::string remedy;  // none where render.depth_layers is at its most
    if (low)
        remedy = "; raise render.depth_layers and use render.quality high";
    else if (layers < scene::kMaxDepthLayers)
        remedy = "; raise render.depth_layers (at most " + std::to_string(scene::kMaxDepthLayers) + ")";
    return "warning: " + std::to_string(frame.raysPastLastLayer) + " rays met the mesh again after " + limit +
           ": their pixels miss what lies behind" + remedy;
}

void copyOptics(const scene::Scene& from, scene::Scene& to) {
    to.transfer = from.transfer;
    to.transferRangeGiven = from.transferRangeGiven;
    to.render.mode = from.render.mode;
    to.render.focus_opacity = from.render.focus_opacity;
    to.render.context_luminance = from.render.context_luminance;
    to.render.boundary = from.render.boundary;
    to.render.termination_transparency = from.render.termination_transparency;
    to.render.background = from.render.background;
}

volume::MarchSettings marchSettings(const scene::Scene& scene, float defaultStep) {
    volume::MarchSettings settings;
    settings.step = scene.render.step > 0.0f ? scene.render.step : defaultStep;
    switch (scene.render.mode) {
        case scene::CompositeMode::EmissionAbsorption: settings.mode = volume::MarchMode::EmissionAbsorption; break;
        case scene::CompositeMode::IsoSurface: settings.mode = volume::MarchMode::IsoSurface; break;
        case scene::CompositeMode::MaximumIntensity: settings.mode = volume::MarchMode::MaximumIntensity; break;
    }
    settings.focus_opacity = scene.render.focus_opacity;
    settings.context_luminance = scene.render.context_luminance;
    const scene::BoundarySettings& boundary = scene.render.boundary;
    settings.boundary = boundaryStyle(boundary.style);
    settings.boundary_color = boundary.color;
    settings.boundary_opacity = boundary.opacity;
    settings.silhouette_exponent = boundary.exponent;
    settings.termination_transmittance = scene.render.termination_transparency;
    settings.background = scene.render.background;
    return settings;
}

volume::MarchFrame withOptics(const volume::MarchFrame& frame, const scene::Scene& scene, size_t tableEntries) {
    const float step = frame.window_and_step.w;
    volume::MarchSettings settings = marchSettings(scene, step);
    settings.step = step;
    volume::MarchFrame next = volume::makeMarchFrame(scene.camera, scene.transfer, settings, tableEntries,
                                                     frame.mode_table_size.z, frame.mode_table_size.w);
    next.camera = frame.camera;
    return next;
}

std::unique_ptr<Renderer> makeRenderer(gpu::Context& context, scene::Scene& scene) {
    if (!scene.views.empty()) return std::make_unique<ViewLayoutRenderer>(context, scene);
    if (scene.lines) {
        if (scene.lines->view == "scatterplot" || scene.lines->view == "histogram")
            return std::make_unique<PointViewRenderer>(context, scene);
        return std::make_unique<LineRenderer>(context, scene);
    }
    if (isVolumeSource(scene.data.path)) {
        checkGridOptics(scene);
        if (!scene.doi.empty())
            throw std::runtime_error(scene.data.path + ": a doi tree needs a mesh; regular volumes render without one yet");
        if (!scene.slices.empty() || !scene.context.empty())
            throw std::runtime_error(scene.data.path + ": slices and context geometry are composited with meshes; "
                                     "regular volumes take neither yet");
        if (scene.render.method == scene::RenderMethod::Splats)
            throw std::runtime_error(scene.data.path + ": the splat overview draws the cells of a mesh, and a regular volume has none");
        volume::ScalarGrid grid = [&] {
            ProgressStep step("loading volume " + scene.data.path);
            return loadVolume(scene.data.path);
        }();
        grid.validate(scene.data.path);
        fitSceneToData(scene, grid.boundsMin(), grid.boundsMax(), grid.valueRange());
        return std::make_unique<StructuredRenderer>(context, scene, std::move(grid));
    }
    MeshScene data = loadMeshScene(context, scene);
    if (scene.render.method == scene::RenderMethod::Splats) {
        ProgressStep step("sorting " + std::to_string(data.mesh.cellCount) + " cell splats for the camera");
        return std::make_unique<SplatRenderer>(context, scene, data.mesh, data.field);
    }
    volume::SurfaceMesh surfaces;
    if (!scene.slices.empty() || !scene.context.empty()) {
        ProgressStep slicing("cutting slice planes, reading context geometry");
        surfaces = sceneSurfaces(data.mesh, scene, data.field);
    }
    ProgressStep step("building bricks and TSFSL, uploading (" + std::to_string(data.mesh.cellCount) + " cells)");
    return std::make_unique<UnstructuredRenderer>(context, scene, std::make_shared<const mesh::Mesh>(std::move(data.mesh)),
                                                  std::move(data.field), std::move(surfaces));
}

MeshScene loadMeshScene(gpu::Context& context, scene::Scene& scene) {
    MeshScene data;
    {
        ProgressStep step("reading mesh " + scene.data.path);
        data.mesh = loadMesh(scene.data.path);
    }
    {
        ProgressStep step("loading field");
        data.field = loadSceneField(data.mesh, scene);
    }
    if (!scene.doi.empty()) {
        ProgressStep step("evaluating the degree of interest");
        attachDoi(context, data.mesh, scene, data.field);
    }
    const mesh::Bounds bounds = mesh::meshBounds(data.mesh);
    fitSceneToData(scene, glm::vec3(bounds.lo), glm::vec3(bounds.hi),
                   finiteRange(data.field.cell ? data.field.cell->values : data.field.point->values));
    return data;
}

}  // namespace facetray::job
