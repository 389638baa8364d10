// What `illum demo` is asked for: the command line's side of the demo
// (cli.cpp parses it, demo/ runs it), so that the commands do not depend on
// the window.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "named_values.h"
#include "render_settings.h"
#include "scene_loader.h"

namespace illum {

// A scripted action, for tests and recorded demos: at frame F (0-based),
// press a key, resize the window, save a screenshot, print the process's
// resident memory on stdout ("illum: frame F (LABEL): resident memory N KiB",
// once the background compiler is idle), or Ctrl+click a pixel (the panel
// explains it, and stdout gets the text).
struct DemoAction {
    enum class Kind { Key, Resize, Screenshot, Memory, Explain } kind = Kind::Key;
    uint32_t frame = 0;
    std::string key;  // Kind::Key: a key name, see kDemoKeys
    uint32_t width = 0, height = 0;  // Kind::Resize; Kind::Explain: the pixel's x and y
    std::string file;   // Kind::Screenshot
    std::string label;  // Kind::Memory
};

// --shared-memory: X11ShmPresenter where it applies (auto), or always the swapchain (off).
inline constexpr NameTable<bool, 2> kSharedMemoryNames{{{true, "auto"}, {false, "off"}}};

struct DemoCommand {
    std::string scene = "builtin:default";
    SceneOptions sceneOptions;  // --camera, --scene
    RenderSettings settings{1280, 720};
    bool split = false;
    ToneChoice tone;  // --tonemap, --exposure
    std::optional<uint32_t> proceduralLights;
    uint64_t seed = 1;
    std::string device;
    RayPath rays = RayPath::Auto;  // --rays
    bool validation = false;
    bool pipelineCache = true;  // --no-pipeline-cache: false
    VkPresentModeKHR present = VK_PRESENT_MODE_FIFO_KHR;
    bool sharedMemory = true;  // kSharedMemoryNames
    uint32_t frames = 0;     // 0: until the window is closed
    std::string screenshot;  // the last frame, as shown
    bool ui = true;
    bool paused = false;
    // Shade each panel at this fraction of its size on screen (each side),
    // upscaled when presenting; with targetMs, the largest scale the
    // adjustment may choose.
    double scale = 1.0;
    std::optional<double> targetMs;  // --target-ms: adjust the scale to hold this frame time
    std::vector<DemoAction> actions;
};

// The key names DemoAction and the help know, ending in nullptr; the demo
// binds each to a key in this order (Demo::keyCode, demo_input.cpp).
inline constexpr const char* kDemoKeys[] = {"1", "2", "3", "4", "b", "plus", "minus", "space", "r", "p", "f12", "s", "h",
                                            "v", "u", "c", "escape", nullptr};

// The present modes the demo can ask for, by name.
inline constexpr NameTable<VkPresentModeKHR, 3> kPresentModeNames{{{VK_PRESENT_MODE_FIFO_KHR, "fifo"},
                                                                    {VK_PRESENT_MODE_MAILBOX_KHR, "mailbox"},
                                                                    {VK_PRESENT_MODE_IMMEDIATE_KHR, "immediate"}}};
inline const char* presentModeName(VkPresentModeKHR mode) {
    return mode == VK_PRESENT_MODE_FIFO_RELAXED_KHR ? "fifo-relaxed" : nameOf(kPresentModeNames, mode, "other");
}

}  // namespace illum
