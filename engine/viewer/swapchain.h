// The window's swapchain, and a rendered picture shown in it: the renderer's float image is
// quantised as a PNG stores it (no gamma curve, so the window shows what `facetray render`
// writes), uploaded through a staging buffer and copied into the acquired swapchain image,
// which is then presented.
#pragma once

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

    // Shows `picture` (of the swapchain's extent). With `shown`, the swapchain image is read
    // back into it after the copy: the window's picture, as a screenshot. False when the
    // swapchain no longer fits the window; then recreate it and render again.
    bool present(const io::RgbaImage& picture, io::RgbaImage* shown);

    void recreate(VkExtent2D windowSize);

private:
    void create(VkExtent2D windowSize, VkSwapchainKHR old);
    void recordCopy(VkCommandBuffer cmd, VkImage image, bool readBack) const;

    gpu::Context& context_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    std::vector<VkImage> images_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    VkFence acquired_ = VK_NULL_HANDLE;
    gpu::Buffer upload_;    // the picture as 8-bit texels in the swapchain's format
    gpu::Buffer readback_;  // the swapchain image read back for a screenshot
};

}  // namespace facetray::viewer
