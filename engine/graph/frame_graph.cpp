#include "graph/frame_graph.h"

#include <algorithm>
#include <queue>

#include "gpu/context.h"
#include "gpu/timestamps.h"

namespace facetray::graph {

// ---- declaration ----

ResourceHandle PassBuilder::read(ResourceHandle resource) {
    graph_.declareRead(pass_, resource);
    return resource;
}
ResourceHandle PassBuilder::write(ResourceHandle resource) { return graph_.declareWrite(pass_, resource); }
ResourceHandle PassBuilder::modify(ResourceHandle resource) { return graph_.declareModify(pass_, resource); }
void PassBuilder::sideEffect() { graph_.passes_[pass_].sideEffect = true; }

FrameGraph::FrameGraph() = default;
FrameGraph::~FrameGraph() = default;

ResourceHandle FrameGraph::addPhysical(Physical physical) {
    physicals_.push_back(std::move(physical));
    versions_.push_back({static_cast<uint32_t>(physicals_.size() - 1)});
    isCompiled_ = false;
    return {static_cast<uint32_t>(versions_.size() - 1)};
}

ResourceHandle FrameGraph::createImage(std::string name, const ImageDesc& desc) {
    if (desc.width == 0 || desc.height == 0) throw GraphError("image '" + name + "' has a zero size");
    return addPhysical({std::move(name), desc});
}

ResourceHandle FrameGraph::createBuffer(std::string name, const BufferDesc& desc) {
    return addPhysical({std::move(name), desc});
}

ResourceHandle FrameGraph::importImage(std::string name, const gpu::Image& image) {
    Physical p{std::move(name), ImageDesc{image.width(), image.height(), image.format()}};
    p.importedImage = &image;
    return addPhysical(std::move(p));
}

ResourceHandle FrameGraph::importBuffer(std::string name, const gpu::Buffer& buffer) {
    Physical p{std::move(name), BufferDesc{buffer.size()}};
    p.importedBuffer = &buffer;
    return addPhysical(std::move(p));
}

void FrameGraph::addPass(std::string name, const SetupFunction& setup, ExecuteFunction execute) {
    passes_.push_back({std::move(name), std::move(execute)});
    isCompiled_ = false;
    PassBuilder builder(*this, static_cast<uint32_t>(passes_.size() - 1));
    setup(builder);
}

void FrameGraph::markOutput(ResourceHandle resource) {
    checkHandle(resource, "marked as output");
    versions_[resource.index].output = true;
    isCompiled_ = false;
}

void FrameGraph::checkHandle(ResourceHandle resource, const char* what) const {
    if (!resource.valid() || resource.index >= versions_.size())
        throw GraphError(std::string("an invalid resource handle was ") + what);
}

void FrameGraph::declareRead(uint32_t pass, ResourceHandle resource) {
    checkHandle(resource, "read");
    passes_[pass].reads.push_back(resource.index);
}

ResourceHandle FrameGraph::declareWrite(uint32_t pass, ResourceHandle resource) {
    checkHandle(resource, "written");
    Version& v = versions_[resource.index];
    if (v.producer != UINT32_MAX)
        throw GraphError("resource '" + resourceName(resource) + "' is written by both pass '" +
                         passes_[v.producer].name + "' and pass '" + passes_[pass].name +
                         "' (use modify() to update a resource in place)");
    v.producer = pass;
    passes_[pass].writes.push_back(resource.index);
    return resource;
}

ResourceHandle FrameGraph::declareModify(uint32_t pass, ResourceHandle resource) {
    checkHandle(resource, "modified");
    declareRead(pass, resource);
    Version next{versions_[resource.index].physical, pass, resource.index};
    versions_.push_back(next);
    passes_[pass].writes.push_back(static_cast<uint32_t>(versions_.size() - 1));
    return {static_cast<uint32_t>(versions_.size() - 1)};
}

const std::string& FrameGraph::passName(uint32_t pass) const { return passes_.at(pass).name; }

const std::string& FrameGraph::resourceName(ResourceHandle resource) const {
    return physicals_.at(versions_.at(resource.index).physical).name;
}

// ---- compilation ----

// deps[p] = passes that must run before p: producers of what p reads, and (for in-place
// updates) every other reader of the version that p overwrites.
std::vector<std::vector<uint32_t>> FrameGraph::dependencies() const {
    std::vector<std::vector<uint32_t>> deps(passes_.size());
    std::vector<std::vector<uint32_t>> readersOf(versions_.size());
    for (uint32_t p = 0; p < passes_.size(); ++p)
        for (uint32_t v : passes_[p].reads) readersOf[v].push_back(p);
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        for (uint32_t v : passes_[p].reads) {
            uint32_t producer = versions_[v].producer;
            if (producer != UINT32_MAX && producer != p) deps[p].push_back(producer);
        }
        for (uint32_t v : passes_[p].writes) {
            uint32_t previous = versions_[v].previous;
            if (previous == UINT32_MAX) continue;
            for (uint32_t reader : readersOf[previous])
                if (reader != p) deps[p].push_back(reader);
        }
    }
    return deps;
}

