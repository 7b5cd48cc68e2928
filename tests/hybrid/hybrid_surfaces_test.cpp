// Slices and glTF context geometry under a memory budget: resampled and empty bricks clip
// their rays to the surface layers' intervals as unstructured bricks do, so the GPU frame
// matches the C++ reference with a mix of brick kinds, and an opaque slice hides what lies
// behind it also where the bricks are resampled.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/gltf_export.h"
#include "job/renderer.h"
#include "mesh/generators/generate.h"
#include "support/gpu_test.h"
#include "support/image_compare.h"

namespace facetray::job {
namespace {

// gen:poly in bricks of at most 1500 cells; 2.9 MiB mixes unstructured and resampled bricks
// (hybrid_renderer_test.cpp).
std::string polyScene(const std::string& surfaces) {
    return R"({
  "data": {"path": "gen:poly?cells=6000&seed=2", "field": "temperature", "time": "1"},
  "camera": {"position": [2.2, 1.6, 2.6], "focal_point": [0.5, 0.5, 0.5], "up": [0, 1, 0], "fov_deg": 30},
  "transfer_function": {"range": [300, 309], "colors": [[0, 0.2, 0.3, 0.8], [1, 0.9, 0.3, 0.1]],
                        "opacity": [[0, 0.05], [1, 0.9]], "unit_distance": 0.2},
  "render": {"size": [40, 40], "max_cells_per_brick": 1500, "gpu_budget_mib": 2.9,
             "boundary": {"style": "silhouette"}})" +
           surfaces + "}";
}

class HybridSurfacesTest : public testing::GpuTest {
protected:
    // The GPU frame, checked against the reference; `mixed`: the budget must leave bricks of
    // both kinds (otherwise: every brick resampled).
    io::RgbaImage render(const std::string& text, const char* name, bool mixed = true) {
        scene::Scene s = scene::parseScene(text, std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/test.json");
        auto renderer = makeRenderer(context(), s);
        const MemoryReport memory = renderer->memory();
        EXPECT_GT(memory.bricks.structured, 0u) << name;
        if (mixed)
            EXPECT_GT(memory.bricks.unstructured, 0u) << name;
        else
            EXPECT_EQ(memory.bricks.unstructured, 0u) << name;
        io::RgbaImage image, reference;
        renderer->renderFrame(image, false);
        renderer->renderReference(reference, 2);
        testing::expectImagesMatch(name, image, reference, 2e-3, 2e-5);
        return image;
    }
};

TEST_F(HybridSurfacesTest, SlicesRenderAsTheReference) {
    const io::RgbaImage volume = render(polyScene(""), "hybrid_no_slice");
    const io::RgbaImage half = render(
        polyScene(R"(, "slices": [{"origin": [0.5, 0.5, 0.5], "normal": [1, 0.3, 0.2], "opacity": 0.5},
                                  {"origin": [0.5, 0.4, 0.5], "normal": [0, 1, 0], "opacity": 0.7}])"),
        "hybrid_two_transparent_slices");
    const io::RgbaImage opaque =
        render(polyScene(R"(, "slices": [{"origin": [0.5, 0.5, 0.5], "normal": [0.2, 0.1, 1]}])"), "hybrid_opaque_slice");
    EXPECT_GT(testing::compareImages(volume, half, 0.0).meanError, 1e-3);
    EXPECT_GT(testing::compareImages(volume, opaque, 0.0).meanError, 1e-3);
}

TEST_F(HybridSurfacesTest, ContextGeometryRendersAsTheReference) {
    const std::filesystem::path glb = std::filesystem::path(::testing::TempDir()) / "hybrid_context_box.glb";
    io::exportBoundaryGlb(mesh::generateMesh("gen:hexbox?nx=1&ny=1&nz=1&sx=0.45&sy=0.45&sz=0.45&perturbation=0"), nullptr,
                          glb);
    const io::RgbaImage half = render(
        polyScene(R"(, "context": [{"path": ")" + glb.string() + R"(", "opacity": 0.4, "color": [0.9, 0.8, 0.2]}])"),
        "hybrid_context_half");
    const io::RgbaImage opaque =
        render(polyScene(R"(, "context": [{"path": ")" + glb.string() + R"(", "shaded": false}])"), "hybrid_context_opaque");
    EXPECT_GT(testing::compareImages(half, opaque, 0.0).meanError, 1e-3);
}

TEST_F(HybridSurfacesTest, OpaqueSliceHidesTheResampledVolumeBehindIt) {
    // Every brick resampled; the camera looks down -z at an opaque slice just inside the
    // box's front face: only the thin layer of volume in front of it adds to its colours.
    const auto scene = [](const std::string& slice, const char* opacity) {
        return std::string(R"({"data": {"path": "gen:hexbox?nx=8&ny=8&nz=8", "field": "temperature"},
          "camera": {"position": [0.5, 0.5, 3], "focal_point": [0.5, 0.5, 0.5], "projection": "orthographic", "parallel_scale": 0.45},
          "transfer_function": {"opacity": )") +
               opacity + R"(, "unit_distance": 0.5},
          "render": {"size": [40, 40], "background": [0.1, 0.1, 0.15], "max_cells_per_brick": 100, "all_resampled": true},
          "slices": [{"origin": [0.5, 0.5, )" + slice + R"(], "normal": [0, 0, 1]}]})";
    };
    const char* visible = "[[0, 0.05], [1, 0.6]]";
    const io::RgbaImage front = render(scene("0.995", visible), "resampled_slice_front", false);
    const io::RgbaImage alone = render(scene("0.995", "[[0, 0], [1, 0]]"), "resampled_slice_alone", false);
    const io::RgbaImage volume = render(scene("-1", visible), "resampled_slice_outside", false);
    EXPECT_LT(testing::compareImages(front, alone, 0.0).maxError, 0.02) << "0.005 of volume in front of the slice";
    EXPECT_GT(testing::compareImages(front, volume, 0.0).meanError, 0.01) << "the volume alone looks different";
}

}  // namespace
}  // namespace facetray::job
