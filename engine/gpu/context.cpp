#include "gpu/context.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "gpu/queue_lock.h"

namespace facetray::gpu {

const char* resultName(VkResult result) {
    switch (result) {
        case VK_SUCCESS: return "VK_SUCCESS";
        case VK_NOT_READY: return "VK_NOT_READY";
        case VK_TIMEOUT: return "VK_TIMEOUT";
        case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
        case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
        case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
        case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
        case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
        case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
        case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
        case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
        case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
        case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
        case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
        default: return "VkResult error";
    }
}

void check(VkResult result, const char* call) {
    if (result == VK_SUCCESS) return;
    std::string message = std::string(call) + " failed: " + resultName(result);
    switch (result) {
        case VK_ERROR_OUT_OF_HOST_MEMORY:
        case VK_ERROR_OUT_OF_DEVICE_MEMORY:
            throw OutOfDeviceMemory(message + " (the GPU has too little memory for this; lower the size or the GPU budget)", result);
        case VK_ERROR_DEVICE_LOST:
            throw DeviceLost(message + " (the GPU stopped responding; the render was abandoned)", result);
        case VK_ERROR_INCOMPATIBLE_DRIVER:
            throw GpuError(message + " (no Vulkan driver found; install mesa-vulkan-drivers for the CPU device)", result);
        default:
            throw GpuError(message, result);
    }
}

ContextOptions ContextOptions::fromEnvironment() {
    ContextOptions options;
    const char* validation = std::getenv("FACETRAY_VALIDATION");
    options.validation = validation && std::strcmp(validation, "0") != 0;
    const char* device = std::getenv("FACETRAY_DEVICE");
    options.preferCpu = device && std::strcmp(device, "cpu") == 0;
    if (const char* watchdog = std::getenv("FACETRAY_GPU_WATCHDOG_S")) {
        const double seconds = std::atof(watchdog);
        if (seconds > 0) options.watchdogSeconds = seconds;
    }
    return options;
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                      VkDebugUtilsMessageTypeFlagsEXT,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                      void* user) {
    auto* self = static_cast<Context*>(user);
    ++self->validationMessages_;
    std::string message = data->pMessage ? data->pMessage : "(no message)";
    if (self->onValidationMessage_)
        self->onValidationMessage_(message);
    else
        std::cerr << "vulkan validation: " << message << "\n";
    return VK_FALSE;
}

Context::Context(const ContextOptions& options)
    : onValidationMessage_(options.onValidationMessage), watchdogSeconds_(options.watchdogSeconds) {
    createInstance(options);
    if (options.presentation) surface_ = options.presentation->createSurface(instance_);
    pickPhysicalDevice(options.preferCpu);
    createDevice();
}

Context::~Context() {
    // A lost device (or one whose submission the watchdog gave up on) may never finish its
    // work: waiting for it or destroying what it uses could hang, so it is left to the
    // process's exit.
    if (device_ && !lost_) {
        vkDeviceWaitIdle(device_);
        vkDestroyFence(device_, fence_, nullptr);
        vkDestroyCommandPool(device_, commandPool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (surface_ && !lost_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_ && !lost_) vkDestroyInstance(instance_, nullptr);
}

void Context::createInstance(const ContextOptions& options) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "facetray";
    app.pEngineName = "facetray";
    app.apiVersion = VK_API_VERSION_1_2;

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (options.validation) {
        uint32_t count = 0;
        vkEnumerateInstanceLayerProperties(&count, nullptr);
        std::vector<VkLayerProperties> available(count);
        vkEnumerateInstanceLayerProperties(&count, available.data());
        bool found = false;
        for (const auto& layer : available)
            found |= std::strcmp(layer.layerName, "VK_LAYER_KHRONOS_validation") == 0;
        if (!found)
            throw GpuError("validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                           "(Debian package vulkan-validationlayers)", VK_ERROR_LAYER_NOT_PRESENT);
        layers.push_back("VK_LAYER_KHRONOS_validation");
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    if (options.presentation)
        for (const std::string& name : options.presentation->instanceExtensions) extensions.push_back(name.c_str());

    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    // Performance hints are left out: images stay in GENERAL layout by design (compute
    // reads and writes them), which the layer would flag on every copy.
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messengerInfo.pfnUserCallback = &Context::debugCallback;
    messengerInfo.pUserData = this;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    if (options.validation) info.pNext = &messengerInfo;
    check(vkCreateInstance(&info, nullptr, &instance_), "vkCreateInstance");

    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        check(create(instance_, &messengerInfo, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
    }
}

namespace {

int deviceRank(VkPhysicalDeviceType type, bool preferCpu) {
    if (preferCpu) return type == VK_PHYSICAL_DEVICE_TYPE_CPU ? 0 : 1;
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
        default: return 4;
    }
}

bool hasExtension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> extensions(count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
    for (const auto& e : extensions)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// The rasterising passes share a triangle's pixels among a subgroup's lanes (ray_setup.glsl:
// subgroupAny, subgroupBallot and its bit queries, subgroupShuffle).
bool computeHasSubgroupOperations(VkPhysicalDevice device) {
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
    vkGetPhysicalDeviceProperties2(device, &properties);
    const VkSubgroupFeatureFlags needed =
        VK_SUBGROUP_FEATURE_VOTE_BIT | VK_SUBGROUP_FEATURE_BALLOT_BIT | VK_SUBGROUP_FEATURE_SHUFFLE_BIT;
    return (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) && (subgroup.supportedOperations & needed) == needed;
}

}  // namespace

void Context::pickPhysicalDevice(bool preferCpu) {
    uint32_t count = 0;
    check(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "vkEnumeratePhysicalDevices");
    std::vector<VkPhysicalDevice> devices(count);
    check(vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "vkEnumeratePhysicalDevices");

    int bestRank = 1 << 30;
    for (VkPhysicalDevice candidate : devices) {
        if (!hasExtension(candidate, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) continue;
        if (!computeHasSubgroupOperations(candidate)) continue;
        if (surface_ && !hasExtension(candidate, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) continue;
        if (!queueFamilyFor(candidate)) continue;
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(candidate, &props);
        int rank = deviceRank(props.deviceType, preferCpu);
        if (rank < bestRank) {
            bestRank = rank;
            physical_ = candidate;
        }
    }
    if (!physical_ && surface_)
        throw GpuError("no Vulkan device can both compute (with VK_KHR_push_descriptor and subgroup vote, ballot and "
                       "shuffle) and present to the window",
                       VK_ERROR_INCOMPATIBLE_DRIVER);
    if (!physical_)
        throw GpuError("no Vulkan device with VK_KHR_push_descriptor, subgroup vote, ballot and shuffle in compute "
                       "shaders and a compute queue was found (install mesa-vulkan-drivers for the CPU device "
                       "lavapipe)",
                       VK_ERROR_INCOMPATIBLE_DRIVER);
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES, &subgroup};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
    vkGetPhysicalDeviceProperties2(physical_, &properties);
    properties_ = properties.properties;
    driverId_ = driver.driverID;
    subgroupSize_ = std::max(subgroup.subgroupSize, 1u);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memoryProperties_);
    deviceName_ = properties_.deviceName;
}

std::optional<uint32_t> Context::queueFamilyFor(VkPhysicalDevice device) const {
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &familyCount, families.data());
    for (uint32_t i = 0; i < familyCount; ++i) {
        if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
        VkBool32 presents = VK_TRUE;
        if (surface_) check(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface_, &presents),
                            "vkGetPhysicalDeviceSurfaceSupportKHR");
        if (presents) return i;
    }
    return std::nullopt;
}

void Context::createDevice() {
    queueFamily_ = *queueFamilyFor(physical_);
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
    timestampValidBits_ = families[queueFamily_].timestampValidBits;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    std::vector<const char*> extensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (surface_) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    VkPhysicalDeviceFeatures features{};
    VkPhysicalDeviceFeatures available;
    vkGetPhysicalDeviceFeatures(physical_, &available);
    features.shaderInt64 = available.shaderInt64;
    features.fragmentStoresAndAtomics = available.fragmentStoresAndAtomics;

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.pEnabledFeatures = &features;
    check(vkCreateDevice(physical_, &info, nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    cmdPushDescriptorSet = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    check(vkCreateCommandPool(device_, &poolInfo, nullptr, &commandPool_), "vkCreateCommandPool");

    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device_, &fenceInfo, nullptr, &fence_), "vkCreateFence");
}

std::mutex& queueMutex() {
    static std::mutex mutex;
    return mutex;
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    if (lost_) throw DeviceLost("the GPU was lost by an earlier submission; nothing more can run on it", VK_ERROR_DEVICE_LOST);
    const std::lock_guard<std::mutex> lock(queueMutex());  // the pool, the fence and the queue
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = commandPool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd;
    check(vkAllocateCommandBuffers(device_, &alloc, &cmd), "vkAllocateCommandBuffers");

    struct FreeOnExit {
        VkDevice device;
        VkCommandPool pool;
        VkCommandBuffer cmd;
        ~FreeOnExit() {
            if (cmd) vkFreeCommandBuffers(device, pool, 1, &cmd);
        }
    } freeOnExit{device_, commandPool_, cmd};

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    const VkResult submitted = vkQueueSubmit(queue_, 1, &submit, fence_);
    if (submitted == VK_ERROR_DEVICE_LOST) lost_ = true;
    check(submitted, "vkQueueSubmit");
    // A bounded wait: a dispatch that runs away is reported instead of hanging the process.
    const VkResult waited = vkWaitForFences(device_, 1, &fence_, VK_TRUE, uint64_t(watchdogSeconds_ * 1e9));
    if (waited == VK_TIMEOUT || waited == VK_ERROR_DEVICE_LOST) {
        lost_ = true;
        freeOnExit.cmd = VK_NULL_HANDLE;  // still in use by the device: never freed
    }
    if (waited == VK_TIMEOUT) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", watchdogSeconds_);
        throw DeviceLost(std::string("the GPU did not finish a submission within ") + seconds +
                             " s (watchdog, FACETRAY_GPU_WATCHDOG_S); the render was abandoned",
                         VK_ERROR_DEVICE_LOST);
    }
    check(waited, "vkWaitForFences");
    check(vkResetFences(device_, 1, &fence_), "vkResetFences");
}

uint32_t Context::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred) const {
    for (VkMemoryPropertyFlags wanted : {required | preferred, required}) {
        for (uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i) {
            if ((typeBits & (1u << i)) && (memoryProperties_.memoryTypes[i].propertyFlags & wanted) == wanted)
                return i;
        }
    }
    throw GpuError("no Vulkan memory type fits the request", VK_ERROR_FEATURE_NOT_PRESENT);
}

}  // namespace facetray::gpu
