// The Vulkan instance, the chosen physical device, one compute queue and the command
// pool everything else records into. A windowed viewer asks for presentation as well: the
// queue then also presents to its window's surface (ContextOptions::presentation).
//
// Device choice: FACETRAY_DEVICE=cpu (and every test) picks Mesa's lavapipe; otherwise
// the best device (discrete > integrated > virtual > CPU). FACETRAY_VALIDATION=1 turns on
// the Khronos validation layer; every message it prints is counted, and tests fail on any.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace facetray::gpu {

// Any Vulkan failure: the message names the call and the VkResult.
class GpuError : public std::runtime_error {
public:
    GpuError(const std::string& what, VkResult result) : std::runtime_error(what), result_(result) {}
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

// Allocation failed for lack of device or host memory; callers may retry with less.
class OutOfDeviceMemory : public GpuError {
public:
    using GpuError::GpuError;
};

// The device was lost (driver reset, hang, fault). Nothing on it can be used any more.
class DeviceLost : public GpuError {
public:
    using GpuError::GpuError;
};

// Throws the matching GpuError subclass when result is not VK_SUCCESS.
void check(VkResult result, const char* call);

const char* resultName(VkResult result);

struct ContextOptions {
    bool validation = false;  // Khronos validation layer
    bool preferCpu = false;   // lavapipe even when a GPU is present
    // Receives every validation message; the default prints to stderr.
    std::function<void(const std::string&)> onValidationMessage;
    // How long submitAndWait waits for one submission before it reports the device lost.
    double watchdogSeconds = 600.0;

    // Presentation to a window, off for headless runs. The instance gets the window
    // system's extensions, `createSurface` makes the window's surface once the instance
    // exists, and the device is one whose compute queue can present to that surface, with
    // VK_KHR_swapchain enabled.
    struct Presentation {
        std::vector<std::string> instanceExtensions;
        std::function<VkSurfaceKHR(VkInstance)> createSurface;
    };
    std::optional<Presentation> presentation;

    // Options from the environment: FACETRAY_VALIDATION=1, FACETRAY_DEVICE=cpu,
    // FACETRAY_GPU_WATCHDOG_S=<seconds>.
    static ContextOptions fromEnvironment();
};

class Context {
public:
    explicit Context(const ContextOptions& options = ContextOptions::fromEnvironment());
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    VkCommandPool commandPool() const { return commandPool_; }
    // The window's surface; VK_NULL_HANDLE without presentation.
    VkSurfaceKHR surface() const { return surface_; }

    const std::string& deviceName() const { return deviceName_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memoryProperties_; }
    double timestampPeriodNs() const { return properties_.limits.timestampPeriod; }
    VkDriverId driverId() const { return driverId_; }
    // Invocations that run in lockstep (on llvmpipe: the lanes of one SIMD batch).
    uint32_t subgroupSize() const { return subgroupSize_; }
    bool timestampsSupported() const { return timestampValidBits_ != 0; }

    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet = nullptr;

    // Validation messages seen so far (0 when validation is off).
    uint32_t validationMessageCount() const { return validationMessages_; }

    // Records commands into a fresh primary command buffer, submits it and waits at most
    // the watchdog time; throws DeviceLost if the device is lost or the time runs out (the
    // context is then unusable and its destructor does not wait for the device).
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);
    bool lost() const { return lost_; }

    uint32_t findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                            VkMemoryPropertyFlags preferred) const;

private:
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                        VkDebugUtilsMessageTypeFlagsEXT,
                                                        const VkDebugUtilsMessengerCallbackDataEXT*,
                                                        void*);
    void createInstance(const ContextOptions& options);
    void pickPhysicalDevice(bool preferCpu);
    // The first queue family that computes (and presents to the surface, if there is one).
    std::optional<uint32_t> queueFamilyFor(VkPhysicalDevice device) const;
    void createDevice();

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    uint32_t timestampValidBits_ = 0;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memoryProperties_{};
    VkDriverId driverId_{};
    uint32_t subgroupSize_ = 1;
    std::string deviceName_;
    std::function<void(const std::string&)> onValidationMessage_;
    uint32_t validationMessages_ = 0;
    double watchdogSeconds_ = 600.0;
    bool lost_ = false;
};

}  // namespace facetray::gpu
