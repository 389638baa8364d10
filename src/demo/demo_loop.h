// The demo as one object (runDemo makes it): the window, the device, the
// renderer and the swapchain, and what the controls have changed. Its parts
// are a file each: the frame loop and the state it updates (demo.cpp), a
// frame's recording and presenting (demo_frame.cpp), keys and clicks
// (demo_input.cpp), and where the views go in the window (demo_views.cpp).
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "background_compiler.h"
#include "demo_command.h"
#include "demo_state.h"
#include "demo_ui.h"
#include "gpu_resources.h"
#include "orbit_camera.h"
#include "reference_textures.h"
#include "renderer.h"
#include "scene.h"
#include "swapchain.h"
#include "vk_handle.h"
#include "vulkan_context.h"
#include "window.h"

namespace illum {

// Synchronisation objects of the one frame in flight, and a semaphore per
// swapchain image for presenting (an image's semaphore is free again when
// that image is acquired again).
struct FrameSync {
    const VulkanContext& context;
    OwnedSemaphore acquired;
    std::vector<OwnedSemaphore> rendered;
    OwnedFence done;
    OwnedCommandBuffer cmd;

    explicit FrameSync(const VulkanContext& c);
    // The members go after this, and the last frame may still use them.
    ~FrameSync() { vkDeviceWaitIdle(context.device); }

    OwnedSemaphore semaphore() const;
    void resize(size_t images) {
        while (rendered.size() < images) rendered.push_back(semaphore());
    }
    // A new acquire semaphore: after OUT_OF_DATE the old one may be left signalled or pending.
    void renewAcquired() {
        vkDeviceWaitIdle(context.device);
        acquired = semaphore();
    }
};

class Demo {
public:
    // `filedLights`: the scene's lights with the shadows its file gives them.
    Demo(const DemoCommand& command, Scene scene, std::vector<Light> filedLights);

    int run();

private:
    // Shared memory where it helps: a CPU device, whose swapchain on an X
    // server without DRI3 would send each frame through the socket.
    std::unique_ptr<X11ShmPresenter> openShmPresenter();
    VulkanContext makeContext();

    // The window's keys, drags, scrolls and clicks, where the panel does not take them.
    void connectInput();
    // The demo's key bindings (kDemoKeys names them for --at).
    static int keyCode(const std::string& name);
    void press(int key);
    uint32_t panels() const { return state_.split ? uint32_t(std::size(kSplitMethods)) : 1; }
    // The panel docks at the window's right where the window has room for it
    // beside views at least as wide; a narrower window floats it over them.
    uint32_t dockedPanelPixels() const;
    // Where the views go: the window less the docked panel.
    uint32_t viewsWidth() const { return std::max(swapchain_.extent().width - dockedPanelPixels(), 1u); }
    // A view's size on screen: the views' width shared by the panels.
    VkExtent2D viewSize() const;
    // What the shading pass writes for a view shown at its size: the window's
    // own bytes where its images are sRGB-encoded, which presenting then
    // copies, rather than blitting (converting) 32-bit floats.
    Output copiedOutput() const;
    // This frame's: copied where each view is shaded at its size on screen and
    // the views fill their width exactly; else the floats, blitted (scaled).
    Output frameOutput() const;
    // What each view is shaded at: its size on screen at the scale.
    VkExtent2D shadedSize() const;
    // A window pixel as its panel and the pixel of the shaded image under it.
    struct ShadedPixel {
        uint32_t panel, x, y;
    };
    // (A click on the docked panel does not come here: the panel takes it.)
    ShadedPixel shadedPixel(uint32_t x, uint32_t y) const;

    // Selects the material of the object under the cursor in the panel
    // (the last frame's visibility buffer says which triangle is there).
    void pick(uint32_t x, uint32_t y);

    // Ctrl+click: the model's sum at the pixel, as the last frame showed it
    // (its camera, lights, materials and method), for the panel.
    void explain(uint32_t x, uint32_t y);

    // Where the explained pixel's strongest light is in the view now.
    void placeExplainedLight();

    void resizeNow(uint32_t width, uint32_t height);
    void recreateSwapchain();

    // Lights, materials, camera and ambient as the controls and the animation left them.
    void update();

    bool drawFrame(const std::string& screenshot);
    // What a frame shows of the controls' choices: the method, term, view and culling.
    struct Choice {
        Shading shading;
        Specular specular;
        View view;
        Culling culling;
        bool operator==(const Choice& o) const {
            return shading == o.shading && specular == o.specular && view == o.view && culling == o.culling;
        }
    };
    // The choice this frame shows: the controls', or, while the background
    // thread makes its pipelines, the last one shown (state_.compiling says
    // so). A frame that saves a screenshot, the first frame, and the split
    // view (whose panels have no last choice to fall back on) wait instead.
    Choice shownChoice(const RenderSettings& frame, bool screenshot);
    // The frame's settings for each panel: one, or the split view's four.
    std::vector<RenderSettings> panelSettings(const RenderSettings& frame) const;
    // The first frame's pipelines, made before it on worker threads; on a
    // terminal, a line that counts them once they have taken half a second.
    void prepareFirstFrame(const RenderSettings& frame);

    // --target-ms: every 30 frames, the scale moves toward the one that
    // would give the target if the time went with the pixels shaded, by at
    // most a quarter, in steps of 1/32, so that the targets are not remade
    // every frame.
    void adjustScale();

    // The median of the last `count` values (all of them by default).
    static double median(const std::deque<float>& values, size_t count = DemoState::kHistory);

    void saveScreenshot(const std::string& path, VkExtent2D extent);
    void recordStatistics(uint32_t panels, std::chrono::steady_clock::time_point started);

    const DemoCommand& command_;
    Scene scene_;
    Window window_;
    VulkanContext context_;
    Renderer renderer_;
    Swapchain swapchain_;
    OrbitCamera camera_;
    // The scene's camera fitted to the last shaded size (fitCamera reads
    // every vertex, too slow to repeat each frame for a large model).
    Camera fittedCamera_;
    VkExtent2D fittedFor_{0, 0};
    FrameSync sync_;
    std::unique_ptr<DemoUi> ui_;
    std::unique_ptr<Buffer> readback_;
    DemoState state_;
    std::vector<Light> procedural_;
    bool linearUpscale_ = false;  // the colour format filters linearly: a scaled view is upscaled smoothly
    uint32_t framesSinceAdjusting_ = 0;
    std::vector<Light> shownLights_;  // as the renderer has them: animated, shadows chosen
    std::optional<reference::MipChains> textureChains_;  // for explain(), made at the first Ctrl+click
    uint32_t proceduralFor_ = 0;
    double lastAngle_ = 0.0;
    std::optional<Choice> shown_, requested_;  // the last choice a frame showed, and asked the compiler for
    // Made after the first frame; none where the fault sweeps count calls
    // (their order must not vary), which make every pipeline up front. Last:
    // it goes first, before the renderer it uses.
    std::unique_ptr<BackgroundCompiler> compiler_;
};

}  // namespace illum
