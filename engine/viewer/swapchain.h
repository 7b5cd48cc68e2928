// The window's swapchain, and a rendered picture shown in it: the renderer's float image is
// quantised as a PNG stores it (no gamma curve, so the window shows what `facetray render`
// writes), uploaded through a staging buffer and copied into the acquired swapchain image;
// an overlay (the widgets) is then drawn over it in a render pass, and the image presented.
#pragma once

#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/memory.h"
#include "io/image_file.h"

namespace facetray::gpu {
class Context;
}

namespace facetray::viewer {

class Swapchain {
public:
    // The context must present to the window's surface (ContextOptions::presentation).
    Swapchain(gpu::Context& context, VkExtent2D windowSize);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    VkExtent2D extent() const { return extent_; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    // The pass the overlay draws in: the picture loaded, one colour attachment.
    VkRenderPass renderPass() const { return renderPass_; }

    // Records draws into the render pass over the picture.
    using Overlay = std::function<void(VkCommandBuffer)>;

    // Shows `picture` (of the swapchain's extent) with `overlay` (when set) over it. With
    // `shown`, the swapchain image is read back into it: the window's picture, as a
    // screenshot. False when the swapchain no longer fits the window; then recreate it and
    // render again.
    bool present(const io::RgbaImage& picture, io::RgbaImage* shown, const Overlay& overlay = {});

    void recreate(VkExtent2D windowSize);

private:
    void create(VkExtent2D windowSize, VkSwapchainKHR old);
    void createRenderPass();
    void destroyFramebuffers();
    void record(VkCommandBuffer cmd, uint32_t index, bool readBack, const Overlay& overlay) const;

    gpu::Context& context_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkFramebuffer> framebuffers_;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    VkFence acquired_ = VK_NULL_HANDLE;
    gpu::Buffer upload_;    // the picture as 8-bit texels in the swapchain's format
    gpu::Buffer readback_;  // the swapchain image read back for a screenshot
};

}  // namespace facetray::viewer
