// A layout transition of a whole single-level colour image, as storage images and the
// viewer's swapchain images need it.
#pragma once

#include <vulkan/vulkan.h>

namespace facetray::gpu {

void recordImageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                        VkAccessFlags srcAccess, VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                        VkPipelineStageFlags dstStage);

}  // namespace facetray::gpu
