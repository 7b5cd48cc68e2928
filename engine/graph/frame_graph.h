// The frame graph: passes declare what they read and write, then the graph orders them,
// culls what nobody needs, allocates (and aliases) transient resources, inserts barriers,
// times every pass and records it. Nothing else in the engine records commands.
//
// Declare, then execute (as Filament's FrameGraph):
//
//   FrameGraph graph;
//   auto accum = graph.createImage("accumulation", {w, h, VK_FORMAT_R32G32B32A32_SFLOAT});
//   graph.addPass("clear", [&](PassBuilder& b) { accum = b.write(accum); },
//                 [=](PassContext& ctx) { ... ctx.image(accum) ... });
//   graph.addPass("march", [&](PassBuilder& b) { b.read(volume); accum = b.modify(accum); }, ...);
//   graph.markOutput(accum);
//   graph.execute(context, pool);
//
// Resources are single-assignment: every handle is written by at most one pass. A pass
// that updates a resource in place (compositing into an accumulation image) calls
// modify(), which reads the old handle and returns a new one on the same storage; every
// other reader of the old handle is then ordered before it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/memory.h"

namespace facetray::gpu {
class Context;
}

namespace facetray::graph {

class GraphError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ImageDesc {
    uint32_t width = 0;
    uint32_t height = 0;
    VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    bool operator==(const ImageDesc&) const = default;
};

struct BufferDesc {
    VkDeviceSize size = 0;
    bool operator==(const BufferDesc&) const = default;
};

struct ResourceHandle {
    uint32_t index = UINT32_MAX;
    bool valid() const { return index != UINT32_MAX; }
    bool operator==(const ResourceHandle&) const = default;
};

class FrameGraph;
class ResourcePool;

// Handed to a pass's setup function to declare its resources.
class PassBuilder {
public:
    // Declares a read; the producer of `resource` runs first.
    ResourceHandle read(ResourceHandle resource);
    // Declares that this pass produces `resource` (which must have no producer yet).
    ResourceHandle write(ResourceHandle resource);
    // Reads `resource` and writes a new version of it in place; returns the new handle.
    ResourceHandle modify(ResourceHandle resource);
    // The pass has effects outside the graph (a host readback, say): never culled.
    void sideEffect();

private:
    friend class FrameGraph;
    PassBuilder(FrameGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
    FrameGraph& graph_;
    uint32_t pass_;
};

// Handed to a pass's execute function: the command buffer and its physical resources.
class PassContext {
public:
    VkCommandBuffer commandBuffer() const { return cmd_; }
    gpu::Context& context() const { return context_; }
    const gpu::Image& image(ResourceHandle resource) const;
    const gpu::Buffer& buffer(ResourceHandle resource) const;

private:
    friend class FrameGraph;
    PassContext(FrameGraph& graph, gpu::Context& context, VkCommandBuffer cmd)
        : graph_(graph), context_(context), cmd_(cmd) {}
    FrameGraph& graph_;
    gpu::Context& context_;
    VkCommandBuffer cmd_;
};

using SetupFunction = std::function<void(PassBuilder&)>;
using ExecuteFunction = std::function<void(PassContext&)>;

// What compile() decided, for execution and for tests.
struct CompiledGraph {
    std::vector<uint32_t> order;            // pass indices in execution order (culled ones absent)
    std::vector<bool> culled;               // per declared pass
    std::vector<bool> barrierBefore;        // per position in `order`
    std::vector<uint32_t> physicalSlot;     // per physical resource: its slot in the pool, or UINT32_MAX
    uint32_t transientSlots = 0;            // distinct allocations the transients need
};

// One image as a pass left it, for `render --dump`.
struct DumpedImage {
    std::string pass;
    std::string resource;
    uint32_t width, height;
    VkFormat format;
    std::vector<std::byte> texels;
};

struct PassTiming {
    std::string name;
    double gpuMs;
};

struct ExecuteOptions {
    bool timestamps = true;
    bool dumpImages = false;  // copy every image a pass writes, as it is right after that pass
};

struct ExecuteResult {
    std::vector<PassTiming> passes;  // in execution order
    std::vector<DumpedImage> dumps;
};

class FrameGraph {
public:
    FrameGraph();
    ~FrameGraph();

