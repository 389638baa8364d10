#include "demo.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <numeric>

#include "camera.h"
#include "demo_state.h"
#include "demo_ui.h"
#include "errors.h"
#include "explain.h"
#include "gpu_barriers.h"
#include "image_output.h"
#include "light_animation.h"
#include "orbit_camera.h"
#include "scene_builder.h"
#include "scene_loader.h"
#include "swapchain.h"
#include "vk_check.h"
#include "vk_handle.h"
#include "vulkan_context.h"
#include "window.h"

namespace illum {

namespace {

int keyCode(const std::string& name) {
    static const std::map<std::string, int> codes = {
        {"1", GLFW_KEY_1}, {"2", GLFW_KEY_2}, {"3", GLFW_KEY_3}, {"b", GLFW_KEY_B}, {"plus", GLFW_KEY_KP_ADD},
        {"minus", GLFW_KEY_KP_SUBTRACT}, {"space", GLFW_KEY_SPACE}, {"r", GLFW_KEY_R}, {"p", GLFW_KEY_P},
        {"f12", GLFW_KEY_F12}, {"s", GLFW_KEY_S}, {"h", GLFW_KEY_H}, {"v", GLFW_KEY_V}, {"u", GLFW_KEY_U}, {"c", GLFW_KEY_C},
        {"escape", GLFW_KEY_ESCAPE}};
    auto it = codes.find(name);
    return it == codes.end() ? GLFW_KEY_UNKNOWN : it->second;
}

// VmRSS from /proc/self/status (Linux); 0 where it cannot be read.
uint64_t residentMemoryKiB() {
    std::FILE* status = std::fopen("/proc/self/status", "r");
    if (!status) return 0;
    char line[256];
    unsigned long long kib = 0;
    while (std::fgets(line, sizeof line, status))
        if (std::sscanf(line, "VmRSS: %llu kB", &kib) == 1) break;
    std::fclose(status);
    return kib;
}

std::string timestampedName() {
    auto now = std::chrono::system_clock::now();
    std::time_t t = std::chrono::system_clock::to_time_t(now);
    int ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
    char name[64];
    std::strftime(name, sizeof(name), "illum-%Y%m%d-%H%M%S", std::localtime(&t));
    return std::string(name) + "-" + std::to_string(ms) + ".png";
}

void barrier(VkCommandBuffer cmd, VkImage image, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
             VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, VkImageLayout newLayout) {
    imageBarrier(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, srcStage, srcAccess, oldLayout, dstStage, dstAccess, newLayout);
}

// Synchronisation objects of the one frame in flight, and a semaphore per
// swapchain image for presenting (an image's semaphore is free again when
// that image is acquired again).
struct FrameSync {
    const VulkanContext& context;
    OwnedSemaphore acquired;
    std::vector<OwnedSemaphore> rendered;
    OwnedFence done;
    OwnedCommandBuffer cmd;

    explicit FrameSync(const VulkanContext& c) : context(c) {
        acquired = semaphore();
        VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence fence;
        VK_CHECK_CREATE(vkCreateFence(c.device, &fi, nullptr, &fence));
        done = OwnedFence(c.device, fence);
        VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        ai.commandPool = c.commandPool;
        ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        ai.commandBufferCount = 1;
        VkCommandBuffer allocated;
        VK_CHECK_CREATE(vkAllocateCommandBuffers(c.device, &ai, &allocated));
        cmd = OwnedCommandBuffer({c.device, c.commandPool}, allocated);
    }
    // The members go after this, and the last frame may still use them.
    ~FrameSync() { vkDeviceWaitIdle(context.device); }

