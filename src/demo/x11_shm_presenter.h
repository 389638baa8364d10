// Shows the demo's frames in an X11 window through MIT-SHM, the X server's
// shared-memory images. Where the X server has no DRI3 (Xvfb, VNC servers,
// an Xorg without a GPU driver), Mesa's swapchain for a CPU device sends
// every frame through the X connection's socket, which costs the server
// about 15 ms of CPU a frame at 1280x720 (docs/benchmarks.md): on a 2-core
// machine, time taken from shading. Here the server reads each frame from a
// shared segment instead. Where the server has DRI3, Mesa uses shared
// memory itself, and the demo keeps the swapchain (swapchain.h).
#pragma once

#include <cstdint>
#include <memory>

namespace illum {

class X11ShmPresenter {
public:
    // A presenter for `window` on `display` (Xlib's Display* and Window), or
    // null where this path does not apply: no MIT-SHM, a server with DRI3, a
    // remote display, a visual other than 32-bit BGRX.
    static std::unique_ptr<X11ShmPresenter> open(void* display, unsigned long window);
    ~X11ShmPresenter();
    X11ShmPresenter(const X11ShmPresenter&) = delete;
    X11ShmPresenter& operator=(const X11ShmPresenter&) = delete;

    // (Re)creates the shared image for frames of width x height.
    void resize(uint32_t width, uint32_t height);
    // Shows a frame of the size given to resize(): rows of B8G8R8A8 pixels
    // (alpha ignored), top row first, tightly packed. Returns once the
    // request is sent; the next call first waits until the server has read it.
    void show(const uint8_t* pixels);

private:
    struct X11;  // the Xlib objects, kept out of this header (Xlib's macros clash with names here)
    explicit X11ShmPresenter(std::unique_ptr<X11> x);
    void release();

    std::unique_ptr<X11> x_;
};

}  // namespace illum
