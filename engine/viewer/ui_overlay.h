// Dear ImGui in the viewer's window: its GLFW backend takes the window's input (chained in
// front of the viewer's own callbacks), its Vulkan backend draws the widgets in the
// swapchain's render pass over the rendered picture.
#pragma once

#include <vulkan/vulkan.h>

#include "viewer/swapchain.h"

namespace facetray::gpu {
class Context;
}

namespace facetray::viewer {

class Window;

class UiOverlay {
public:
    // After the viewer has set its GLFW callbacks (ImGui calls them after its own).
    UiOverlay(gpu::Context& context, const Window& window, const Swapchain& swapchain);
    ~UiOverlay();
    UiOverlay(const UiOverlay&) = delete;
    UiOverlay& operator=(const UiOverlay&) = delete;

    // Starts a frame of widgets (ImGui:: calls follow), ...
    void beginFrame();
    // ... and ends it: the overlay that draws them, for Swapchain::present.
    Swapchain::Overlay endFrame();

    // The cursor or keyboard is over a widget: the 3D view leaves the event alone.
    bool wantsMouse() const;
    bool wantsKeyboard() const;

private:
    gpu::Context& context_;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
};

}  // namespace facetray::viewer