    ResourceHandle createImage(std::string name, const ImageDesc& desc);
    ResourceHandle createBuffer(std::string name, const BufferDesc& desc);
    // Resources owned outside the graph; writing one counts as an output.
    ResourceHandle importImage(std::string name, const gpu::Image& image);
    ResourceHandle importBuffer(std::string name, const gpu::Buffer& buffer);

    void addPass(std::string name, const SetupFunction& setup, ExecuteFunction execute);
    // Keeps the producers of `resource` (and what they need) from being culled.
    void markOutput(ResourceHandle resource);

    // Orders, culls and plans allocation; throws GraphError on a cycle or a double write.
    const CompiledGraph& compile(bool allowAliasing = true);
    // Compiles if needed, allocates transients from `pool`, records, submits and waits.
    ExecuteResult execute(gpu::Context& context, ResourcePool& pool, const ExecuteOptions& options = {});

    const std::string& passName(uint32_t pass) const;
    const std::string& resourceName(ResourceHandle resource) const;
    size_t passCount() const { return passes_.size(); }

private:
    friend class PassBuilder;
    friend class PassContext;

    struct Physical {
        std::string name;
        std::variant<ImageDesc, BufferDesc> desc;
        const gpu::Image* importedImage = nullptr;
        const gpu::Buffer* importedBuffer = nullptr;
        bool imported() const { return importedImage || importedBuffer; }
        bool isImage() const { return std::holds_alternative<ImageDesc>(desc); }
    };
    struct Version {
        uint32_t physical;
        uint32_t producer = UINT32_MAX;  // pass index
        uint32_t previous = UINT32_MAX;  // the version this one modified
        bool output = false;
    };
    struct Pass {
        std::string name;
        ExecuteFunction execute;
        std::vector<uint32_t> reads;   // versions
        std::vector<uint32_t> writes;  // versions
        bool sideEffect = false;
    };

    ResourceHandle addPhysical(Physical physical);
    void checkHandle(ResourceHandle resource, const char* what) const;
    void declareRead(uint32_t pass, ResourceHandle resource);
    ResourceHandle declareWrite(uint32_t pass, ResourceHandle resource);
    ResourceHandle declareModify(uint32_t pass, ResourceHandle resource);
    std::vector<std::vector<uint32_t>> dependencies() const;
    std::vector<bool> findCulled() const;
    std::vector<uint32_t> sortPasses(const std::vector<std::vector<uint32_t>>& deps, const std::vector<bool>& culled) const;
    void planAllocation(bool allowAliasing);

    std::vector<Physical> physicals_;
    std::vector<Version> versions_;
    std::vector<Pass> passes_;
    CompiledGraph compiled_;
    bool isCompiled_ = false;

    // Bound during execute(): physical resource -> the object that backs it.
    std::vector<const gpu::Image*> boundImages_;
    std::vector<const gpu::Buffer*> boundBuffers_;
};

// Transient images and buffers kept between frames, so a graph rebuilt every frame
// reuses its allocations. Slot i of a compiled graph maps to allocation i of its kind.
class ResourcePool {
public:
    explicit ResourcePool(gpu::Context& context) : context_(context) {}
    const gpu::Image& image(uint32_t slot, const ImageDesc& desc);
    const gpu::Buffer& buffer(uint32_t slot, const BufferDesc& desc);
    VkDeviceSize bytes() const;

private:
    gpu::Context& context_;
    std::vector<std::unique_ptr<gpu::Image>> images_;
    std::vector<std::unique_ptr<gpu::Buffer>> buffers_;
};

}  // namespace facetray::graph
