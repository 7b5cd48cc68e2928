#include "viewer/swapchain.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "gpu/context.h"
#include "gpu/image_barrier.h"
#include "gpu/queue_lock.h"

namespace facetray::viewer {

namespace {

// 8-bit UNORM formats only: an sRGB format would apply a gamma curve the PNG does not have.
VkSurfaceFormatKHR chooseFormat(VkPhysicalDevice physical, VkSurfaceKHR surface) {
    uint32_t count = 0;
    gpu::check(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, nullptr),
               "vkGetPhysicalDeviceSurfaceFormatsKHR");
    std::vector<VkSurfaceFormatKHR> formats(count);
    gpu::check(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, formats.data()),
               "vkGetPhysicalDeviceSurfaceFormatsKHR");
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& format : formats)
            if (format.format == wanted) return format;
    throw std::runtime_error("the window offers no 8-bit UNORM swapchain format (B8G8R8A8 or R8G8B8A8)");
}

VkCompositeAlphaFlagBitsKHR chooseCompositeAlpha(VkCompositeAlphaFlagsKHR supported) {
    for (VkCompositeAlphaFlagBitsKHR mode : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                                             VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                             VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (supported & mode) return mode;
    return VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
}

}  // namespace

Swapchain::Swapchain(gpu::Context& context, VkExtent2D windowSize) : context_(context) {
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    gpu::check(vkCreateFence(context_.device(), &fenceInfo, nullptr, &acquired_), "vkCreateFence");
    create(windowSize, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device());
    destroyFramebuffers();
    vkDestroyRenderPass(context_.device(), renderPass_, nullptr);
    vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
    vkDestroyFence(context_.device(), acquired_, nullptr);
}

void Swapchain::recreate(VkExtent2D windowSize) {
    {
        const std::lock_guard<std::mutex> lock(gpu::queueMutex());  // a renderer may be uploading
        gpu::check(vkDeviceWaitIdle(context_.device()), "vkDeviceWaitIdle");
    }
    VkSwapchainKHR old = swapchain_;
    destroyFramebuffers();
    create(windowSize, old);
    vkDestroySwapchainKHR(context_.device(), old, nullptr);
}

void Swapchain::create(VkExtent2D windowSize, VkSwapchainKHR old) {
    VkPhysicalDevice physical = context_.physicalDevice();
    VkSurfaceKHR surface = context_.surface();
    VkSurfaceCapabilitiesKHR caps;
    gpu::check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface, &caps),
               "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if ((caps.supportedUsageFlags & usage) != usage)
        throw std::runtime_error("the window's swapchain images cannot be copied to and from and drawn into "
                                 "(transfer and colour attachment usage)");
    const VkSurfaceFormatKHR format = chooseFormat(physical, surface);

    if (caps.currentExtent.width != UINT32_MAX) {
        extent_ = caps.currentExtent;
    } else {
        extent_.width = std::clamp(windowSize.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent_.height = std::clamp(windowSize.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount != 0) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = imageCount;
    info.imageFormat = format.format;
    info.imageColorSpace = format.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = chooseCompositeAlpha(caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // every implementation has it
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    gpu::check(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &swapchain_), "vkCreateSwapchainKHR");
    if (renderPass_ != VK_NULL_HANDLE && format.format != format_)
        throw std::runtime_error("the window changed its swapchain format");
    format_ = format.format;
    if (renderPass_ == VK_NULL_HANDLE) createRenderPass();

    uint32_t count = 0;
    gpu::check(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr), "vkGetSwapchainImagesKHR");
    images_.resize(count);
    gpu::check(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data()), "vkGetSwapchainImagesKHR");

    for (VkImage image : images_) {
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format_;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        gpu::check(vkCreateImageView(context_.device(), &viewInfo, nullptr, &view), "vkCreateImageView");
        views_.push_back(view);
        VkFramebufferCreateInfo fbInfo{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fbInfo.renderPass = renderPass_;
        fbInfo.attachmentCount = 1;
        fbInfo.pAttachments = &view;
        fbInfo.width = extent_.width;
        fbInfo.height = extent_.height;
        fbInfo.layers = 1;
        VkFramebuffer framebuffer = VK_NULL_HANDLE;
        gpu::check(vkCreateFramebuffer(context_.device(), &fbInfo, nullptr, &framebuffer), "vkCreateFramebuffer");
        framebuffers_.push_back(framebuffer);
    }

    const VkDeviceSize bytes = VkDeviceSize(extent_.width) * extent_.height * 4;
    upload_ = gpu::Buffer(context_, bytes);
    readback_ = gpu::Buffer(context_, bytes);
}