    OwnedSemaphore semaphore() const {
        VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s;
        VK_CHECK_CREATE(vkCreateSemaphore(context.device, &si, nullptr, &s));
        return OwnedSemaphore(context.device, s);
    }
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
    Demo(const DemoCommand& command, Scene scene, std::vector<Light> filedLights)
        : command_(command),
          scene_(std::move(scene)),
          window_(command.settings.width, command.settings.height, "illum: " + command.scene),
          context_(makeContext()),
          renderer_(context_, scene_),
          swapchain_(context_, command.present, openShmPresenter()),
          camera_(scene_.camera),
          sync_(context_) {
        uint32_t w, h;
        window_.framebufferSize(w, h);
        swapchain_.recreate(std::max(w, 1u), std::max(h, 1u));
        sync_.resize(swapchain_.images().size());
        if (command.ui) ui_ = std::make_unique<DemoUi>(context_, window_, swapchain_);

        state_.shading = command.settings.shading;
        state_.specular = command.settings.specular;
        state_.view = command.settings.view;
        state_.split = command.split;
        state_.shadows = command.sceneOptions.shadows;
        state_.canCastShadows = context_.rayQueries;
        state_.showUi = command.ui;
        state_.paused = command.paused;
        state_.scale = state_.maxScale = float(command.scale);
        state_.targetMs = float(command.targetMs.value_or(0.0));
        VkFormatProperties colour;
        vkGetPhysicalDeviceFormatProperties(context_.physicalDevice, Renderer::kColourFormat, &colour);
        linearUpscale_ = (colour.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) != 0;
        state_.speed = kDefaultAnimationSpeed;
        state_.lights = std::move(filedLights);
        state_.proceduralCount = command.proceduralLights.value_or(0);
        state_.seed = command.seed;
        state_.materials = scene_.materials;
        state_.ambient = scene_.ambient;

        window_.onKey = [this](int key) {
            if (!(ui_ && state_.showUi && ui_->wantsKeyboard())) press(key);
        };
        window_.onDrag = [this](int button, double dx, double dy) {
            if (ui_ && state_.showUi && ui_->wantsMouse()) return;
            if (button == GLFW_MOUSE_BUTTON_LEFT) camera_.orbit(dx, dy);
            else camera_.pan(dx, dy, swapchain_.extent().height);
        };
        window_.onScroll = [this](double steps) {
            if (!(ui_ && state_.showUi && ui_->wantsMouse())) camera_.zoom(steps);
        };
        window_.onClick = [this](uint32_t x, uint32_t y, bool control) {
            if (ui_ && state_.showUi && ui_->wantsMouse()) return;
            if (control) explain(x, y);
            else pick(x, y);
        };
        // Switching later never waits for a compile (culling's made on first use, and the
        // other output's, when a resize or the scale moves between a copy and a blit).
        renderer_.createAllPipelines(false, command_.settings.gbuffer, frameOutput());
    }

    int run() {
        uint32_t frame = 0;
        while (!window_.shouldClose() && (command_.frames == 0 || frame < command_.frames)) {
            window_.pollEvents();
            uint32_t w, h;
            window_.framebufferSize(w, h);
            if (w == 0 || h == 0) {  // minimised: wait for the window to come back, without spinning
                window_.waitEvents();
                continue;
            }
            for (const DemoAction& a : command_.actions) {
                if (a.frame != frame) continue;
                if (a.kind == DemoAction::Kind::Key) press(keyCode(a.key));
                if (a.kind == DemoAction::Kind::Resize) resizeNow(a.width, a.height);
                if (a.kind == DemoAction::Kind::Explain) {
                    explain(a.width, a.height);
                    if (state_.explained) std::fputs(state_.explained->text.c_str(), stdout);
                }
                if (a.kind == DemoAction::Kind::Memory)
                    std::printf("illum: frame %u (%s): resident memory %llu KiB\n", frame, a.label.c_str(),
                                static_cast<unsigned long long>(residentMemoryKiB()));
                std::fflush(stdout);  // scripted output as it happens, also into a pipe
            }
            window_.framebufferSize(w, h);
            if (w != swapchain_.extent().width || h != swapchain_.extent().height) recreateSwapchain();

            std::string screenshot;
            for (const DemoAction& a : command_.actions)
                if (a.frame == frame && a.kind == DemoAction::Kind::Screenshot) screenshot = a.file;
            if (command_.frames && frame + 1 == command_.frames && !command_.screenshot.empty())
                screenshot = command_.screenshot;
            if (state_.screenshotRequested) {
                screenshot = timestampedName();
                state_.screenshotRequested = false;
            }
            if (!drawFrame(screenshot)) continue;  // the swapchain was out of date: try again
            if (!state_.paused) state_.time += kAnimationStep;
            ++frame;
        }
        vkDeviceWaitIdle(context_.device);
        if (command_.frames)
            std::fprintf(stderr,
                         "illum: %u frames; the last shaded each view at %ux%u (scale %.3g); of the last %zu, the "
                         "median frame took %.1f ms (mean %.1f), its passes %.1f ms of GPU time%s\n",
                         frame, state_.shadedWidth, state_.shadedHeight, state_.scale, state_.frameMs.size(),
                         median(state_.frameMs),
                         std::accumulate(state_.frameMs.begin(), state_.frameMs.end(), 0.0) /
                             double(std::max<size_t>(1, state_.frameMs.size())),
                         median(state_.gpuMs), swapchain_.copiedToWindow() ? "; shown through X shared memory" : "");
        return 0;
    }

