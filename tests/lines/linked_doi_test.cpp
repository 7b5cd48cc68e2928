// The attribute views and the volume renderer see one degree of interest: the feature tree
// of scenes/hotroom_vortical_warm_air.json (warm, slow, vortical air on the hotRoomDual
// OpenFOAM run) evaluated for a line plot's rows and for the volume's cells.
#include <gtest/gtest.h>

#include "job/mesh_source.h"
#include "job/plot_data.h"
#include "job/scene_doi.h"
#include "job/unstructured_renderer.h"
#include "scene/scene.h"
#include "support/gpu_test.h"

namespace facetray::job {
namespace {

class LinkedDoiTest : public testing::GpuTest {};

TEST_F(LinkedDoiTest, LinePlotRowsAtTheRenderedStepCarryTheVolumeDoi) {
    scene::Scene scene = scene::loadScene(std::filesystem::path(FACETRAY_SOURCE_DIR) / "scenes/hotroom_vortical_warm_air.json");
    scene::LinePlotSpec lines;
    lines.axes = {"T", "U_mag"};
    lines.viewCriterion = doi::ViewCriterion{0, {0, 1}};  // the view brushes T and |U|; lambda2 is brushed elsewhere
    scene.lines = lines;
    const PlotData plot = loadPlotData(context(), scene);

    const mesh::Mesh mesh = loadMesh(scene.data.path);
    SceneField field;
    attachDoi(context(), mesh, scene, field);
    const size_t cells = mesh.cellCount;
    ASSERT_EQ(field.cellDoi.size(), cells);
    const std::string* rendered = mesh.fields.findTime(scene.data.time);
    ASSERT_NE(rendered, nullptr);
    const size_t step = size_t(rendered - mesh.fields.timeSteps.data());
    ASSERT_EQ(plot.doi.size(), cells * mesh.fields.timeSteps.size());

    size_t selected = 0, criterionOnly = 0;
    for (size_t c = 0; c < cells; ++c) {
        const lines::DoiTriple& row = plot.doi[step * cells + c];
        ASSERT_EQ(row.set, field.cellDoi[c]) << "cell " << c;  // one feature: doi_s = doi_d = the volume's DOI
        ASSERT_EQ(row.feature, row.set) << "cell " << c;
        ASSERT_GE(row.criterion, row.feature) << "cell " << c;
        selected += row.set > 0.0f;
        criterionOnly += row.criterion > 0.5f && row.feature == 0.0f;
    }
    // The tree selects some cells, and the warm slow air that is not vortical shows as the
    // view's criterion alone.
    EXPECT_GT(selected, 10u);
    EXPECT_LT(selected, cells / 2);
    EXPECT_GT(criterionOnly, 10u);
}

}  // namespace
}  // namespace facetray::job