// The picture is copied in first (transfer), the pass loads it, and the image leaves the
// pass ready to be read back (transfer) before it is presented.
void Swapchain::createRenderPass() {
    VkAttachmentDescription attachment{};
    attachment.format = format_;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colour;
    const VkSubpassDependency dependencies[2] = {
        {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
         VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, 0},
        {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
         VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT, 0}};
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &attachment;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    gpu::check(vkCreateRenderPass(context_.device(), &info, nullptr, &renderPass_), "vkCreateRenderPass");
}

void Swapchain::destroyFramebuffers() {
    for (VkFramebuffer framebuffer : framebuffers_) vkDestroyFramebuffer(context_.device(), framebuffer, nullptr);
    for (VkImageView view : views_) vkDestroyImageView(context_.device(), view, nullptr);
    framebuffers_.clear();
    views_.clear();
}

void Swapchain::record(VkCommandBuffer cmd, uint32_t index, bool readBack, const Overlay& overlay) const {
    const VkImage image = images_[index];
    // The previous contents are not needed: every frame overwrites the whole image.
    gpu::recordImageBarrier(cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                            VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                            VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyBufferToImage(cmd, upload_.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = framebuffers_[index];
    begin.renderArea = {{0, 0}, extent_};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    if (overlay) overlay(cmd);
    vkCmdEndRenderPass(cmd);

    if (readBack) {
        vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1, &region);
        VkBufferMemoryBarrier toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
        toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        toHost.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost.buffer = readback_.handle();
        toHost.size = VK_WHOLE_SIZE;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                             &toHost, 0, nullptr);
    }
    gpu::recordImageBarrier(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, 0, 0,
                            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

bool Swapchain::present(const io::RgbaImage& picture, io::RgbaImage* shown, const Overlay& overlay) {
    if (picture.width != extent_.width || picture.height != extent_.height)
        throw std::logic_error("the picture does not have the swapchain's size");
    VkDevice device = context_.device();
    uint32_t index = 0;
    // A fence rather than a semaphore: the copy below is submitted only once the image is
    // free, and it has finished (submitAndWait) before the image is presented.
    const VkResult acquired = vkAcquireNextImageKHR(device, swapchain_, UINT64_MAX, VK_NULL_HANDLE, acquired_, &index);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return false;
    if (acquired != VK_SUBOPTIMAL_KHR) gpu::check(acquired, "vkAcquireNextImageKHR");
    gpu::check(vkWaitForFences(device, 1, &acquired_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    gpu::check(vkResetFences(device, 1, &acquired_), "vkResetFences");

    const bool bgra = format_ == VK_FORMAT_B8G8R8A8_UNORM;
    std::vector<uint8_t> texels(picture.pixels.size());
    for (size_t p = 0; p < texels.size(); p += 4) {
        const float* rgba = &picture.pixels[p];
        texels[p + 0] = io::quantise(rgba[bgra ? 2 : 0]);
        texels[p + 1] = io::quantise(rgba[1]);
        texels[p + 2] = io::quantise(rgba[bgra ? 0 : 2]);
        texels[p + 3] = 255;  // composited over the background: opaque, as the PNG
    }
    upload_.upload(texels.data(), texels.size());
    context_.submitAndWait([&](VkCommandBuffer cmd) { record(cmd, index, shown != nullptr, overlay); });

    if (shown) {
        readback_.download(texels.data(), texels.size());
        *shown = io::RgbaImage{extent_.width, extent_.height, std::vector<float>(texels.size())};
        for (size_t p = 0; p < texels.size(); p += 4) {
            shown->pixels[p + 0] = texels[p + (bgra ? 2 : 0)] / 255.0f;
            shown->pixels[p + 1] = texels[p + 1] / 255.0f;
            shown->pixels[p + 2] = texels[p + (bgra ? 0 : 2)] / 255.0f;
            shown->pixels[p + 3] = 1.0f;
        }
    }

    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &index;
    const VkResult presented = [&] {
        const std::lock_guard<std::mutex> lock(gpu::queueMutex());
        return vkQueuePresentKHR(context_.queue(), &info);
    }();
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) return false;
    gpu::check(presented, "vkQueuePresentKHR");
    return acquired != VK_SUBOPTIMAL_KHR;
}

}  // namespace facetray::viewer