std::vector<bool> FrameGraph::findCulled() const {
    std::vector<bool> needed(passes_.size(), false);
    std::vector<uint32_t> stack;
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        bool root = passes_[p].sideEffect;
        for (uint32_t v : passes_[p].writes)
            root |= versions_[v].output || physicals_[versions_[v].physical].imported();
        if (root) {
            needed[p] = true;
            stack.push_back(p);
        }
    }
    auto deps = dependencies();
    while (!stack.empty()) {
        uint32_t p = stack.back();
        stack.pop_back();
        for (uint32_t d : deps[p]) {
            if (!needed[d]) {
                needed[d] = true;
                stack.push_back(d);
            }
        }
    }
    std::vector<bool> culled(passes_.size());
    for (size_t p = 0; p < passes_.size(); ++p) culled[p] = !needed[p];
    return culled;
}

std::vector<uint32_t> FrameGraph::sortPasses(const std::vector<std::vector<uint32_t>>& deps,
                                             const std::vector<bool>& culled) const {
    // Kahn's algorithm; among ready passes the earliest declared runs first, so the order
    // is deterministic and follows the declaration where the data flow allows.
    std::vector<uint32_t> waiting(passes_.size(), 0);
    std::vector<std::vector<uint32_t>> dependents(passes_.size());
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        if (culled[p]) continue;
        for (uint32_t d : deps[p]) {
            ++waiting[p];
            dependents[d].push_back(p);
        }
    }
    std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
    for (uint32_t p = 0; p < passes_.size(); ++p)
        if (!culled[p] && waiting[p] == 0) ready.push(p);
    std::vector<uint32_t> order;
    while (!ready.empty()) {
        uint32_t p = ready.top();
        ready.pop();
        order.push_back(p);
        for (uint32_t next : dependents[p])
            if (--waiting[next] == 0) ready.push(next);
    }
    size_t live = std::count(culled.begin(), culled.end(), false);
    if (order.size() != live) {
        std::string names;
        for (uint32_t p = 0; p < passes_.size(); ++p)
            if (!culled[p] && waiting[p] > 0) names += (names.empty() ? "'" : ", '") + passes_[p].name + "'";
        throw GraphError("the frame graph has a cycle through the passes " + names);
    }
    return order;
}

