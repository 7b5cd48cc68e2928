#include "gpu/memory.h"

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "gpu/context.h"
#include "gpu/image_barrier.h"

namespace facetray::gpu {

namespace {

std::atomic<VkDeviceSize> g_current{0};
std::atomic<VkDeviceSize> g_peak{0};

void countAllocation(VkDeviceSize bytes) {
    VkDeviceSize now = g_current.fetch_add(bytes) + bytes;
    VkDeviceSize peak = g_peak.load();
    while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
    }
}

void countRelease(VkDeviceSize bytes) { g_current.fetch_sub(bytes); }

struct Allocation {
    VkDeviceMemory memory;
    bool hostVisible;
};

Allocation allocate(Context& context, const VkMemoryRequirements& requirements) {
    uint32_t type = context.findMemoryType(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkMemoryPropertyFlags flags = context.memoryProperties().memoryTypes[type].propertyFlags;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = type;
    VkDeviceMemory memory;
    check(vkAllocateMemory(context.device(), &info, nullptr, &memory), "vkAllocateMemory");
    countAllocation(requirements.size);
    constexpr VkMemoryPropertyFlags mappable = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    return {memory, (flags & mappable) == mappable};
}

}  // namespace

VkDeviceSize AllocationCounter::current() { return g_current.load(); }
VkDeviceSize AllocationCounter::peak() { return g_peak.load(); }
void AllocationCounter::resetPeak() { g_peak.store(g_current.load()); }

uint32_t bytesPerTexel(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R32G32B32A32_SFLOAT:
        case VK_FORMAT_R32G32B32A32_UINT: return 16;
        case VK_FORMAT_R32G32_SFLOAT:
        case VK_FORMAT_R32G32_UINT: return 8;
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R32_UINT:
        case VK_FORMAT_R32_SINT:
        case VK_FORMAT_R8G8B8A8_UNORM: return 4;
        default: throw std::invalid_argument("unsupported image format");
    }
}

// ---- Buffer ----

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage) : context_(&context), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size == 0 ? 4 : size;  // Vulkan forbids empty buffers; an empty one still binds.
    info.usage = usage | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                 VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vkCreateBuffer(context.device(), &info, nullptr, &buffer_), "vkCreateBuffer");
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(context.device(), buffer_, &requirements);
    try {
        Allocation a = allocate(context, requirements);
        memory_ = a.memory;
        hostVisible_ = a.hostVisible;
    } catch (...) {
        vkDestroyBuffer(context.device(), buffer_, nullptr);
        buffer_ = VK_NULL_HANDLE;
        throw;
    }
    check(vkBindBufferMemory(context.device(), buffer_, memory_, 0), "vkBindBufferMemory");
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& other) noexcept { *this = std::move(other); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        size_ = std::exchange(other.size_, 0);
        hostVisible_ = other.hostVisible_;
    }
    return *this;
}

void Buffer::release() {
    if (!buffer_) return;
    if (context_->lost()) {  // the device may still use it: left to the process's exit
        buffer_ = VK_NULL_HANDLE;
        memory_ = VK_NULL_HANDLE;
        return;
    }
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(context_->device(), buffer_, &requirements);
    vkDestroyBuffer(context_->device(), buffer_, nullptr);
    vkFreeMemory(context_->device(), memory_, nullptr);
    countRelease(requirements.size);
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

void Buffer::upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
    if (bytes == 0) return;
    if (offset + bytes > size_) throw std::out_of_range("buffer upload past the end of the buffer");
    if (hostVisible_) {
        void* mapped;
        check(vkMapMemory(context_->device(), memory_, offset, bytes, 0, &mapped), "vkMapMemory");
        std::memcpy(mapped, data, bytes);
        vkUnmapMemory(context_->device(), memory_);
        return;
    }
    Buffer staging(*context_, bytes);
    staging.upload(data, bytes);
    context_->submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, offset, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), buffer_, 1, &region);
    });
}

