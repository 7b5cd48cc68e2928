#include "viewer/ui_overlay.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "gpu/context.h"
#include "viewer/window.h"

namespace facetray::viewer {

namespace {

void checkResult(VkResult result) { gpu::check(result, "Dear ImGui's Vulkan backend"); }

}  // namespace

UiOverlay::UiOverlay(gpu::Context& context, const Window& window, const Swapchain& swapchain) : context_(context) {
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &families, nullptr);
    std::vector<VkQueueFamilyProperties> properties(families);
    vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &families, properties.data());
    if (!(properties[context.queueFamily()].queueFlags & VK_QUEUE_GRAPHICS_BIT))
        throw std::runtime_error("the device's compute queue cannot draw the widgets (no graphics); run with --no-ui");

    // The font atlas is the backend's one combined image sampler.
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    gpu::check(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool_), "vkCreateDescriptorPool");

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physicalDevice();
    info.Device = context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = pool_;
    info.MinImageCount = std::max(2u, swapchain.imageCount());
    info.ImageCount = std::max(2u, swapchain.imageCount());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkResult;
    ImGui_ImplVulkan_Init(&info, swapchain.renderPass());
    context.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

UiOverlay::~UiOverlay() {
    vkDeviceWaitIdle(context_.device());
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    vkDestroyDescriptorPool(context_.device(), pool_, nullptr);
}

void UiOverlay::beginFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

Swapchain::Overlay UiOverlay::endFrame() {
    ImGui::Render();
    return [](VkCommandBuffer cmd) { ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd); };
}

bool UiOverlay::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool UiOverlay::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace facetray::viewer
