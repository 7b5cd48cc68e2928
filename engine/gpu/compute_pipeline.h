// A compute pipeline built from an embedded shader, with its resources bound through
// push descriptors (no descriptor pools: every dispatch names what it reads and writes).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace facetray::gpu {

class Context;
class Buffer;
class Image;
class TexelBuffer;

enum class BindingType { StorageBuffer, StorageImage, UniformTexelBuffer };

struct ComputePipelineDesc {
    std::string shader;                 // file name in shaders/comp, e.g. "march_structured.comp"
    std::vector<BindingType> bindings;  // binding i of set 0
    // The dispatch parameters (0: none) reach the shader as a storage buffer at binding
    // bindings.size(), written before each dispatch (shaders/include/dispatch_parameters.glsl).
    // Not push constants or a uniform buffer: lavapipe (Mesa 22.3) specialises a shader whose
    // branch or loop conditions read those to their values at every dispatch (~10 ms of
    // compilation each for the traversal) and keeps what it compiled. Values from storage
    // buffers it leaves alone.
    uint32_t parameterBytes = 0;
    // Specialization constants: constant_id i takes specialization[i] (a uint, or a bool as
    // 0 / 1). Branches on them are settled when the pipeline is built: CPU drivers execute
    // both sides of a branch on a runtime value under a lane mask, whatever the value.
    std::vector<uint32_t> specialization;
};

// One resource bound to one binding of a dispatch: exactly one of the three is set.
struct BoundResource {
    const Buffer* buffer = nullptr;
    const Image* image = nullptr;
    const TexelBuffer* texels = nullptr;
    BoundResource(const Buffer& b) : buffer(&b) {}
    BoundResource(const Image& i) : image(&i) {}
    BoundResource(const TexelBuffer& t) : texels(&t) {}
};

class ComputePipeline {
public:
    ComputePipeline(Context& context, const ComputePipelineDesc& desc);
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    const std::string& name() const { return desc_.shader; }

    // Binds the resources in binding order, writes the parameters (parameterBytes of them)
    // and dispatches groups.
    void dispatch(VkCommandBuffer cmd, std::span<const BoundResource> resources, const void* parameters,
                  uint32_t groupsX, uint32_t groupsY = 1, uint32_t groupsZ = 1) const;
    // The same with the group counts read on the device from `args` at `offset` (three
    // uint32: x, y, z; zero groups dispatch nothing). `args` needs VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT.
    void dispatchIndirect(VkCommandBuffer cmd, std::span<const BoundResource> resources, const void* parameters,
                          const Buffer& args, VkDeviceSize offset) const;

private:
    // Writes the parameters into their buffer, between barriers.
    void setParameters(VkCommandBuffer cmd, const void* parameters) const;
    // Binds the pipeline and the resources and writes the parameters.
    void bind(VkCommandBuffer cmd, std::span<const BoundResource> resources, const void* parameters) const;
    void create();
    void release();

    Context& context_;
    ComputePipelineDesc desc_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    std::unique_ptr<Buffer> parameters_;  // parameterBytes of them, or none
};

inline uint32_t groupCount(uint32_t items, uint32_t groupSize) { return (items + groupSize - 1) / groupSize; }

}  // namespace facetray::gpu