    std::string deviceName() const { return context_.chosenDevice().name; }

private:
    // Shared memory where it helps: a CPU device, whose swapchain on an X
    // server without DRI3 would send each frame through the socket.
    std::unique_ptr<X11ShmPresenter> openShmPresenter() {
        if (!command_.sharedMemory) return nullptr;
        VkPhysicalDeviceProperties properties;
        vkGetPhysicalDeviceProperties(context_.physicalDevice, &properties);
        if (properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return nullptr;
        return X11ShmPresenter::open(window_.x11Display(), window_.x11Window());
    }

    VulkanContext makeContext() {
        ContextOptions options{command_.validation, command_.device};
        options.instanceExtensions = Window::requiredInstanceExtensions();
        options.createSurface = [this](VkInstance instance) { return window_.createSurface(instance); };
        return VulkanContext(options);
    }

    void press(int key) {
        switch (key) {
            case GLFW_KEY_1: state_.shading = Shading::Flat; break;
            case GLFW_KEY_2: state_.shading = Shading::Gouraud; break;
            case GLFW_KEY_3: state_.shading = Shading::Phong; break;
            case GLFW_KEY_B:
                state_.specular = state_.specular == Specular::Blinn ? Specular::Phong : Specular::Blinn;
                break;
            case GLFW_KEY_EQUAL:
            case GLFW_KEY_KP_ADD:
                state_.proceduralCount = std::min(std::max(state_.proceduralCount * 2, 1u), 1u << 20);
                state_.lightsChanged = true;
                break;
            case GLFW_KEY_MINUS:
            case GLFW_KEY_KP_SUBTRACT:
                state_.proceduralCount /= 2;
                state_.lightsChanged = true;
                break;
            case GLFW_KEY_SPACE: state_.paused = !state_.paused; break;
            case GLFW_KEY_R: camera_.reset(); break;
            case GLFW_KEY_P:
            case GLFW_KEY_F12: state_.screenshotRequested = true; break;
            case GLFW_KEY_S: state_.split = !state_.split; break;
            case GLFW_KEY_H:  // scene, on, off, scene, ...
                if (!state_.canCastShadows) break;
                state_.shadows = state_.shadows == ShadowChoice::Scene ? ShadowChoice::On
                                 : state_.shadows == ShadowChoice::On  ? ShadowChoice::Off
                                                                       : ShadowChoice::Scene;
                state_.lightsChanged = true;
                break;
            case GLFW_KEY_V: state_.view = View((int(state_.view) + 1) % 6); break;
            case GLFW_KEY_U: state_.showUi = !state_.showUi; break;
            case GLFW_KEY_C: state_.culling = state_.culling == Culling::None ? Culling::Tiled : Culling::None; break;
            case GLFW_KEY_ESCAPE: window_.requestClose(); break;
            default: break;
        }
    }

    uint32_t panels() const { return state_.split ? 3 : 1; }
    // The panel docks at the window's right where the window has room for it
    // beside views at least as wide; a narrower window floats it over them.
    uint32_t dockedPanelPixels() const {
        if (!ui_ || !state_.showUi) return 0;
        uint32_t panel = ui_->panelPixels();
        return swapchain_.extent().width >= 2 * panel ? panel : 0;
    }
    // Where the views go: the window less the docked panel.
    uint32_t viewsWidth() const { return std::max(swapchain_.extent().width - dockedPanelPixels(), 1u); }
    // A view's size on screen: the views' width shared by the panels.
    VkExtent2D viewSize() const {
        return {std::max(viewsWidth() / panels(), 1u), std::max(swapchain_.extent().height, 1u)};
    }
    // What the shading pass writes for a view shown at its size: the window's
    // own bytes where its images are sRGB-encoded, which presenting then
    // copies, rather than blitting (converting) 32-bit floats.
    Output copiedOutput() const {
        switch (swapchain_.format()) {
            case VK_FORMAT_B8G8R8A8_SRGB: return Output::SrgbBgra;
            case VK_FORMAT_R8G8B8A8_SRGB: return Output::SrgbRgba;
            default: return Output::Linear;
        }
    }
    // This frame's: copied where each view is shaded at its size on screen and
    // the views fill their width exactly; else the floats, blitted (scaled).
    Output frameOutput() const {
        const VkExtent2D view = viewSize(), shaded = shadedSize();
        const bool atSize = shaded.width == view.width && shaded.height == view.height;
        return atSize && viewsWidth() % panels() == 0 ? copiedOutput() : Output::Linear;
    }
    // What each view is shaded at: its size on screen at the scale.
    VkExtent2D shadedSize() const {
        VkExtent2D view = viewSize();
        return {std::max(uint32_t(std::lround(view.width * double(state_.scale))), 1u),
                std::max(uint32_t(std::lround(view.height * double(state_.scale))), 1u)};
    }
    // A window pixel as its panel and the pixel of the shaded image under it.
    struct ShadedPixel {
        uint32_t panel, x, y;
    };
    // (A click on the docked panel does not come here: the panel takes it.)
    ShadedPixel shadedPixel(uint32_t x, uint32_t y) const {
        VkExtent2D view = viewSize(), shaded = shadedSize();
        uint32_t panel = std::min(x / view.width, panels() - 1);
        uint32_t inView = std::min(x - panel * view.width, view.width - 1), row = std::min(y, view.height - 1);
        return {panel, uint32_t(uint64_t(inView) * shaded.width / view.width),
                uint32_t(uint64_t(row) * shaded.height / view.height)};
    }

    // Selects the material of the object under the cursor in the panel
    // (the last frame's visibility buffer says which triangle is there).
    void pick(uint32_t x, uint32_t y) {
        ShadedPixel at = shadedPixel(x, y);
        uint32_t id = renderer_.triangleAt(at.x, at.y);
        if (id == 0) return;
        state_.selectedMaterial = int(scene_.vertices[scene_.indices[3 * size_t(id - 1)]].material);
        state_.materialPicked = true;
    }

    // Ctrl+click: the model's sum at the pixel, as the last frame showed it
    // (its camera, lights, materials and method), for the panel.
    void explain(uint32_t x, uint32_t y) {
        const ShadedPixel at = shadedPixel(x, y);
        const uint32_t panel = at.panel, px = at.x, py = at.y;
        const VkExtent2D shaded = shadedSize();
        const Shading splitMethods[3] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
        RenderSettings settings{shaded.width, shaded.height, state_.split ? splitMethods[panel] : state_.shading,
                                state_.specular};
        Scene shown = scene_;
        shown.camera = camera_.camera();
        shown.lights = shownLights_;
        shown.materials = state_.materials;
        shown.ambient = state_.ambient;
        if (!textureChains_) textureChains_ = reference::mipChains(scene_);
        ExplainedPixel pixel;
        pixel.x = px;
        pixel.y = py;
        pixel.settings = settings;
        pixel.model = reference::explainPixel(shown, *textureChains_, settings, renderer_.materialInputs(), px, py,
                                              renderer_.triangleAt(px, py), true);
        DemoState::Explained explained;
        explained.text = explanationText(shown, pixel);
        explained.pixel = glm::vec2(x, y);
        explained.panel = panel;
        explained.light = strongestLight(shown, pixel.model);
        state_.explained = std::move(explained);
    }

    // Where the explained pixel's strongest light is in the view now.
    void placeExplainedLight() {
        if (!state_.explained) return;
        DemoState::Explained& e = *state_.explained;
        e.lightOnScreen.reset();
        if (e.light < 0 || size_t(e.light) >= shownLights_.size()) return;
        const Light& light = shownLights_[size_t(e.light)];
        if (light.type == LightType::Directional) return;
        const VkExtent2D view = viewSize(), shaded = shadedSize();
        glm::dvec4 clip = cameraRays(camera_.camera(), shaded.width, shaded.height).viewProjection *
                          glm::dvec4(glm::dvec3(light.position), 1.0);
        if (clip.w <= 0.0) return;
        glm::dvec2 at((clip.x / clip.w * 0.5 + 0.5) * view.width, (clip.y / clip.w * 0.5 + 0.5) * view.height);
        if (at.x < 0.0 || at.y < 0.0 || at.x > view.width || at.y > view.height) return;  // outside the panel's view
        e.lightOnScreen = glm::vec2(float(at.x + e.panel * view.width), float(at.y));
    }

    void resizeNow(uint32_t width, uint32_t height) {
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

    void recreateSwapchain() {
        uint32_t w, h;
        window_.framebufferSize(w, h);
        swapchain_.recreate(std::max(w, 1u), std::max(h, 1u));
        sync_.resize(swapchain_.images().size());
        if (ui_) ui_->swapchainRecreated(swapchain_);
    }

    // Lights, materials, camera and ambient as the controls and the animation left them.
    void update() {
        if (proceduralFor_ != state_.proceduralCount) {
            Scene spread;  // the procedural lights depend on the scene's bounds only
            spread.bounds = scene_.bounds;
            addProceduralLights(spread, state_.proceduralCount, state_.seed);
            procedural_ = std::move(spread.lights);
            proceduralFor_ = state_.proceduralCount;
            state_.lightsChanged = true;
        }
        double angle = state_.speed * state_.time;
        if (state_.lightsChanged || angle != lastAngle_) {
            std::vector<Light> all = state_.lights;
            all.insert(all.end(), procedural_.begin(), procedural_.end());
            lastAngle_ = angle;
            shownLights_ = withShadows(animateLights(all, scene_, angle), state_.shadows);
            renderer_.setLights(shownLights_);
            state_.lightsChanged = false;
        }
        if (state_.materialsChanged) {
            renderer_.setMaterials(state_.materials);
            state_.materialsChanged = false;
        }
        // A fitted camera frames the bounds in each panel's shape; the scene's own
        // camera shows each panel what it shows across the views' whole width.
        const VkExtent2D shaded = shadedSize();
        camera_.restart(widenedForPanels(fittedToView(scene_.camera, scene_.bounds, shaded.width, shaded.height),
                                         panels()));
        renderer_.setCamera(camera_.camera());
        renderer_.setAmbient(state_.ambient);
        placeExplainedLight();
    }

    bool drawFrame(const std::string& screenshot) {
        auto started = std::chrono::steady_clock::now();
        update();
        const uint32_t docked = dockedPanelPixels();
        if (ui_ && state_.showUi) ui_->build(state_, context_.chosenDevice().name.c_str(), docked > 0);

        uint32_t image = 0;
        VkResult acquired = swapchain_.acquire(sync_.acquired, image);
        if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
            sync_.renewAcquired();
            recreateSwapchain();
            return false;
        }
        if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);

        VkExtent2D extent = swapchain_.extent(), shaded = shadedSize();
        const uint32_t panels = this->panels();
        RenderSettings settings{shaded.width,  shaded.height,  state_.shading,
                                state_.specular, state_.view, state_.culling, command_.settings.gbuffer, frameOutput()};
        state_.shadedWidth = shaded.width;
        state_.shadedHeight = shaded.height;
        renderer_.prepareFrame(settings);

        VkCommandBuffer cmd = sync_.cmd;
        VK_CHECK(vkResetCommandBuffer(cmd, 0));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
        VkImage target = swapchain_.images()[image];
        barrier(cmd, target, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED,
                VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        if (docked) {  // the docked panel's strip: no view is blitted there, the panel draws over it
            VkClearColorValue black{};
            VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            vkCmdClearColorImage(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &all);
            barrier(cmd, target, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        }
        const Shading splitMethods[3] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
        for (uint32_t p = 0; p < panels; ++p) {
            if (state_.split) settings.shading = splitMethods[p];
            renderer_.recordFrame(cmd, settings, p);
            const uint32_t views = viewsWidth();
            if (settings.output != Output::Linear) {  // the window's bytes, at its size (frameOutput)
                VkImageCopy region{};
                region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                region.dstSubresource = region.srcSubresource;
                region.dstOffset = {int32_t(views * p / panels), 0, 0};
                region.extent = {settings.width, settings.height, 1};
                vkCmdCopyImage(cmd, renderer_.displayImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
                continue;
            }
            // Panels tile the width exactly; a full-size panel is copied as is (NEAREST), a
            // scaled one filtered (LINEAR, in linear light, where the device can).
            VkImageBlit region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.srcOffsets[1] = {int32_t(settings.width), int32_t(settings.height), 1};
            region.dstSubresource = region.srcSubresource;
            region.dstOffsets[0] = {int32_t(views * p / panels), 0, 0};
            region.dstOffsets[1] = {int32_t(views * (p + 1) / panels), int32_t(extent.height), 1};
            bool filtered = linearUpscale_ && (shaded.width != viewSize().width || shaded.height != viewSize().height);
            vkCmdBlitImage(cmd, renderer_.colourImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region,
                           filtered ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
        }
        VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        VkPipelineStageFlags2 lastStage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        VkAccessFlags2 lastAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        if (ui_ && state_.showUi) {
            ui_->record(cmd, image, extent);
            layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
            lastStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
            lastAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
        }
        bool capture = !screenshot.empty();
        if (capture && !swapchain_.canBeRead()) {
            std::fprintf(stderr, "illum: this window's images cannot be read back; no screenshot\n");
            capture = false;
        }
        const bool copied = swapchain_.copiedToWindow();  // then the frame's bytes go to the window from readback_
        if (capture || copied) {
            size_t bytes = size_t(extent.width) * extent.height * 4;
            if (!readback_ || readback_->size() < bytes)
                readback_ = std::make_unique<Buffer>(context_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
            barrier(cmd, target, lastStage, lastAccess, layout, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
            VkBufferImageCopy copy{};
            copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            copy.imageExtent = {extent.width, extent.height, 1};
            vkCmdCopyImageToBuffer(cmd, target, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_->handle(), 1, &copy);
            layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            lastStage = VK_PIPELINE_STAGE_2_COPY_BIT;
            lastAccess = 0;
        }
        if (!copied)
            barrier(cmd, target, lastStage, lastAccess, layout, VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
        VK_CHECK(vkEndCommandBuffer(cmd));

        VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        wait.semaphore = sync_.acquired;
        wait.stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
        VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
        signal.semaphore = sync_.rendered[image];
        signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        cmdInfo.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.waitSemaphoreInfoCount = copied ? 0 : 1;
        submit.pWaitSemaphoreInfos = &wait;
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &cmdInfo;
        submit.signalSemaphoreInfoCount = copied ? 0 : 1;
        submit.pSignalSemaphoreInfos = &signal;
        VK_CHECK(vkResetFences(context_.device, 1, sync_.done.address()));
        VK_CHECK_SUBMIT(vkQueueSubmit2(context_.queue, 1, &submit, sync_.done));

        VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        present.waitSemaphoreCount = 1;
        present.pWaitSemaphores = sync_.rendered[image].address();
        VkSwapchainKHR swapchain = swapchain_.handle();
        present.swapchainCount = 1;
        present.pSwapchains = &swapchain;
        present.pImageIndices = &image;
        VkResult presented = copied ? VK_SUCCESS : vkQueuePresentKHR(context_.queue, &present);
        VK_CHECK(vkWaitForFences(context_.device, 1, sync_.done.address(), VK_TRUE, UINT64_MAX));
        if (copied) swapchain_.showCopied(static_cast<const uint8_t*>(readback_->mapped()));
        if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR)
            recreateSwapchain();
        else
            VK_CHECK(presented);

        if (capture) saveScreenshot(screenshot, extent);
        recordStatistics(panels, started);
        adjustScale();
        return true;
    }

    // --target-ms: every 30 frames, the scale moves toward the one that
    // would give the target if the time went with the pixels shaded, by at
    // most a quarter, in steps of 1/32, so that the targets are not remade
    // every frame.
    void adjustScale() {
        if (state_.targetMs <= 0.0f || ++framesSinceAdjusting_ < 30) return;
        framesSinceAdjusting_ = 0;
        double recent = median(state_.frameMs, 30);
        if (!(recent > 0.0)) return;
        double wanted = state_.scale * std::clamp(std::sqrt(state_.targetMs / recent), 0.75, 1.25);
        state_.scale = float(std::clamp(std::round(wanted * 32.0) / 32.0, 0.1, double(state_.maxScale)));
    }

    // The median of the last `count` values (all of them by default).
    static double median(const std::deque<float>& values, size_t count = DemoState::kHistory) {
        if (values.empty()) return 0.0;
        std::vector<float> sorted(values.end() - ptrdiff_t(std::min(count, values.size())), values.end());
        std::nth_element(sorted.begin(), sorted.begin() + ptrdiff_t(sorted.size() / 2), sorted.end());
        return sorted[sorted.size() / 2];
    }

    void saveScreenshot(const std::string& path, VkExtent2D extent) {
        size_t pixels = size_t(extent.width) * extent.height;
        std::vector<uint8_t> rgba(pixels * 4);
        std::memcpy(rgba.data(), readback_->mapped(), rgba.size());
        VkFormat f = swapchain_.format();
        if (f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM)
            for (size_t i = 0; i < pixels; ++i) std::swap(rgba[4 * i], rgba[4 * i + 2]);
        for (size_t i = 0; i < pixels; ++i) rgba[4 * i + 3] = 255;
        writePng(path, extent.width, extent.height, rgba);
        std::fprintf(stderr, "illum: saved %s\n", path.c_str());
    }

    void recordStatistics(uint32_t panels, std::chrono::steady_clock::time_point started) {
        state_.lastPasses.clear();
        double gpu = 0.0;
        for (uint32_t p = 0; p < panels; ++p) {
            state_.lastPasses.push_back(renderer_.passTimes(p));
            gpu += state_.lastPasses.back().total;
        }
        state_.lastFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
        state_.frameMs.push_back(float(state_.lastFrameMs));
        state_.gpuMs.push_back(float(gpu));
        while (state_.frameMs.size() > DemoState::kHistory) state_.frameMs.pop_front();
        while (state_.gpuMs.size() > DemoState::kHistory) state_.gpuMs.pop_front();
    }

    const DemoCommand& command_;
    Scene scene_;
    Window window_;
    VulkanContext context_;
    Renderer renderer_;
    Swapchain swapchain_;
    OrbitCamera camera_;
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
};

}  // namespace

int runDemo(const DemoCommand& command) {
    // The lights as the scene file marks them, for the panel's "scene"
    // choice; the renderer starts with the command line's.
    SceneOptions asFiled = command.sceneOptions;
    asFiled.shadows = ShadowChoice::Scene;
    Scene scene = loadSceneForCommand(command.scene, asFiled);
    std::vector<Light> filedLights = scene.lights;
    scene.lights = withShadows(std::move(scene.lights), command.sceneOptions.shadows);
    uint32_t before = validationMessageCount();
    {
        Demo demo(command, std::move(scene), std::move(filedLights));
        demo.run();
    }
    uint32_t messages = validationMessageCount() - before;
    if (command.validation && messages > 0) {
        std::fprintf(stderr, "illum: the validation layer reported %u message(s)\n", messages);
        return 1;
    }
    return 0;
}

}  // namespace illum
