#include "job/view_layout_renderer.h"

#include <algorithm>
#include <stdexcept>

namespace facetray::job {

scene::Scene viewScene(const scene::Scene& scene, size_t index) {
    scene::Scene single = scene;
    single.views.clear();
    single.lines = scene.views.at(index);
    return single;
}

void placeView(io::RgbaImage& image, const io::RgbaImage& view, uint32_t x) {
    if (view.height != image.height || x + view.width > image.width)
        throw std::logic_error("placeView: the view does not fit the layout");
    for (uint32_t row = 0; row < view.height; ++row)
        std::copy_n(view.pixels.begin() + size_t(row) * view.width * 4, size_t(view.width) * 4,
                    image.pixels.begin() + (size_t(row) * image.width + x) * 4);
}

ViewLayoutRenderer::ViewLayoutRenderer(gpu::Context& context, scene::Scene& scene) {
    for (size_t i = 0; i < scene.views.size(); ++i) {
        scenes_.push_back(std::make_unique<scene::Scene>(viewScene(scene, i)));
        views_.push_back(makeRenderer(context, *scenes_.back()));
    }
    for (const auto& view : scenes_)
        if (!view->lines) {
            scene.camera = view->camera;
            scene.cameraGiven = view->cameraGiven;
            scene.reframeCamera = view->reframeCamera;
            scene.transfer = view->transfer;
            scene.transferRangeGiven = view->transferRangeGiven;
        }
}

namespace {

// The views' images side by side, `render` filling one view's image.
template <typename Render>
void layOut(size_t views, io::RgbaImage& image, Render&& render) {
    std::vector<io::RgbaImage> images(views);
    for (size_t i = 0; i < views; ++i) render(i, images[i]);
    image.width = 0;
    image.height = images.empty() ? 0 : images[0].height;
    for (const io::RgbaImage& view : images) image.width += view.width;
    image.pixels.assign(size_t(image.width) * image.height * 4, 0.0f);
    uint32_t x = 0;
    for (const io::RgbaImage& view : images) {
        placeView(image, view, x);
        x += view.width;
    }
}

}  // namespace

FrameReport ViewLayoutRenderer::renderFrame(io::RgbaImage& image, bool dumpImages) {
    FrameReport report;
    layOut(views_.size(), image, [&](size_t i, io::RgbaImage& view) {
        FrameReport frame = views_[i]->renderFrame(view, dumpImages);
        // Pass names get their view's index, so that timings and dumps stay apart.
        const std::string prefix = "view" + std::to_string(i) + "_";
        report.frameMs += frame.frameMs;
        for (graph::PassTiming& pass : frame.passes) report.passes.push_back({prefix + pass.name, pass.gpuMs});
        for (graph::DumpedImage& dump : frame.dumps) {
            dump.pass = prefix + dump.pass;
            report.dumps.push_back(std::move(dump));
        }
    });
    return report;
}

void ViewLayoutRenderer::renderReference(io::RgbaImage& image, unsigned threads) const {
    layOut(views_.size(), image, [&](size_t i, io::RgbaImage& view) { views_[i]->renderReference(view, threads); });
}

void ViewLayoutRenderer::setCamera(const scene::Camera& camera) {
    for (size_t i = 0; i < views_.size(); ++i) {
        scenes_[i]->camera = camera;
        views_[i]->setCamera(camera);
    }
}

void ViewLayoutRenderer::setOptics(const scene::Scene& scene) {
    for (size_t i = 0; i < views_.size(); ++i) {
        copyOptics(scene, *scenes_[i]);
        views_[i]->setOptics(*scenes_[i]);
    }
}

const mesh::FieldCatalog* ViewLayoutRenderer::meshFields() const {
    for (const std::unique_ptr<Renderer>& view : views_)
        if (const mesh::FieldCatalog* fields = view->meshFields()) return fields;
    return nullptr;
}

MemoryReport ViewLayoutRenderer::memory() const {
    MemoryReport total;
    for (const auto& view : views_) {
        const MemoryReport m = view->memory();
        total.budgetBytes = std::max(total.budgetBytes, m.budgetBytes);
        total.residentBytes += m.residentBytes;
        total.bricks.unstructured += m.bricks.unstructured;
        total.bricks.structured += m.bricks.structured;
        total.bricks.empty += m.bricks.empty;
    }
    return total;
}

}  // namespace facetray::job
