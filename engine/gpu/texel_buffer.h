// A buffer the shaders read through a uniform texel buffer view (texelFetch on a
// samplerBuffer): on CPU drivers such loads at addresses that differ per lane go through the
// sampler's gather, where a storage-buffer load at such addresses becomes a loop over lanes.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/memory.h"

namespace facetray::gpu {

class TexelBuffer {
public:
    TexelBuffer() = default;
    // `elements` texels of `format` (at least one: empty buffers cannot be bound). Throws
    // std::runtime_error where the device cannot read the format as a uniform texel buffer or
    // holds fewer texels in one.
    TexelBuffer(Context& context, VkFormat format, uint64_t elements);
    ~TexelBuffer();
    TexelBuffer(TexelBuffer&& other) noexcept;
    TexelBuffer& operator=(TexelBuffer&& other) noexcept;
    TexelBuffer(const TexelBuffer&) = delete;
    TexelBuffer& operator=(const TexelBuffer&) = delete;

    Buffer& buffer() { return buffer_; }
    const Buffer& buffer() const { return buffer_; }
    VkBufferView view() const { return view_; }
    VkFormat format() const { return format_; }
    explicit operator bool() const { return view_ != VK_NULL_HANDLE; }

private:
    void release();

    Context* context_ = nullptr;
    Buffer buffer_;
    VkBufferView view_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

}  // namespace facetray::gpu
