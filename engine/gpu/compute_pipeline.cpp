#include "gpu/compute_pipeline.h"

#include <stdexcept>

#include "gpu/context.h"
#include "gpu/memory.h"
#include "gpu/texel_buffer.h"
#include "shader_registry.h"

namespace facetray::gpu {

namespace {

VkDescriptorType descriptorType(BindingType type) {
    switch (type) {
        case BindingType::StorageBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        case BindingType::StorageImage: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        case BindingType::UniformTexelBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
    }
    return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

}  // namespace

ComputePipeline::ComputePipeline(Context& context, const ComputePipelineDesc& desc) : context_(context), desc_(desc) {
    // A constructor that throws runs no destructor: what was created so far is released here.
    try {
        create();
    } catch (...) {
        release();
        throw;
    }
}

void ComputePipeline::create() {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i < desc_.bindings.size(); ++i)
        bindings.push_back({i, descriptorType(desc_.bindings[i]), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    if (desc_.parameterBytes) {
        // vkCmdUpdateBuffer writes at most 65536 bytes, in whole words.
        if (desc_.parameterBytes % 4 != 0 || desc_.parameterBytes > 65536)
            throw std::invalid_argument(desc_.shader + ": " + std::to_string(desc_.parameterBytes) +
                                        " parameter bytes cannot be written into a storage buffer");
        bindings.push_back({uint32_t(desc_.bindings.size()), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1,
                            VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
        parameters_ = std::make_unique<Buffer>(context_, desc_.parameterBytes);
    }
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = static_cast<uint32_t>(bindings.size());
    setInfo.pBindings = bindings.data();
    check(vkCreateDescriptorSetLayout(context_.device(), &setInfo, nullptr, &setLayout_), "vkCreateDescriptorSetLayout");

    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    check(vkCreatePipelineLayout(context_.device(), &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");

    std::span<const uint32_t> code = shaders::spirv(desc_.shader);
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = code.size_bytes();
    moduleInfo.pCode = code.data();
    VkShaderModule module;
    check(vkCreateShaderModule(context_.device(), &moduleInfo, nullptr, &module), "vkCreateShaderModule");

    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < desc_.specialization.size(); ++i)
        entries.push_back({i, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
    const VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                              desc_.specialization.size() * sizeof(uint32_t),
                                              desc_.specialization.data()};
    if (!entries.empty()) info.stage.pSpecializationInfo = &specialization;
    info.layout = layout_;
    VkResult result = vkCreateComputePipelines(context_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
    vkDestroyShaderModule(context_.device(), module, nullptr);
    check(result, ("vkCreateComputePipelines(" + desc_.shader + ")").c_str());
}

ComputePipeline::~ComputePipeline() { release(); }

void ComputePipeline::release() {
    if (context_.lost()) return;  // the device may still run it
    vkDestroyPipeline(context_.device(), pipeline_, nullptr);
    vkDestroyPipelineLayout(context_.device(), layout_, nullptr);
    vkDestroyDescriptorSetLayout(context_.device(), setLayout_, nullptr);
}

void ComputePipeline::dispatch(VkCommandBuffer cmd, std::span<const BoundResource> resources, const void* parameters,
                               uint32_t groupsX, uint32_t groupsY, uint32_t groupsZ) const {
    bind(cmd, resources, parameters);
    vkCmdDispatch(cmd, groupsX, groupsY, groupsZ);
}

void ComputePipeline::dispatchIndirect(VkCommandBuffer cmd, std::span<const BoundResource> resources,
                                       const void* parameters, const Buffer& args, VkDeviceSize offset) const {
    bind(cmd, resources, parameters);
    vkCmdDispatchIndirect(cmd, args.handle(), offset);
}

void ComputePipeline::setParameters(VkCommandBuffer cmd, const void* parameters) const {
    if (!parameters_) return;
    // After the dispatches that read the last parameters, before the one that reads these.
    VkMemoryBarrier read{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    read.srcAccessMask = VK_ACCESS_SHADER_READ_BIT;
    read.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &read, 0,
                         nullptr, 0, nullptr);
    vkCmdUpdateBuffer(cmd, parameters_->handle(), 0, desc_.parameterBytes, parameters);
    VkMemoryBarrier written{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    written.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    written.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &written, 0,
                         nullptr, 0, nullptr);
}

void ComputePipeline::bind(VkCommandBuffer cmd, std::span<const BoundResource> resources, const void* parameters) const {
    if (resources.size() != desc_.bindings.size())
        throw std::invalid_argument(desc_.shader + ": dispatch binds " + std::to_string(resources.size()) +
                                    " resources but the pipeline declares " + std::to_string(desc_.bindings.size()));
    std::vector<VkDescriptorBufferInfo> bufferInfos(resources.size());
    std::vector<VkDescriptorImageInfo> imageInfos(resources.size());
    std::vector<VkBufferView> texelViews(resources.size());
    std::vector<VkWriteDescriptorSet> writes;
    for (uint32_t i = 0; i < resources.size(); ++i) {
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstBinding = i;
        write.descriptorCount = 1;
        write.descriptorType = descriptorType(desc_.bindings[i]);
        if (desc_.bindings[i] == BindingType::StorageImage) {
            if (!resources[i].image) throw std::invalid_argument(desc_.shader + ": binding " + std::to_string(i) + " needs an image");
            imageInfos[i] = {VK_NULL_HANDLE, resources[i].image->view(), VK_IMAGE_LAYOUT_GENERAL};
            write.pImageInfo = &imageInfos[i];
        } else if (desc_.bindings[i] == BindingType::UniformTexelBuffer) {
            if (!resources[i].texels)
                throw std::invalid_argument(desc_.shader + ": binding " + std::to_string(i) + " needs a texel buffer");
            texelViews[i] = resources[i].texels->view();
            write.pTexelBufferView = &texelViews[i];
        } else {
            if (!resources[i].buffer) throw std::invalid_argument(desc_.shader + ": binding " + std::to_string(i) + " needs a buffer");
            bufferInfos[i] = {resources[i].buffer->handle(), 0, VK_WHOLE_SIZE};
            write.pBufferInfo = &bufferInfos[i];
        }
        writes.push_back(write);
    }
    VkDescriptorBufferInfo parametersInfo{};
    if (parameters_) {
        parametersInfo = {parameters_->handle(), 0, VK_WHOLE_SIZE};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstBinding = uint32_t(resources.size());
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        write.pBufferInfo = &parametersInfo;
        writes.push_back(write);
    }
    setParameters(cmd, parameters);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    if (!writes.empty())
        context_.cmdPushDescriptorSet(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0,
                                      static_cast<uint32_t>(writes.size()), writes.data());
}

}  // namespace facetray::gpu
