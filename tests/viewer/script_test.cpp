// `facetray view --script EVENTS.json` under xvfb-run: replayed keys and drags change the
// window's picture as the same change written into the scene does for `facetray render`.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scene/scene.h"
#include "viewer/camera_controls.h"
#include "viewer_run.h"

namespace {

using facetray::testing::CommandResult;
using facetray::testing::runFacetray;
using facetray::testing::runViewer;

const std::string kSize = "96x80";
constexpr uint32_t kHeight = 80;

std::filesystem::path outputDir() { return facetray::testing::viewerOutputDir(); }

std::filesystem::path writeFile(const std::string& name, const nlohmann::json& content) {
    return facetray::testing::writeTestFile(name, content);
}

nlohmann::json readScene(const std::string& name) { return facetray::testing::smallScene(name); }

// scenes/gen_poly.json on a smaller mesh.
std::string genPolyScene() {
    static const std::string path = writeFile("gen_poly_small.json", readScene("gen_poly.json")).string();
    return path;
}

facetray::io::RgbaImage render(const std::string& scene, const std::string& name, const std::string& extra = "") {
    const auto out = outputDir() / (name + ".png");
    CommandResult result = runFacetray("render " + scene + " --size " + kSize + " " + extra + " -o " + out.string());
    EXPECT_EQ(result.status, 0) << result.output;
    return facetray::io::readImage(out);
}

// Runs the script in the viewer without widgets; its screenshots are read back in order, and
// what it printed goes to `log`.
std::vector<facetray::io::RgbaImage> replay(const std::string& scene, const std::string& name, nlohmann::json events,
                                            std::string* log = nullptr) {
    std::vector<std::filesystem::path> shots;
    for (auto& event : events)
        if (event["type"] == "screenshot") {
            shots.push_back(outputDir() / (name + "." + std::to_string(shots.size()) + ".png"));
            std::filesystem::remove(shots.back());
            event["path"] = shots.back().string();
        }
    CommandResult view = runViewer(scene + " --size " + kSize + " --no-widgets --script " +
                                   writeFile(name + ".events.json", events).string());
    EXPECT_EQ(view.status, 0) << view.output;
    EXPECT_EQ(view.output.find("validation"), std::string::npos) << view.output;
    if (log) *log = view.output;
    std::vector<facetray::io::RgbaImage> images;
    for (const auto& shot : shots) images.push_back(facetray::io::readImage(shot));
    return images;
}

// Screenshots are 8-bit: one quantisation step either side.
void expectSame(const std::string& name, const facetray::io::RgbaImage& a, const facetray::io::RgbaImage& b) {
    facetray::testing::expectImagesMatch(name, a, b, 1.5 / 255.0, 0.05 / 255.0);
}

size_t pixelsDiffering(const facetray::io::RgbaImage& a, const facetray::io::RgbaImage& b) {
    return facetray::testing::compareImages(a, b, 4.0 / 255.0).pixelsOver;
}

TEST(ViewerScript, BracketStepsToThePreviousTimeStep) {
    // gen:poly has time steps 0 to 3 and shows the last one. A range the scene gives stays
    // over the time steps, in the viewer as in `render --time`.
    nlohmann::json fixedRange = readScene("gen_poly.json");
    fixedRange["transfer_function"]["range"] = {300.0, 311.0};
    const std::string scene = writeFile("gen_poly_range.json", fixedRange).string();
    const auto shots = replay(scene, "time_step",
                              {{{"type", "screenshot"}}, {{"type", "key"}, {"key", "["}}, {{"type", "screenshot"}}});
    ASSERT_EQ(shots.size(), 2u);
    expectSame("script_time_3", shots[0], render(scene, "time_3", "--time 3"));
    expectSame("script_time_2", shots[1], render(scene, "time_2", "--time 2"));
    EXPECT_GT(pixelsDiffering(shots[0], shots[1]), 50u) << "the time steps must differ, or this proves nothing";
}

TEST(ViewerScript, BracketRefitsARangeTheSceneLeftOpen) {
    // Without a range in the scene each time step takes its own, as `render --time` does.
    const auto shots = replay(genPolyScene(), "time_step_refit", {{{"type", "key"}, {"key", "["}}, {{"type", "screenshot"}}});
    ASSERT_EQ(shots.size(), 1u);
    expectSame("script_time_2_refit", shots[0], render(genPolyScene(), "time_2_refit", "--time 2"));
}

// genPolyScene() with its camera orbited as a drag by (dx, dy) pixels orbits it.
nlohmann::json orbitedScene(float dx, float dy) {
    facetray::scene::Scene scene = facetray::scene::loadScene(genPolyScene());
    facetray::viewer::orbit(scene.camera, dx, dy, kHeight);
    nlohmann::json moved = readScene("gen_poly.json");
    moved["camera"]["position"] = {scene.camera.position.x, scene.camera.position.y, scene.camera.position.z};
    moved["camera"]["up"] = {scene.camera.view_up.x, scene.camera.view_up.y, scene.camera.view_up.z};
    return moved;
}

TEST(ViewerScript, DragOrbitsAsTheCameraControlsDo) {
    const nlohmann::json drag = {{"type", "mouse_drag"}, {"from", {30, 40}}, {"to", {55, 34}}};
    const auto shots = replay(genPolyScene(), "orbit", {drag, {{"type", "wait_frames"}, {"n", 2}}, {{"type", "screenshot"}}});
    ASSERT_EQ(shots.size(), 1u);

    // The same orbit applied to the scene's camera, written into a scene file.
    const facetray::io::RgbaImage expected = render(writeFile("orbited.json", orbitedScene(25.0f, -6.0f)).string(), "orbited");
    expectSame("script_orbit", shots[0], expected);
    EXPECT_GT(pixelsDiffering(shots[0], render(genPolyScene(), "not_orbited")), 50u);
}

// While the mouse moves the window shows render.quality low (the same renderer at half the
// resolution); once it rests, the full-quality picture.
TEST(ViewerScript, MovingShowsLowQualityUntilTheMouseRests) {
    const nlohmann::json drag = {{"type", "mouse_drag"}, {"from", {30, 40}}, {"to", {55, 34}}, {"rest", false}};
    const auto shots = replay(genPolyScene(), "moving",
                              {drag, {{"type", "screenshot"}}, {{"type", "rest"}}, {{"type", "screenshot"}}});
    ASSERT_EQ(shots.size(), 2u);
    nlohmann::json low = orbitedScene(25.0f, -6.0f);
    low["render"]["quality"] = "low";
    expectSame("script_moving_low", shots[0], render(writeFile("orbited_low.json", low).string(), "orbited_low"));
    expectSame("script_rested_high", shots[1],
               render(writeFile("orbited.json", orbitedScene(25.0f, -6.0f)).string(), "orbited"));
    EXPECT_GT(pixelsDiffering(shots[0], shots[1]), 50u) << "the two qualities must differ, or this proves nothing";
}

// The renderer is built on a worker thread while the window keeps showing progress (with the
// widgets' progress window), without validation messages.
TEST(ViewerScript, BuildingShowsProgress) {
    nlohmann::json larger = readScene("gen_poly.json");
    larger["data"]["path"] = "gen:poly?cells=20000";  // takes a second or more to generate and brick
    const auto events = writeFile("progress.events.json", {{{"type", "wait_frames"}, {"n", 1}}});
    CommandResult view = runViewer(writeFile("gen_poly_20k.json", larger).string() + " --size " + kSize + " --script " +
                                   events.string());
    ASSERT_EQ(view.status, 0) << view.output;
    EXPECT_EQ(view.output.find("validation"), std::string::npos) << view.output;
    const std::string logged = "progress frames shown meanwhile";
    const size_t at = view.output.find(logged);
    ASSERT_NE(at, std::string::npos) << view.output;
    const size_t comma = view.output.rfind(", ", at);
    ASSERT_NE(comma, std::string::npos);
    EXPECT_GE(std::stoi(view.output.substr(comma + 2)), 1) << view.output;
}

// A scripted drag along a parallel-coordinates axis brushes it; the viewer logs the brush it
// applied, and the same brush written into the scene file renders the same picture (both views).
TEST(ViewerScript, BrushInParallelCoordinatesAsInTheSceneFile) {
    const std::string scene = writeFile("gen_poly_views_small.json", readScene("gen_poly_views.json")).string();
    // The second view starts at x = 96; its first axis lies at its margin (16), the plot from
    // y = 16 (top) to 64: the drag covers the middle half of the axis.
    const nlohmann::json drag = {{"type", "mouse_drag"}, {"from", {96 + 17, 52}}, {"to", {96 + 17, 28}}};
    nlohmann::json events = {{{"type", "screenshot"}}, drag, {{"type", "screenshot"}}};
    std::vector<std::filesystem::path> shots;
    for (auto& event : events)
        if (event["type"] == "screenshot") {
            shots.push_back(outputDir() / ("brush." + std::to_string(shots.size()) + ".png"));
            event["path"] = shots.back().string();
        }
    CommandResult view = runViewer(scene + " --size " + kSize + " --no-widgets --script " +
                                   writeFile("brush.events.json", events).string());
    ASSERT_EQ(view.status, 0) << view.output;
    EXPECT_EQ(view.output.find("validation"), std::string::npos) << view.output;

    // "brush views[1]: pressure in [lo, hi] (feature 0)"
    const std::string logged = "brush views[1]: pressure in [";
    const size_t at = view.output.find(logged);
    ASSERT_NE(at, std::string::npos) << view.output;
    float lo = 0.0f, hi = 0.0f;
    ASSERT_EQ(std::sscanf(view.output.c_str() + at + logged.size(), "%f, %f", &lo, &hi), 2) << view.output;
    // The axis range is [99995, 100055] in the scene: the middle half is [100010, 100040].
    EXPECT_NEAR(lo, 100010.0f, 0.05f);
    EXPECT_NEAR(hi, 100040.0f, 0.05f);

    nlohmann::json brushed = readScene("gen_poly_views.json");
    brushed["views"][1]["lines"]["brushes"] = {{{"axis", "pressure"}, {"inner", {lo, hi}}}};
    const facetray::io::RgbaImage expected = render(writeFile("brushed.json", brushed).string(), "brushed");
    const facetray::io::RgbaImage before = facetray::io::readImage(shots[0]);
    const facetray::io::RgbaImage after = facetray::io::readImage(shots[1]);
    expectSame("script_brush", after, expected);
    EXPECT_GT(pixelsDiffering(before, after), 200u) << "the brush must change the picture";
    // The volume view (left) changes too: the DOI is linked.
    facetray::io::RgbaImage beforeVolume = before, afterVolume = after;
    for (auto* image : {&beforeVolume, &afterVolume})
        for (uint32_t y = 0; y < image->height; ++y)
            for (uint32_t x = 96; x < image->width; ++x)
                for (int c = 0; c < 4; ++c) image->pixels[(size_t(y) * image->width + x) * 4 + c] = 0.0f;
    EXPECT_GT(pixelsDiffering(beforeVolume, afterVolume), 100u) << "the volume view must show the brush";
}

// The left kSize of the window: the volume view.
facetray::io::RgbaImage volumeView(const facetray::io::RgbaImage& window) {
    facetray::io::RgbaImage volume{96, window.height, {}};
    for (uint32_t y = 0; y < window.height; ++y) {
        const auto row = window.pixels.begin() + std::ptrdiff_t(size_t(y) * window.width * 4);
        volume.pixels.insert(volume.pixels.end(), row, row + 96 * 4);
    }
    return volume;
}

// A time series and a phase space beside the volume, each view 96 x 80 with an 8-pixel
// margin: the plot spans x 8..88 and y 8..72 of a view. gen:poly has time steps 0 to 3, at
// x = 8, 34.7, 61.3 and 88 of the time series.
nlohmann::json seriesAndPhaseScene() {
    nlohmann::json scene = readScene("gen_poly_views.json");
    const nlohmann::json pressure = {{"column", "pressure"}, {"range", {99995, 100055}}};
    const nlohmann::json velocity = {{"column", "velocity_mag"}, {"range", {0, 1.5}}};
    nlohmann::json plot = scene["views"][1]["lines"];
    plot.erase("time_steps");  // every time step
    plot["margin"] = 8;
    plot["bins"] = 32;
    plot["diffusion"] = {{"iterations", 8}};
    plot["noise_levels"] = 1;
    nlohmann::json series = plot, phase = plot;
    series["view"] = "time_series";
    series["axes"] = {pressure};
    phase["view"] = "phase_space";
    phase["axes"] = {pressure, velocity};
    scene["views"] = {"volume", {{"lines", series}}, {{"lines", phase}}};
    return scene;
}

// Scripted brushes in a time series (binary, then smooth with Ctrl) and in a phase space render
// as the same brushes written into the scene file do; right clicks remove them again.
TEST(ViewerScript, TimeSeriesPhaseSpaceAndSmoothBrushesAsInTheSceneFile) {
    const nlohmann::json plain = seriesAndPhaseScene();
    const std::string scene = writeFile("series_phase.json", plain).string();
    const nlohmann::json shot = {{"type", "screenshot"}};
    // Time series (x from 96): a rectangle over steps 2 and 3, y 24..56 (a quarter to three
    // quarters of the pressure range); then with Ctrl over the whole height. Phase space (x
    // from 192): pressure a quarter to three quarters, velocity_mag the same.
    const nlohmann::json events = {
        shot,
        {{"type", "mouse_drag"}, {"from", {96 + 50, 24}}, {"to", {96 + 92, 56}}},
        shot,
        {{"type", "mouse_drag"}, {"from", {96 + 50, 8}}, {"to", {96 + 92, 72}}, {"ctrl", true}},
        shot,
        {{"type", "mouse_drag"}, {"from", {192 + 28, 24}}, {"to", {192 + 68, 56}}},
        shot,
        {{"type", "mouse_click"}, {"at", {96 + 40, 40}}, {"button", "right"}},
        {{"type", "mouse_click"}, {"at", {192 + 40, 40}}, {"button", "right"}},
        shot};
    std::string log;
    const auto shots = replay(scene, "series_phase", events, &log);
    ASSERT_EQ(shots.size(), 5u);
    for (const char* line : {"brush views[1]: pressure at time 2 in [100010, 100040] (feature 0); "
                             "views[1]: pressure at time 3 in [100010, 100040] (feature 0)",
                             "brush views[1]: pressure at time 2 in [100010, 100040] outer [99995, 100055] (feature 0)",
                             "brush views[2]: pressure in [100010, 100040] (feature 1); "
                             "views[2]: velocity_mag in [0.375, 1.125] (feature 1)",
                             "left the tree",
                             // Feature 0 went first: the phase space's feature 1 became feature 0.
                             "unbrush views[2]: velocity_mag in [0.375, 1.125] (feature 0)"})
        EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;

    // The same brushes in the scene file: timestep criteria the time series owns, a rectangle
    // of the phase space.
    auto atStep = [](const char* time, bool smooth) {
        nlohmann::json c = {{"field", "pressure"}, {"time", time}, {"inner", {100010, 100040}}};
        if (smooth) c["outer"] = {99995, 100055};
        return c;
    };
    auto withSeriesBrush = [&](bool smooth) {
        nlohmann::json s = plain;
        s["doi"] = {{"features", {{{"criteria", {atStep("2", smooth), atStep("3", smooth)}}}}}};
        s["views"][1]["lines"]["view_criterion"] = {{"feature", 0}};
        return s;
    };
    nlohmann::json both = withSeriesBrush(true);
    both["views"][2]["lines"]["brushes"] = {
        {{"feature", 1}, {"x", {{"inner", {100010, 100040}}}}, {"y", {{"inner", {0.375, 1.125}}}}}};
    const auto binary = render(writeFile("series_binary.json", withSeriesBrush(false)).string(), "series_binary");
    const auto smooth = render(writeFile("series_smooth.json", withSeriesBrush(true)).string(), "series_smooth");
    const auto phase = render(writeFile("series_phase_brushed.json", both).string(), "series_phase_brushed");
    expectSame("script_series_plain", shots[0], render(scene, "series_plain"));
    expectSame("script_series_binary", shots[1], binary);
    expectSame("script_series_smooth", shots[2], smooth);
    expectSame("script_series_phase", shots[3], phase);
    expectSame("script_series_removed", shots[4], shots[0]);
    // Each step changes the volume view, or the comparisons prove nothing.
    EXPECT_GT(pixelsDiffering(volumeView(shots[0]), volumeView(shots[1])), 50u) << "the brush must show in the volume";
    EXPECT_GT(pixelsDiffering(volumeView(shots[1]), volumeView(shots[2])), 50u) << "the outer interval must show";
    EXPECT_GT(pixelsDiffering(shots[2], shots[3]), 50u) << "the phase-space brush must show";
}

// A table has no named time steps: a time series of one is shown (widgets included) and a drag
// in it says why it brushes nothing.
TEST(ViewerScript, ATimeSeriesOfATableSaysWhyItIsNotBrushed) {
    const nlohmann::json table = {
        {"data", {{"path", "gen:filter?cells=500&steps=4"}}},
        {"views", {{{"lines", {{"view", "time_series"}, {"axes", {{{"column", "soot"}, {"range", {0, 1}}}}}, {"bins", 16},
                               {"diffusion", {{"iterations", 4}}}, {"noise_levels", 1}}}}}},
        {"render", {{"size", {64, 64}}}}};
    const auto events = writeFile("table_series.events.json",
                                  {{{"type", "mouse_drag"}, {"from", {20, 20}}, {"to", {50, 40}}}, {{"type", "wait_frames"}}});
    CommandResult view = runViewer(writeFile("table_series.json", table).string() + " --script " + events.string());
    EXPECT_EQ(view.status, 0) << view.output;
    EXPECT_NE(view.output.find("views[0]: brushing a time series needs the names of the data's time steps"), std::string::npos)
        << view.output;
}

TEST(ViewerScript, ABadEventNamesItsIndex) {
    const auto events = writeFile("bad.events.json", {{{"type", "key"}, {"key", "]"}}, {{"type", "jump"}}});
    CommandResult view = runViewer(genPolyScene() + " --script " + events.string());
    EXPECT_EQ(view.status, 1) << view.output;
    EXPECT_NE(view.output.find("event 1: unknown event type 'jump'"), std::string::npos) << view.output;
}

}  // namespace
