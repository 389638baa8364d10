// A GLFW window for Vulkan (no client API), and what it reports: the
// framebuffer size in pixels (HiDPI-aware), keys, mouse drags and the wheel.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace illum {

class Window {
public:
    // Throws Error when there is no display (say to use xvfb-run) or GLFW fails.
    Window(uint32_t width, uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // What the Vulkan instance needs to present to this window.
    static std::vector<std::string> requiredInstanceExtensions();
    VkSurfaceKHR createSurface(VkInstance instance) const;

    bool shouldClose() const;
    void requestClose();
    void pollEvents();
    void waitEvents();  // blocks until something happens (while minimised)
    void framebufferSize(uint32_t& width, uint32_t& height) const;
    void setSize(uint32_t width, uint32_t height);  // in framebuffer pixels (tests)
    GLFWwindow* handle() const { return window_; }
    // Xlib's Display* and Window for this window, or null and 0 where GLFW
    // is not on X11 (Wayland), for X11ShmPresenter.
    void* x11Display() const;
    unsigned long x11Window() const;

    // Input, delivered as it arrives. Keys are GLFW key codes.
    std::function<void(int key)> onKey;
    std::function<void(int button, double dx, double dy)> onDrag;  // a button held, the cursor moved
    std::function<void(double steps)> onScroll;
    // Left press and release in place; framebuffer pixels; `control`: Ctrl was held.
    std::function<void(uint32_t x, uint32_t y, bool control)> onClick;

private:
    static void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void cursorCallback(GLFWwindow* window, double x, double y);
    static void scrollCallback(GLFWwindow* window, double dx, double dy);
    static void buttonCallback(GLFWwindow* window, int button, int action, int mods);

    GLFWwindow* window_ = nullptr;
    double lastX_ = 0.0, lastY_ = 0.0;
    bool haveCursor_ = false;
    double pressX_ = 0.0, pressY_ = 0.0;
};

}  // namespace illum
