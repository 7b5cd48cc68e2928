// A scene file: what to render (data, field, time), how to look at it (camera), how to
// map values to colour (transfer function) and how to render (size, sampling, mode).
// The format is documented in docs/scene-format.md; keys follow VTK and ParaView.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "doi/feature_tree.h"
#include "scene/camera.h"
#include "scene/line_plot.h"
#include "scene/transfer_function.h"

namespace facetray::scene {

// A bad scene file: the message names the file and the key.
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Sampling { Constant, Linear, MeanValue, Adaptive };
// The optical model (thesis §2.3.2): emission-absorption blended by the DOI (eq. 2.16), smooth
// iso-surfaces around the window centre (eq. 2.17), or maximum intensity.
enum class CompositeMode { EmissionAbsorption, IsoSurface, MaximumIntensity };
// How the mesh boundary is drawn (thesis §2.3.2 and §4.2.2.2): not at all, as silhouettes,
// as a shaded semi-transparent surface, or shaded where it faces away with silhouetted front faces.
enum class BoundaryStyle { None, Silhouette, Shaded, ShadedBackSilhouetteFront };
// Interaction (low) or presentation (high) settings (thesis §2.3.3.2).
enum class Quality { High, Low };

struct BoundarySettings {
    BoundaryStyle style = BoundaryStyle::None;
    glm::vec3 color{1.0f};  // b_c
    float opacity = 0.5f;   // c_alpha: the context (boundary) opacity
    float exponent = 4.0f;  // p of the silhouette term
};

// How a mesh is drawn: ray cast through its cells (thesis §2.4), or the splat overview of
// §4.2.2.2 (every cell a Gaussian splat) for browsing time steps quickly.
enum class RenderMethod { RayCast, Splats };

struct SplatSettings {
    float radius_scale = 1.0f;       // times the radius of a ball of the cell's volume
    glm::vec3 context_color{0.6f};   // cells of DOI 0: grey ...
    float context_opacity = 0.02f;   // ... and faint
};

struct DataSpec {
    // A file or directory (resolved against the scene file's folder), or "gen:NAME?...".
    std::string path;
    std::string field;  // empty: the source's first field
    std::string time;   // empty: the source's last time step
    bool isGenerator() const { return path.rfind("gen:", 0) == 0; }
};

// The range render.max_cells_per_brick (and info's --max-cells-per-brick) accepts.
inline constexpr uint32_t kMinCellsPerBrick = 16, kMaxCellsPerBrick = 1048576;
// The most render.depth_layers.
inline constexpr uint32_t kMaxDepthLayers = 64;

struct RenderSettings {
    uint32_t width = 512;
    uint32_t height = 512;
    glm::vec3 background{0.0f};
    RenderMethod method = RenderMethod::RayCast;
    SplatSettings splats;
    Sampling sampling = Sampling::Linear;
    CompositeMode mode = CompositeMode::EmissionAbsorption;
    float focus_opacity = 1.0f;      // f_alpha, scales the transfer function's opacity
    float context_luminance = 0.0f;  // c_l, the grey that low-DOI samples blend towards
    BoundarySettings boundary;
    // World-space distance between samples in structured bricks; 0: chosen from the data.
    float step = 0.0f;
    // Rays stop once their remaining transparency falls below this.
    float termination_transparency = 1.0f / 255.0f;
    // Unstructured bricks: how often a ray may leave and re-enter a non-convex mesh per brick.
    uint32_t depth_layers = 4;
    // Meshes: the most cells a kD-tree brick owns, kMinCellsPerBrick to kMaxCellsPerBrick, or
    // mesh::bricks::kAutomaticCellsPerBrick (0): 65536, 262144 in a mesh of tetrahedra only
    // (mesh::bricks::automaticMaxCellsPerBrick).
    uint32_t max_cells_per_brick = 0;
    // Meshes: device memory for brick data in MiB; 0: no budget (thesis §2.3.1.2). Bricks
    // beyond it are resampled into structured bricks.
    double gpu_budget_mib = 0.0;
    // Low: half the resolution (shown enlarged), one depth layer per brick, linear sampling
    // (constant where the scene asks for it).
    Quality quality = Quality::High;
    // Resampled bricks: voxels per axis as a multiple of eq. 2.13's (1, 2, 4 or 8).
    uint32_t resample_scale = 1;
    // Resamples every brick, budget or not (to compare resampling against the original cells).
    bool all_resampled = false;
    // Tints the samples of resampled bricks red (thesis Figure 2.13).
    bool tint_resampled = false;
    // Semi-transparent surfaces (slices): how many are peeled per pixel, front to back.
    uint32_t surface_layers = 4;
};

// A slice plane through the mesh (thesis §3.2, §4.2.1): the exact section of its cells,
// coloured by the scene's field through the transfer function and composited with the volume.
struct SliceSpec {
    glm::dvec3 origin{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};
    float opacity = 1.0f;
};

// Context geometry from a glTF file (thesis §2.3: the solid part beside the flow), opaque or
// semi-transparent, composited with the volume in visibility order.
struct ContextGeometry {
    std::filesystem::path path;      // resolved against the scene file's folder
    std::optional<glm::vec3> color;  // absent: the materials' base colours
    std::optional<float> opacity;    // absent: the materials' alpha
    bool shaded = true;              // lit by a headlight
};

struct Scene {
    std::filesystem::path file;  // where it was read from (empty for built-in scenes)
    DataSpec data;
    Camera camera;
    bool cameraGiven = false;     // false: a default view framing the data's bounds
    bool reframeCamera = false;   // true: keep direction, up and angle, frame the data
    TransferFunction transfer;
    bool transferRangeGiven = false;  // false: the field's range
    RenderSettings render;
    doi::FeatureSet doi;  // empty: every item of full interest
    std::vector<SliceSpec> slices;
    std::vector<ContextGeometry> context;
    std::optional<LinePlotSpec> lines;  // a line plot of the data instead of a volume
    // Several views of the data side by side in one image, left to right, each render.size:
    // the volume (nullopt) and attribute views (a `lines` section each), one feature tree.
    std::vector<std::optional<LinePlotSpec>> views;
};

// Reads and checks a scene file: unknown keys, wrong types and impossible values are
// each a SceneError naming the file and the key (for example "camera.fov_deg").
Scene loadScene(const std::filesystem::path& file);
// The same from JSON text; `origin` names it in errors and anchors relative data paths.
Scene parseScene(const std::string& json, const std::filesystem::path& origin);

const char* samplingName(Sampling sampling);

}  // namespace facetray::scene