void FrameGraph::planAllocation(bool allowAliasing) {
    const auto& order = compiled_.order;
    const uint32_t unused = UINT32_MAX;
    std::vector<uint32_t> first(physicals_.size(), unused), last(physicals_.size(), 0);
    for (uint32_t pos = 0; pos < order.size(); ++pos) {
        const Pass& pass = passes_[order[pos]];
        for (const auto* list : {&pass.reads, &pass.writes}) {
            for (uint32_t v : *list) {
                uint32_t phys = versions_[v].physical;
                first[phys] = std::min(first[phys], pos);
                last[phys] = std::max(last[phys], pos);
            }
        }
    }
    // An output is read after the frame: nothing may take its memory once it is written.
    for (const Version& v : versions_)
        if (v.output && first[v.physical] != unused) last[v.physical] = uint32_t(order.size());
    // Greedy interval assignment: a slot whose last user ran before this resource's first
    // user, with an identical description, is reused.
    struct Slot {
        std::variant<ImageDesc, BufferDesc> desc;
        uint32_t busyUntil;
    };
    std::vector<Slot> slots;
    std::vector<uint32_t> byFirstUse;
    for (uint32_t phys = 0; phys < physicals_.size(); ++phys)
        if (!physicals_[phys].imported() && first[phys] != unused) byFirstUse.push_back(phys);
    std::sort(byFirstUse.begin(), byFirstUse.end(), [&](uint32_t a, uint32_t b) { return first[a] < first[b]; });

    compiled_.physicalSlot.assign(physicals_.size(), unused);
    for (uint32_t phys : byFirstUse) {
        uint32_t chosen = unused;
        if (allowAliasing) {
            for (uint32_t s = 0; s < slots.size() && chosen == unused; ++s)
                if (slots[s].busyUntil < first[phys] && slots[s].desc == physicals_[phys].desc) chosen = s;
        }
        if (chosen == unused) {
            chosen = static_cast<uint32_t>(slots.size());
            slots.push_back({physicals_[phys].desc, 0});
        }
        slots[chosen].busyUntil = last[phys];
        compiled_.physicalSlot[phys] = chosen;
    }
    compiled_.transientSlots = static_cast<uint32_t>(slots.size());

    // A barrier before a pass that touches anything written earlier in the frame (read
    // after write, or write after write), and before a pass reusing an aliased slot.
    compiled_.barrierBefore.assign(order.size(), false);
    std::vector<bool> writtenSinceBarrier(physicals_.size(), false);
    for (uint32_t pos = 0; pos < order.size(); ++pos) {
        const Pass& pass = passes_[order[pos]];
        bool needed = false;
        for (const auto* list : {&pass.reads, &pass.writes})
            for (uint32_t v : *list) needed |= writtenSinceBarrier[versions_[v].physical];
        for (uint32_t v : pass.writes) {
            uint32_t phys = versions_[v].physical;
            uint32_t slot = compiled_.physicalSlot[phys];
            if (slot == unused || first[phys] != pos) continue;
            for (uint32_t other = 0; other < physicals_.size(); ++other)
                needed |= other != phys && compiled_.physicalSlot[other] == slot && first[other] < pos;
        }
        if (needed) std::fill(writtenSinceBarrier.begin(), writtenSinceBarrier.end(), false);
        compiled_.barrierBefore[pos] = needed;
        for (uint32_t v : pass.writes) writtenSinceBarrier[versions_[v].physical] = true;
    }
}

const CompiledGraph& FrameGraph::compile(bool allowAliasing) {
    compiled_ = {};
    compiled_.culled = findCulled();
    compiled_.order = sortPasses(dependencies(), compiled_.culled);
    planAllocation(allowAliasing);
    isCompiled_ = true;
    return compiled_;
}

// ---- execution ----

const gpu::Image& PassContext::image(ResourceHandle resource) const {
    graph_.checkHandle(resource, "used by a pass");
    const gpu::Image* image = graph_.boundImages_[graph_.versions_[resource.index].physical];
    if (!image) throw GraphError("resource '" + graph_.resourceName(resource) + "' is not an image");
    return *image;
}

const gpu::Buffer& PassContext::buffer(ResourceHandle resource) const {
    graph_.checkHandle(resource, "used by a pass");
    const gpu::Buffer* buffer = graph_.boundBuffers_[graph_.versions_[resource.index].physical];
    if (!buffer) throw GraphError("resource '" + graph_.resourceName(resource) + "' is not a buffer");
    return *buffer;
}

namespace {

void recordGlobalBarrier(VkCommandBuffer cmd) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT |
                            VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                            VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                            VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT |
                            VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
}

}  // namespace

