#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "gpu/context.h"
#include "io/image_file.h"
#include "job/default_scene.h"
#include "job/timing_report.h"
#ifdef FACETRAY_MPI
#include "parallel/distributed_render.h"
#endif

namespace facetray::cli {

namespace {

struct RenderOptions {
    std::string scene;  // empty: the built-in default scene
    std::string output = "facetray.png";
    std::string timing;
    std::string dump;
    job::SceneOverrides overrides;
};

// One dumped image as floats: each keeps its channels (four, two or one); unsigned words
// become floats (face IDs stay exact up to 2^24).
void writeDump(const std::filesystem::path& file, const graph::DumpedImage& dump) {
    const size_t texels = size_t(dump.width) * dump.height;
    uint32_t channels = 0;
    bool words = false;
    switch (dump.format) {
        case VK_FORMAT_R32G32B32A32_SFLOAT: channels = 4; break;
        case VK_FORMAT_R32G32_SFLOAT: channels = 2; break;
        case VK_FORMAT_R32_SFLOAT: channels = 1; break;
        case VK_FORMAT_R32G32B32A32_UINT: channels = 4, words = true; break;
        case VK_FORMAT_R32_UINT: channels = 1, words = true; break;
        default: throw std::runtime_error("cannot dump image '" + dump.resource + "': unsupported format");
    }
    std::vector<float> values(texels * channels);
    if (words) {
        const auto* word = reinterpret_cast<const uint32_t*>(dump.texels.data());
        values.assign(word, word + values.size());
    } else {
        std::memcpy(values.data(), dump.texels.data(), values.size() * sizeof(float));
    }
    io::writeExrChannels(file, dump.width, dump.height, channels, values.data());
}

void writeDumps(const std::filesystem::path& directory, const std::vector<graph::DumpedImage>& dumps) {
    std::filesystem::create_directories(directory);
    std::map<std::string, int> seen;  // a pass that runs per brick gets -1, -2, ... after its first run
    for (const auto& dump : dumps) {
        std::string stem = dump.pass + "." + dump.resource;
        int n = seen[stem]++;
        std::string name = n == 0 ? stem : dump.pass + "-" + std::to_string(n) + "." + dump.resource;
        writeDump(directory / (name + ".exr"), dump);
    }
}

scene::Scene loadRenderScene(const RenderOptions& options) {
    io::formatForPath(options.output);  // refuse a bad extension before any work
    scene::Scene scene = options.scene.empty() ? job::defaultScene() : scene::loadScene(options.scene);
    job::applyOverrides(scene, options.overrides);
    return scene;
}

void renderInOneProcess(const RenderOptions& options) {
    scene::Scene scene = loadRenderScene(options);
    gpu::Context context;
    auto renderer = job::makeRenderer(context, scene);
    io::RgbaImage image;
    job::FrameReport frame = renderer->renderFrame(image, !options.dump.empty());
    if (const std::string warning = job::depthLayerWarning(frame, scene); !warning.empty())
        std::cerr << "facetray: " << warning << "\n";
    io::writeImage(options.output, image);
    if (!options.timing.empty())
        writeJsonFile(options.timing, job::timingReport(context.deviceName(), image.width, image.height, {frame},
                                                        renderer->memory()));
    if (!options.dump.empty()) writeDumps(options.dump, frame.dumps);
    std::cout << "wrote " << std::filesystem::absolute(options.output).string() << " (" << image.width << "x"
              << image.height << ", " << frame.frameMs << " ms on " << context.deviceName() << ")\n";
}

#ifdef FACETRAY_MPI
// Every rank renders its part of the mesh; rank 0 writes the composited image and the report.
void renderOnRanks(const parallel::MpiSession& session, const RenderOptions& options) {
    parallel::DistributedFrame frame = parallel::renderDistributed(session, [&] {
        if (!options.dump.empty())
            throw std::runtime_error("--dump writes one process's frame graph; run it without mpirun or with -np 1");
        return loadRenderScene(options);
    });
    if (session.rank() != 0) return;
    io::writeImage(options.output, frame.image);
    if (!options.timing.empty()) writeJsonFile(options.timing, frame.report);
    std::cout << "wrote " << std::filesystem::absolute(options.output).string() << " (" << frame.image.width << "x"
              << frame.image.height << ", " << frame.frameMs << " ms on " << session.size() << " ranks, "
              << frame.device << ")\n";
}
#endif

void runRender(const RenderOptions& options) {
#ifdef FACETRAY_MPI
    if (parallel::launchedByMpi()) {
        parallel::MpiSession session;
        if (session.size() > 1) return renderOnRanks(session, options);
        return renderInOneProcess(options);
    }
#endif
    renderInOneProcess(options);
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* render = app.add_subcommand("render", "Render a scene to an image (.png: 8-bit, .exr: float)");
    render->add_option("scene", options->scene,
                       "Scene file (JSON, see docs/scene-format.md); without one, a built-in scene of a "
                       "generated polyhedral mesh");
    render->add_option("-o,--output", options->output, "Output image: OUT.png or OUT.exr")->capture_default_str();
    render->add_option("--timing", options->timing, "Write the per-pass timing report (JSON) here");
    render->add_option("--dump", options->dump, "Write every image of the frame graph as DIR/<pass>.<resource>.exr");
    addSceneOverrideOptions(*render, options->overrides);
    return [options] { runRender(*options); };
}

}  // namespace facetray::cli
