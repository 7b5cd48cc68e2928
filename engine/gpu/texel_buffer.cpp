#include "gpu/texel_buffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "gpu/context.h"

namespace facetray::gpu {

TexelBuffer::TexelBuffer(Context& context, VkFormat format, uint64_t elements) : context_(&context), format_(format) {
    VkFormatProperties properties;
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
    if (!(properties.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT))
        throw std::runtime_error("the device cannot read format " + std::to_string(int(format)) +
                                 " as a uniform texel buffer");
    elements = std::max<uint64_t>(elements, 1);
    const uint64_t limit = context.properties().limits.maxTexelBufferElements;
    if (elements > limit)
        throw std::runtime_error("a texel buffer of " + std::to_string(elements) + " elements exceeds the device's " +
                                 std::to_string(limit));
    buffer_ = Buffer(context, elements * bytesPerTexel(format), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer_.handle();
    info.format = format;
    info.offset = 0;
    info.range = VK_WHOLE_SIZE;
    check(vkCreateBufferView(context.device(), &info, nullptr, &view_), "vkCreateBufferView");
}

TexelBuffer::~TexelBuffer() { release(); }

TexelBuffer::TexelBuffer(TexelBuffer&& other) noexcept { *this = std::move(other); }

TexelBuffer& TexelBuffer::operator=(TexelBuffer&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        buffer_ = std::move(other.buffer_);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        format_ = std::exchange(other.format_, VK_FORMAT_UNDEFINED);
    }
    return *this;
}

void TexelBuffer::release() {
    if (view_ != VK_NULL_HANDLE && !context_->lost()) vkDestroyBufferView(context_->device(), view_, nullptr);
    view_ = VK_NULL_HANDLE;
}

}  // namespace facetray::gpu
