#include "x11_window_grab.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace illum::test {

bool grabWindow(uint32_t width, uint32_t height, std::vector<unsigned char>& rgb,
                std::string& why) {
    Display* display = XOpenDisplay(nullptr);
    if (!display) {
        why = "cannot open DISPLAY";
        return false;
    }
    Window root = DefaultRootWindow(display), rootReturn, parent, *children = nullptr;
    unsigned count = 0;
    XQueryTree(display, root, &rootReturn, &parent, &children, &count);
    bool found = false;
    for (unsigned i = 0; i < count && !found; ++i) {
        XWindowAttributes a;
        if (!XGetWindowAttributes(display, children[i], &a) || a.map_state != IsViewable ||
            uint32_t(a.width) != width || uint32_t(a.height) != height)
            continue;
        XImage* image = XGetImage(display, children[i], 0, 0, width, height, AllPlanes, ZPixmap);
        if (!image) break;
        rgb.resize(size_t(width) * height * 3);
        for (uint32_t y = 0; y < height; ++y)
            for (uint32_t x = 0; x < width; ++x) {
                unsigned long pixel = XGetPixel(image, int(x), int(y));
                unsigned char* out = &rgb[(size_t(y) * width + x) * 3];
                out[0] = (unsigned char)((pixel & image->red_mask) >> 16);
                out[1] = (unsigned char)((pixel & image->green_mask) >> 8);
                out[2] = (unsigned char)(pixel & image->blue_mask);
            }
        XDestroyImage(image);
        found = true;
    }
    if (children) XFree(children);
    XCloseDisplay(display);
    if (!found)
        why = "no viewable " + std::to_string(width) + "x" + std::to_string(height) + " window";
    return found;
}

}  // namespace illum::test
