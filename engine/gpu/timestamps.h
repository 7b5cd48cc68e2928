// GPU timestamps around named regions of a command buffer (one pair per region).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace facetray::gpu {

class Context;

class TimestampPool {
public:
    TimestampPool(Context& context, uint32_t maxRegions);
    ~TimestampPool();
    TimestampPool(const TimestampPool&) = delete;
    TimestampPool& operator=(const TimestampPool&) = delete;

    void recordReset(VkCommandBuffer cmd);
    // Returns the region index; begin and end must be recorded in the same command buffer.
    uint32_t recordBegin(VkCommandBuffer cmd, const std::string& name);
    void recordEnd(VkCommandBuffer cmd, uint32_t region);

    struct Region {
        std::string name;
        double milliseconds;
    };
    // After the command buffer completed: the duration of every region recorded since the reset.
    std::vector<Region> results() const;

private:
    Context& context_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    uint32_t capacity_;
    std::vector<std::string> names_;
};

}  // namespace facetray::gpu
