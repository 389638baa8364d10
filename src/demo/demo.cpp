// `illum demo`: the scene loaded as the command asks, and the frame loop:
// each frame's scripted input, the state the controls and the animation
// left, the frame drawn (demo_frame.cpp), and its statistics.
#include "demo.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <numeric>

#include "demo_loop.h"
#include "errors.h"
#include "light_animation.h"
#include "scene_builder.h"
#include "scene_loader.h"

namespace illum {

namespace {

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

}  // namespace

Demo::Demo(const DemoCommand& command, Scene scene, std::vector<Light> filedLights)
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
    state_.depth = command.settings.depth;
    state_.specular = command.settings.specular;
    state_.view = command.settings.view;
    state_.tone = command.tone.resolved(scene_.source == SceneSource::Model);
    state_.split = command.split;
    state_.shadows = command.sceneOptions.shadows;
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
    state_.environment = scene_.environment ? scene_.environment->name : "";

    connectInput();
    // The first frame makes its own pipelines, and the background compiler
    // the other methods' after it (drawFrame).
}

int Demo::run() {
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
            if (a.kind == DemoAction::Kind::Memory && compiler_) compiler_->waitUntilIdle();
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
    if (compiler_) compiler_->finish();
    vkDeviceWaitIdle(context_.device);
    if (command_.frames)
        std::fprintf(stderr,
                     "illum: %u frames; the last shaded each view at %ux%u (scale %.3g); of the last %zu, the "
                     "median frame took %.1f ms (mean %.1f), its passes %.1f ms of GPU time; %u frames showed the "
                     "last choice while the one asked for compiled, the longest %.1f ms%s\n",
                     frame, state_.shadedWidth, state_.shadedHeight, state_.scale, state_.frameMs.size(),
                     median(state_.frameMs),
                     std::accumulate(state_.frameMs.begin(), state_.frameMs.end(), 0.0) /
                         double(std::max<size_t>(1, state_.frameMs.size())),
                     median(state_.gpuMs), state_.compilingFrames, state_.longestCompilingFrameMs,
                     swapchain_.copiedToWindow() ? "; shown through X shared memory" : "");
    return 0;
}

std::unique_ptr<X11ShmPresenter> Demo::openShmPresenter() {
    if (!command_.sharedMemory) return nullptr;
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(context_.physicalDevice, &properties);
    if (properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return nullptr;
    return X11ShmPresenter::open(window_.x11Display(), window_.x11Window());
}

VulkanContext Demo::makeContext() {
    ContextOptions options{command_.validation, command_.device, command_.rays};
    options.pipelineCache = command_.pipelineCache;
    options.instanceExtensions = Window::requiredInstanceExtensions();
    options.createSurface = [this](VkInstance instance) { return window_.createSurface(instance); };
    return VulkanContext(options);
}

void Demo::update() {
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
    if (shaded.width != fittedFor_.width || shaded.height != fittedFor_.height) {
        fittedCamera_ = fittedToView(scene_.camera, scene_, shaded.width, shaded.height);
        fittedFor_ = shaded;
    }
    camera_.restart(widenedForPanels(fittedCamera_, panels()));
    renderer_.setCamera(camera_.camera());
    renderer_.setAmbient(state_.ambient);
    placeExplainedLight();
}

void Demo::adjustScale() {
    if (state_.targetMs <= 0.0f || ++framesSinceAdjusting_ < 30) return;
    framesSinceAdjusting_ = 0;
    double recent = median(state_.frameMs, 30);
    if (!(recent > 0.0)) return;
    double wanted = state_.scale * std::clamp(std::sqrt(state_.targetMs / recent), 0.75, 1.25);
    state_.scale = float(std::clamp(std::round(wanted * 32.0) / 32.0, 0.1, double(state_.maxScale)));
}

double Demo::median(const std::deque<float>& values, size_t count) {
    if (values.empty()) return 0.0;
    std::vector<float> sorted(values.end() - ptrdiff_t(std::min(count, values.size())), values.end());
    std::nth_element(sorted.begin(), sorted.begin() + ptrdiff_t(sorted.size() / 2), sorted.end());
    return sorted[sorted.size() / 2];
}

void Demo::recordStatistics(uint32_t panels, std::chrono::steady_clock::time_point started) {
    state_.lastPasses.clear();
    double gpu = 0.0;
    for (uint32_t p = 0; p < panels; ++p) {
        state_.lastPasses.push_back(renderer_.passTimes(p));
        gpu += state_.lastPasses.back().total;
    }
    state_.lastFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    if (!state_.compiling.empty()) {
        ++state_.compilingFrames;
        state_.longestCompilingFrameMs = std::max(state_.longestCompilingFrameMs, state_.lastFrameMs);
    }
    state_.frameMs.push_back(float(state_.lastFrameMs));
    state_.gpuMs.push_back(float(gpu));
    while (state_.frameMs.size() > DemoState::kHistory) state_.frameMs.pop_front();
    while (state_.gpuMs.size() > DemoState::kHistory) state_.gpuMs.pop_front();
}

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
