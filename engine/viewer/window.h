// A GLFW window for Vulkan (no OpenGL context) and what a Vulkan context needs to present
// to it: the window system's instance extensions and the window's surface.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace facetray::viewer {

class Window {
public:
    // Initialises GLFW; errors (no display, no Vulkan loader) are thrown as one sentence.
    Window(const std::string& title, uint32_t width, uint32_t height);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    std::vector<std::string> requiredInstanceExtensions() const;
    VkSurfaceKHR createSurface(VkInstance instance) const;
    // The drawable size in pixels (0 x 0 while minimised).
    VkExtent2D framebufferSize() const;
    bool closeRequested() const;

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace facetray::viewer
