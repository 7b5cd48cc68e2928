#include "viewer/viewer.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "job/mesh_source.h"
#include "job/renderer.h"
#include "job/volume_source.h"
#include "viewer/camera_controls.h"
#include "viewer/swapchain.h"
#include "viewer/window.h"

namespace facetray::viewer {

namespace {

gpu::ContextOptions presentingTo(const Window& window) {
    gpu::ContextOptions options = gpu::ContextOptions::fromEnvironment();
    options.presentation = gpu::ContextOptions::Presentation{
        window.requiredInstanceExtensions(), [&window](VkInstance instance) { return window.createSurface(instance); }};
    return options;
}

class Viewer {
public:
    Viewer(scene::Scene scene, const ViewerOptions& options)
        : scene_(std::move(scene)),
          options_(options),
          window_("facetray", scene_.render.width, scene_.render.height),
          context_(presentingTo(window_)),
          swapchain_(context_, window_.framebufferSize()) {
        glfwGetCursorPos(window_.handle(), &cursorX_, &cursorY_);
        glfwSetWindowUserPointer(window_.handle(), this);
        glfwSetCursorPosCallback(window_.handle(), [](GLFWwindow* w, double x, double y) { self(w).onCursor(x, y); });
        glfwSetScrollCallback(window_.handle(), [](GLFWwindow* w, double, double dy) { self(w).onScroll(dy); });
        glfwSetKeyCallback(window_.handle(),
                           [](GLFWwindow* w, int key, int, int action, int) { self(w).onKey(key, action); });
        glfwSetWindowRefreshCallback(window_.handle(), [](GLFWwindow* w) { self(w).presentDue_ = true; });
    }

    uint32_t run() {
        uint32_t framesShown = 0;
        while (!window_.closeRequested()) {
            if (options_.frames == 0 && !rebuildDue_ && !presentDue_) glfwWaitEvents();
            else glfwPollEvents();
            const VkExtent2D size = window_.framebufferSize();
            if (size.width == 0 || size.height == 0) continue;  // minimised
            if (size.width != swapchain_.extent().width || size.height != swapchain_.extent().height) {
                swapchain_.recreate(size);
                rebuildDue_ = true;
            }
            if (rebuildDue_) rebuild();
            if (options_.frames > 0 || renderDue_) {
                renderer_->renderFrame(picture_, false);
                renderDue_ = false;
                presentDue_ = true;
            }
            if (!presentDue_) continue;
            const bool last = options_.frames > 0 && framesShown + 1 == options_.frames;
            const bool capture = last || screenshotDue_;
            io::RgbaImage shown;
            if (!swapchain_.present(picture_, capture ? &shown : nullptr)) {
                swapchain_.recreate(window_.framebufferSize());
                rebuildDue_ = true;
                continue;
            }
            presentDue_ = false;
            ++framesShown;
            if (capture) saveScreenshot(shown);
            if (last) break;
        }
        return context_.validationMessageCount();
    }

private:
    static Viewer& self(GLFWwindow* window) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(window)); }

    // The renderers take the camera, size and time step when they are made, so a change of
    // view makes a new one.
    void rebuild() {
        scene_.render.width = swapchain_.extent().width;
        scene_.render.height = swapchain_.extent().height;
        renderer_.reset();
        renderer_ = job::makeRenderer(context_, scene_);
        rebuildDue_ = false;
        renderDue_ = true;
        updateTitle();
    }

    void updateTitle() {
        std::string title = "facetray: " + (scene_.file.empty() ? std::string("built-in scene") : scene_.file.filename().string());
        if (!scene_.data.time.empty()) title += ", time " + scene_.data.time;
        glfwSetWindowTitle(window_.handle(), title.c_str());
    }

    void onCursor(double x, double y) {
        const float dx = float(x - cursorX_), dy = float(y - cursorY_);
        cursorX_ = x;
        cursorY_ = y;
        if (dx == 0.0f && dy == 0.0f) return;
        GLFWwindow* w = window_.handle();
        const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        const uint32_t height = swapchain_.extent().height;
        if (middle || (left && shift)) pan(scene_.camera, dx, dy, height);
        else if (left) orbit(scene_.camera, dx, dy, height);
        else return;
        rebuildDue_ = true;
    }

    void onScroll(double steps) {
        zoom(scene_.camera, float(std::pow(1.1, steps)));
        rebuildDue_ = true;
    }

    void onKey(int key, int action) {
        if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
        switch (key) {
            case GLFW_KEY_LEFT_BRACKET: stepTime(-1); break;
            case GLFW_KEY_RIGHT_BRACKET: stepTime(+1); break;
            case GLFW_KEY_P:
            case GLFW_KEY_F12:
                screenshotDue_ = true;
                presentDue_ = true;
                break;
            case GLFW_KEY_Q:
            case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE); break;
            default: break;
        }
    }

    // The data's time steps are read on the first step, so a scene that is only looked at
    // loads its mesh once.
    void stepTime(int direction) {
        if (job::isVolumeSource(scene_.data.path) || scene_.lines) return;  // no time steps
        if (timeSteps_.empty()) timeSteps_ = job::loadMesh(scene_.data.path).fields.timeSteps;
        if (timeSteps_.size() < 2) return;
        auto current = std::find(timeSteps_.begin(), timeSteps_.end(), scene_.data.time);
        // A scene without a time step shows the last one (job::loadSceneField).
        long index = current == timeSteps_.end() ? long(timeSteps_.size()) - 1 : long(current - timeSteps_.begin());
        const long next = std::clamp(index + direction, 0L, long(timeSteps_.size()) - 1);
        if (next == index) return;
        scene_.data.time = timeSteps_[size_t(next)];
        rebuildDue_ = true;
    }

    void saveScreenshot(const io::RgbaImage& shown) {
        std::filesystem::path path = options_.screenshot;
        if (path.empty()) path = "facetray-screenshot-" + std::to_string(++screenshots_) + ".png";
        io::writeImage(path, shown);
        screenshotDue_ = false;
        std::cout << "wrote " << std::filesystem::absolute(path).string() << " (" << shown.width << "x" << shown.height
                  << ")\n";
    }

    scene::Scene scene_;
    ViewerOptions options_;
    Window window_;
    gpu::Context context_;
    Swapchain swapchain_;
    std::unique_ptr<job::Renderer> renderer_;
    io::RgbaImage picture_;
    std::vector<std::string> timeSteps_;
    double cursorX_ = 0.0, cursorY_ = 0.0;
    bool rebuildDue_ = true, renderDue_ = false, presentDue_ = false, screenshotDue_ = false;
    uint32_t screenshots_ = 0;
};

}  // namespace

uint32_t runViewer(scene::Scene scene, const ViewerOptions& options) {
    Viewer viewer(std::move(scene), options);
    return viewer.run();
}

}  // namespace facetray::viewer
