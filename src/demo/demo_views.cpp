// Where the views go in the window: the docked panel's strip, each view's
// size on screen and shaded, what the shading pass writes for it, and the
// window's size when it changes.
#include <algorithm>
#include <cmath>

#include "demo_loop.h"

namespace illum {

uint32_t Demo::dockedPanelPixels() const {
    if (!ui_ || !state_.showUi) return 0;
    uint32_t panel = ui_->panelPixels();
    return swapchain_.extent().width >= 2 * panel ? panel : 0;
}

VkExtent2D Demo::viewSize() const {
    return {std::max(viewsWidth() / panels(), 1u), std::max(swapchain_.extent().height, 1u)};
}

Output Demo::copiedOutput() const {
    switch (swapchain_.format()) {
        case VK_FORMAT_B8G8R8A8_SRGB: return Output::SrgbBgra;
        case VK_FORMAT_R8G8B8A8_SRGB: return Output::SrgbRgba;
        default: return Output::Linear;
    }
}

Output Demo::frameOutput() const {
    const VkExtent2D view = viewSize(), shaded = shadedSize();
    const bool atSize = shaded.width == view.width && shaded.height == view.height;
    return atSize && viewsWidth() % panels() == 0 ? copiedOutput() : Output::Linear;
}

VkExtent2D Demo::shadedSize() const {
    VkExtent2D view = viewSize();
    return {std::max(uint32_t(std::lround(view.width * double(state_.scale))), 1u),
            std::max(uint32_t(std::lround(view.height * double(state_.scale))), 1u)};
}

Demo::ShadedPixel Demo::shadedPixel(uint32_t x, uint32_t y) const {
    VkExtent2D view = viewSize(), shaded = shadedSize();
    uint32_t panel = std::min(x / view.width, panels() - 1);
    uint32_t inView = std::min(x - panel * view.width, view.width - 1), row = std::min(y, view.height - 1);
    return {panel, uint32_t(uint64_t(inView) * shaded.width / view.width),
            uint32_t(uint64_t(row) * shaded.height / view.height)};
}

void Demo::resizeNow(uint32_t width, uint32_t height) {
    window_.setSize(width, height);
    // The window system answers asynchronously; wait (briefly) until it has.
    for (int i = 0; i < 200; ++i) {
        uint32_t w, h;
        window_.pollEvents();
        window_.framebufferSize(w, h);
        if (w == width && h == height) break;
        window_.waitEvents();
    }
}

void Demo::recreateSwapchain() {
    uint32_t w, h;
    window_.framebufferSize(w, h);
    swapchain_.recreate(std::max(w, 1u), std::max(h, 1u));
    sync_.resize(swapchain_.images().size());
    if (ui_) ui_->swapchainRecreated(swapchain_);
}

}  // namespace illum
