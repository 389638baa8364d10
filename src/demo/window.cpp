#include "window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <dlfcn.h>

#include <cmath>
#include <cstdlib>

#include "errors.h"
#include "vk_check.h"

namespace illum {
namespace {

Window* owner(GLFWwindow* window) { return static_cast<Window*>(glfwGetWindowUserPointer(window)); }

std::string glfwError() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
#ifdef GLFW_PLATFORM
    // GLFW 3.4 (Debian 13) chooses the platform itself and tries Wayland
    // first; without a Wayland session libwayland prints a line of its own
    // ("XDG_RUNTIME_DIR is invalid or not set") before GLFW falls back to X11.
    // So X11 is asked for then, and every error stays one line.
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if (!(wayland && *wayland) && glfwPlatformSupported(GLFW_PLATFORM_X11)) glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
    if (!glfwInit()) {
        const char* display = std::getenv("DISPLAY");
        throw Error("cannot open a window (" + glfwError() + ")" +
                    (display && *display ? "" : ": no DISPLAY; on a machine without a screen, run under xvfb-run"));
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw Error("GLFW finds no Vulkan loader");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        std::string why = glfwError();
        glfwTerminate();
        throw Error("cannot create a window: " + why);
    }
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, keyCallback);
    glfwSetCursorPosCallback(window_, cursorCallback);
    glfwSetScrollCallback(window_, scrollCallback);
    glfwSetMouseButtonCallback(window_, buttonCallback);
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<std::string> Window::requiredInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw Error("GLFW cannot present with Vulkan here: " + glfwError());
    return std::vector<std::string>(names, names + count);
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

// GLFW's X11 accessors are looked up rather than linked: glfw3native.h
// needs the Xrandr headers, and a GLFW built for Wayland alone has no such
// functions. GLFW 3.4 (Debian 13) is on X11 only where it chose that platform.
void* Window::x11Display() const {
#ifdef GLFW_PLATFORM
    if (glfwGetPlatform() != GLFW_PLATFORM_X11) return nullptr;
#endif
    auto get = reinterpret_cast<void* (*)()>(dlsym(RTLD_DEFAULT, "glfwGetX11Display"));
    return get ? get() : nullptr;
}

unsigned long Window::x11Window() const {
    if (!x11Display()) return 0;
    auto get = reinterpret_cast<unsigned long (*)(GLFWwindow*)>(dlsym(RTLD_DEFAULT, "glfwGetX11Window"));
    return get ? get(window_) : 0;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::waitEvents() { glfwWaitEventsTimeout(0.1); }

void Window::framebufferSize(uint32_t& width, uint32_t& height) const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    width = uint32_t(w > 0 ? w : 0);
    height = uint32_t(h > 0 ? h : 0);
}

void Window::setSize(uint32_t width, uint32_t height) {
    // Window size is in screen coordinates; scale so the framebuffer gets the size asked for.
    int fw = 0, fh = 0, ww = 0, wh = 0;
    glfwGetFramebufferSize(window_, &fw, &fh);
    glfwGetWindowSize(window_, &ww, &wh);
    double sx = fw > 0 ? double(ww) / fw : 1.0, sy = fh > 0 ? double(wh) / fh : 1.0;
    glfwSetWindowSize(window_, int(width * sx + 0.5), int(height * sy + 0.5));
}

void Window::keyCallback(GLFWwindow* window, int key, int, int action, int) {
    Window* self = owner(window);
    if (self && self->onKey && (action == GLFW_PRESS || action == GLFW_REPEAT)) self->onKey(key);
}

void Window::cursorCallback(GLFWwindow* window, double x, double y) {
    Window* self = owner(window);
    if (!self) return;
    double dx = x - self->lastX_, dy = y - self->lastY_;
    bool had = self->haveCursor_;
    self->lastX_ = x;
    self->lastY_ = y;
    self->haveCursor_ = true;
    if (!had || !self->onDrag) return;
    for (int button : {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE})
        if (glfwGetMouseButton(window, button) == GLFW_PRESS) self->onDrag(button, dx, dy);
}

void Window::buttonCallback(GLFWwindow* window, int button, int action, int mods) {
    Window* self = owner(window);
    if (!self || button != GLFW_MOUSE_BUTTON_LEFT) return;
    double x, y;
    glfwGetCursorPos(window, &x, &y);
    if (action == GLFW_PRESS) {
        self->pressX_ = x;
        self->pressY_ = y;
    } else if (action == GLFW_RELEASE && std::abs(x - self->pressX_) < 3 && std::abs(y - self->pressY_) < 3 &&
               self->onClick) {
        // Cursor positions are in screen coordinates; the framebuffer may be larger (HiDPI).
        int fw, fh, ww, wh;
        glfwGetFramebufferSize(window, &fw, &fh);
        glfwGetWindowSize(window, &ww, &wh);
        if (ww > 0 && wh > 0 && x >= 0 && y >= 0)
            self->onClick(uint32_t(x * fw / ww), uint32_t(y * fh / wh), (mods & GLFW_MOD_CONTROL) != 0);
    }
}

void Window::scrollCallback(GLFWwindow* window, double, double dy) {
    Window* self = owner(window);
    if (self && self->onScroll) self->onScroll(dy);
}

}  // namespace illum
