// Buffers and storage images with their device memory, owned RAII-style.
//
// Memory is device-local; where the device-local memory is also host-visible (lavapipe,
// resizable-BAR GPUs) uploads and downloads map it directly, elsewhere they go through a
// staging buffer. Every allocation is counted so a memory budget can be enforced.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace facetray::gpu {

class Context;

class Buffer {
public:
    Buffer() = default;
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage = 0);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

    void upload(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
    void download(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;

    template <typename T>
    void upload(std::span<const T> values) { upload(values.data(), values.size_bytes()); }
    template <typename T>
    std::vector<T> download() const {
        std::vector<T> values(size_ / sizeof(T));
        download(values.data(), values.size() * sizeof(T));
        return values;
    }

private:
    void release();

    Context* context_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    bool hostVisible_ = false;
};

// A 2D storage image, always in VK_IMAGE_LAYOUT_GENERAL (compute reads and writes it).
class Image {
public:
    Image() = default;
    Image(Context& context, uint32_t width, uint32_t height, VkFormat format);
    ~Image();
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    VkFormat format() const { return format_; }
    VkDeviceSize bytes() const;
    explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

    // Records a clear to the given value (as floats; integer formats take them converted).
    void recordClear(VkCommandBuffer cmd, const float rgba[4]) const;
    // Copies the whole image to host memory, rows top to bottom, texels as stored.
    std::vector<std::byte> download() const;
    void upload(std::span<const std::byte> texels);

private:
    void release();

    Context* context_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    uint32_t width_ = 0, height_ = 0;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

uint32_t bytesPerTexel(VkFormat format);

// A storage buffer holding `values` (at least one element: empty buffers cannot be bound).
template <typename T>
Buffer deviceArray(Context& context, const std::vector<T>& values) {
    Buffer buffer(context, (values.empty() ? 1 : values.size()) * sizeof(T));
    if (!values.empty()) buffer.upload(values.data(), values.size() * sizeof(T));
    return buffer;
}

// Bytes currently allocated through Buffer and Image on all contexts, and the most ever.
struct AllocationCounter {
    static VkDeviceSize current();
    static VkDeviceSize peak();
    static void resetPeak();
};

}  // namespace facetray::gpu