void Buffer::download(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
    if (bytes == 0) return;
    if (offset + bytes > size_) throw std::out_of_range("buffer download past the end of the buffer");
    if (hostVisible_) {
        void* mapped;
        check(vkMapMemory(context_->device(), memory_, offset, bytes, 0, &mapped), "vkMapMemory");
        std::memcpy(data, mapped, bytes);
        vkUnmapMemory(context_->device(), memory_);
        return;
    }
    Buffer staging(*context_, bytes);
    context_->submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{offset, 0, bytes};
        vkCmdCopyBuffer(cmd, buffer_, staging.handle(), 1, &region);
    });
    staging.download(data, bytes);
}

// ---- Image ----

Image::Image(Context& context, uint32_t width, uint32_t height, VkFormat format)
    : context_(&context), width_(width), height_(height), format_(format) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    check(vkCreateImage(context.device(), &info, nullptr, &image_), "vkCreateImage");
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(context.device(), image_, &requirements);
    try {
        memory_ = allocate(context, requirements).memory;
    } catch (...) {
        vkDestroyImage(context.device(), image_, nullptr);
        image_ = VK_NULL_HANDLE;
        throw;
    }
    check(vkBindImageMemory(context.device(), image_, memory_, 0), "vkBindImageMemory");

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image_;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    check(vkCreateImageView(context.device(), &viewInfo, nullptr, &view_), "vkCreateImageView");

    // Images live in GENERAL layout for their whole life: compute passes read and write them.
    context.submitAndWait([&](VkCommandBuffer cmd) {
        recordImageBarrier(cmd, image_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, 0,
                           VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
                           VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT);
    });
}


Image::~Image() { release(); }

Image::Image(Image&& other) noexcept { *this = std::move(other); }

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        width_ = other.width_;
        height_ = other.height_;
        format_ = other.format_;
    }
    return *this;
}

void Image::release() {
    if (!image_) return;
    if (context_->lost()) {  // the device may still use it: left to the process's exit
        image_ = VK_NULL_HANDLE;
        return;
    }
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(context_->device(), image_, &requirements);
    vkDestroyImageView(context_->device(), view_, nullptr);
    vkDestroyImage(context_->device(), image_, nullptr);
    vkFreeMemory(context_->device(), memory_, nullptr);
    countRelease(requirements.size);
    image_ = VK_NULL_HANDLE;
}

VkDeviceSize Image::bytes() const { return VkDeviceSize(width_) * height_ * bytesPerTexel(format_); }

void Image::recordClear(VkCommandBuffer cmd, const float rgba[4]) const {
    VkClearColorValue value{};
    bool integer = format_ == VK_FORMAT_R32_UINT || format_ == VK_FORMAT_R32G32_UINT ||
                   format_ == VK_FORMAT_R32G32B32A32_UINT || format_ == VK_FORMAT_R32_SINT;
    for (int i = 0; i < 4; ++i) {
        if (integer)
            value.uint32[i] = static_cast<uint32_t>(rgba[i]);
        else
            value.float32[i] = rgba[i];
    }
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, image_, VK_IMAGE_LAYOUT_GENERAL, &value, 1, &range);
}

void Image::recordClear(VkCommandBuffer cmd, const uint32_t texel[4]) const {
    VkClearColorValue value{};
    for (int i = 0; i < 4; ++i) value.uint32[i] = texel[i];
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, image_, VK_IMAGE_LAYOUT_GENERAL, &value, 1, &range);
}

std::vector<std::byte> Image::download() const {
    Buffer staging(*context_, bytes());
    context_->submitAndWait([&](VkCommandBuffer cmd) {
        VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
        barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier,
                             0, nullptr, 0, nullptr);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {width_, height_, 1};
        vkCmdCopyImageToBuffer(cmd, image_, VK_IMAGE_LAYOUT_GENERAL, staging.handle(), 1, &region);
    });
    std::vector<std::byte> texels(bytes());
    staging.download(texels.data(), texels.size());
    return texels;
}

void Image::upload(std::span<const std::byte> texels) {
    if (texels.size() != bytes()) throw std::invalid_argument("image upload of the wrong size");
    Buffer staging(*context_, bytes());
    staging.upload(texels.data(), texels.size());
    context_->submitAndWait([&](VkCommandBuffer cmd) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {width_, height_, 1};
        vkCmdCopyBufferToImage(cmd, staging.handle(), image_, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    });
}

}  // namespace facetray::gpu