ExecuteResult FrameGraph::execute(gpu::Context& context, ResourcePool& pool, const ExecuteOptions& options) {
    if (!isCompiled_) compile(!options.dumpImages);

    boundImages_.assign(physicals_.size(), nullptr);
    boundBuffers_.assign(physicals_.size(), nullptr);
    for (uint32_t phys = 0; phys < physicals_.size(); ++phys) {
        const Physical& p = physicals_[phys];
        if (p.imported()) {
            boundImages_[phys] = p.importedImage;
            boundBuffers_[phys] = p.importedBuffer;
        } else if (compiled_.physicalSlot[phys] != UINT32_MAX) {
            if (p.isImage())
                boundImages_[phys] = &pool.image(compiled_.physicalSlot[phys], std::get<ImageDesc>(p.desc));
            else
                boundBuffers_[phys] = &pool.buffer(compiled_.physicalSlot[phys], std::get<BufferDesc>(p.desc));
        }
    }

    ExecuteResult result;
    struct PendingDump {
        uint32_t pass;
        uint32_t physical;
        std::unique_ptr<gpu::Buffer> staging;
    };
    std::vector<PendingDump> dumps;
    std::unique_ptr<gpu::TimestampPool> timestamps;
    if (options.timestamps && context.timestampsSupported())
        timestamps = std::make_unique<gpu::TimestampPool>(context, static_cast<uint32_t>(compiled_.order.size()) + 1);

    context.submitAndWait([&](VkCommandBuffer cmd) {
        if (timestamps) timestamps->recordReset(cmd);
        for (uint32_t pos = 0; pos < compiled_.order.size(); ++pos) {
            uint32_t p = compiled_.order[pos];
            if (compiled_.barrierBefore[pos]) recordGlobalBarrier(cmd);
            uint32_t region = timestamps ? timestamps->recordBegin(cmd, passes_[p].name) : 0;
            PassContext ctx(*this, context, cmd);
            passes_[p].execute(ctx);
            if (timestamps) timestamps->recordEnd(cmd, region);
            if (!options.dumpImages) continue;
            for (uint32_t v : passes_[p].writes) {
                uint32_t phys = versions_[v].physical;
                const gpu::Image* image = boundImages_[phys];
                if (!image) continue;
                recordGlobalBarrier(cmd);
                auto staging = std::make_unique<gpu::Buffer>(context, image->bytes());
                VkBufferImageCopy region{};
                region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                region.imageExtent = {image->width(), image->height(), 1};
                vkCmdCopyImageToBuffer(cmd, image->handle(), VK_IMAGE_LAYOUT_GENERAL, staging->handle(), 1, &region);
                recordGlobalBarrier(cmd);
                dumps.push_back({p, phys, std::move(staging)});
            }
        }
    });

    if (timestamps)
        for (const auto& region : timestamps->results()) result.passes.push_back({region.name, region.milliseconds});
    for (const PendingDump& d : dumps) {
        const gpu::Image* image = boundImages_[d.physical];
        DumpedImage dumped{passes_[d.pass].name, physicals_[d.physical].name, image->width(), image->height(),
                           image->format(), std::vector<std::byte>(image->bytes())};
        d.staging->download(dumped.texels.data(), dumped.texels.size());
        result.dumps.push_back(std::move(dumped));
    }
    return result;
}

// ---- pool ----

const gpu::Image& ResourcePool::image(uint32_t slot, const ImageDesc& desc) {
    if (images_.size() <= slot) images_.resize(slot + 1);
    auto& entry = images_[slot];
    if (!entry || entry->width() != desc.width || entry->height() != desc.height || entry->format() != desc.format)
        entry = std::make_unique<gpu::Image>(context_, desc.width, desc.height, desc.format);
    return *entry;
}

const gpu::Buffer& ResourcePool::buffer(uint32_t slot, const BufferDesc& desc) {
    if (buffers_.size() <= slot) buffers_.resize(slot + 1);
    auto& entry = buffers_[slot];
    // Any transient may hold a dispatch's arguments (vkCmdDispatchIndirect).
    if (!entry || entry->size() != desc.size)
        entry = std::make_unique<gpu::Buffer>(context_, desc.size, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    return *entry;
}

VkDeviceSize ResourcePool::bytes() const {
    VkDeviceSize total = 0;
    for (const auto& i : images_)
        if (i) total += i->bytes();
    for (const auto& b : buffers_)
        if (b) total += b->size();
    return total;
}

}  // namespace facetray::graph
