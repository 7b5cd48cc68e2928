#include "job/default_scene.h"

namespace facetray::job {

scene::Scene defaultScene() {
    static const char* json = R"({
  "data": {"path": "gen:poly?cells=8000&seed=1", "field": "temperature"},
  "camera": {"position": [2.1, 1.7, 2.6], "focal_point": [0.5, 0.5, 0.5], "up": [0, 1, 0], "fov_deg": 30},
  "transfer_function": {"colors": [[0.0, 0.23, 0.30, 0.75], [0.5, 0.87, 0.87, 0.87], [1.0, 0.71, 0.02, 0.15]],
                        "opacity": [[0.0, 0.0], [0.3, 0.05], [1.0, 0.9]],
                        "unit_distance": 0.15},
  "render": {"size": [384, 384], "background": [0.1, 0.1, 0.12], "sampling": "linear"}
})";
    return scene::parseScene(json, "built-in default scene");
}

}  // namespace facetray::job
