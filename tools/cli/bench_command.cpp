#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <thread>
#include <iostream>

#include "cli/commands.h"
#include "gpu/context.h"
#include "job/timing_report.h"

namespace facetray::cli {

namespace {

struct BenchOptions {
    std::string scene;
    std::string json;
    uint32_t frames = 10;
    uint32_t warmup = 2;
    bool reference = false;
    job::SceneOverrides overrides;
};

// The same frame from the C++ reference on every CPU thread, timed, and how far the GPU
// image is from it.
void addReferenceTiming(const job::Renderer& renderer, const io::RgbaImage& gpuImage, nlohmann::json& report) {
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    io::RgbaImage reference;
    const auto start = std::chrono::steady_clock::now();
    renderer.renderReference(reference, threads);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    double maxError = 0.0, sum = 0.0;
    for (size_t i = 0; i < reference.pixels.size(); ++i) {
        const double e = std::abs(double(reference.pixels[i]) - double(gpuImage.pixels[i]));
        maxError = std::max(maxError, e);
        sum += e;
    }
    report["reference"] = {{"threads", threads},
                           {"frame_ms", ms},
                           {"max_abs_difference", maxError},
                           {"mean_abs_difference", reference.pixels.empty() ? 0.0 : sum / double(reference.pixels.size())}};
}

void runBench(const BenchOptions& options) {
    scene::Scene scene = loadSceneWithOverrides(options.scene, options.overrides);
    gpu::Context context;
    auto renderer = job::makeRenderer(context, scene);
    io::RgbaImage image;
    // Pipelines compile on their first dispatch: those frames are not measured.
    for (uint32_t i = 0; i < options.warmup; ++i) renderer->renderFrame(image, false);
    std::vector<job::FrameReport> frames;
    for (uint32_t i = 0; i < options.frames; ++i) {
        frames.push_back(renderer->renderFrame(image, false));
        std::cerr << "\rframe " << (i + 1) << "/" << options.frames << std::flush;
    }
    std::cerr << "\n";
    if (const std::string warning = job::depthLayerWarning(frames.back(), scene); !warning.empty())
        std::cerr << "facetray: " << warning << "\n";
    nlohmann::json report = job::timingReport(context.deviceName(), image.width, image.height, frames, renderer->memory());
    if (options.reference) addReferenceTiming(*renderer, image, report);
    if (!options.json.empty()) writeJsonFile(options.json, report);
    std::cout << "device " << context.deviceName() << ", " << image.width << "x" << image.height << ", "
              << frames.size() << " frames\n";
    std::cout << std::fixed << std::setprecision(2) << "frame ms  median " << report["frame_ms"]["median"].get<double>()
              << "  min " << report["frame_ms"]["min"].get<double>() << "  max " << report["frame_ms"]["max"].get<double>()
              << "\n";
    if (report.contains("reference"))
        std::cout << "C++ reference (" << report["reference"]["threads"].get<unsigned>() << " threads) "
                  << report["reference"]["frame_ms"].get<double>() << " ms, max difference "
                  << std::setprecision(6) << report["reference"]["max_abs_difference"].get<double>() << std::setprecision(2)
                  << "\n";
    for (const auto& pass : report["passes"])
        std::cout << "  " << std::left << std::setw(24) << pass["name"].get<std::string>() << std::right
                  << " median " << std::setw(9) << pass["gpu_ms"]["median"].get<double>() << " ms  x"
                  << pass["invocations"].get<size_t>() << "\n";
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* bench = app.add_subcommand("bench", "Render a scene repeatedly and report frame and per-pass GPU times");
    bench->add_option("scene", options->scene, "Scene file (JSON)")->required();
    bench->add_option("--frames", options->frames, "Frames to measure")->capture_default_str()->check(CLI::Range(1, 100000));
    bench->add_option("--warmup", options->warmup, "Frames rendered first and not measured")->capture_default_str();
    bench->add_option("--json", options->json, "Write the timing report (JSON) here");
    bench->add_flag("--reference", options->reference,
                    "Also time the same frame from the C++ reference and report the image difference");
    addSceneOverrideOptions(*bench, options->overrides);
    return [options] { runBench(*options); };
}

}  // namespace facetray::cli
