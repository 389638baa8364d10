// What the demo's controls change, shared by the key handling (demo.cpp) and
// the panel (demo_ui.cpp).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "renderer.h"
#include "scene.h"

namespace illum {

// The split view's panels, left to right.
inline constexpr Shading kSplitMethods[] = {Shading::Flat, Shading::Gouraud, Shading::Phong, Shading::Whitted};

struct DemoState {
    Shading shading = Shading::Phong;
    uint32_t depth = kDefaultDepth;  // Whitted's (--depth, or the panel)
    Specular specular = Specular::Blinn;
    View view = View::Shaded;
    Tone tone;  // --tonemap and --exposure, or the panel
    Culling culling = Culling::None;  // C, or the panel: tiled culling (changes no pixel; docs/benchmarks.md)
    bool split = false;  // the four methods side by side (kSplitMethods)
    ShadowChoice shadows = ShadowChoice::Scene;  // H, or the panel: which lights cast shadows
    bool showUi = true;
    float scale = 1.0f;     // each panel shaded at this fraction of its size on screen, then upscaled
    float maxScale = 1.0f;  // --scale: the adjustment's ceiling
    float targetMs = 0.0f;  // > 0 (--target-ms): the scale is adjusted to hold this frame time
    uint32_t shadedWidth = 0, shadedHeight = 0;  // what the last frame shaded, per panel

    bool paused = false;
    double speed = 0.5;  // radians a second
    double time = 0.0;   // animation time, stepped 1/60 s a frame

    std::vector<Light> lights;  // the scene's own lights, as edited
    uint32_t proceduralCount = 0;
    uint64_t seed = 1;
    std::vector<Material> materials;
    int selectedMaterial = 0;    // the first object's, until one is clicked
    bool materialPicked = false;  // a click chose it: the panel opens its section
    glm::vec3 ambient{0.1f};
    // The scene's environment's name ("room", a .hdr's path), or "" where it
    // has none: its E(N) then stands for the ambient, which the panel does not edit.
    std::string environment;

    // Ctrl+click: the model's sum at one pixel, as 'illum explain' prints it.
    struct Explained {
        std::string text;
        bool fresh = true;  // the panel opens its section
        glm::vec2 pixel{0.0f};  // the clicked pixel, in framebuffer pixels
        uint32_t panel = 0;     // which split panel it is in
        int light = -1;         // the light that adds most there (index into the shown lights), or -1
        std::optional<glm::vec2> lightOnScreen;  // where that light is in the view now, if it has a position there
    };
    std::optional<Explained> explained;

    // "compiling gouraud, phong specular, shaded..." while the choice's
    // pipelines are made on the background thread, the last one staying up
    // meanwhile; "" otherwise.
    std::string compiling;

    bool lightsChanged = true;  // lights or procedural count edited: upload again
    bool materialsChanged = false;
    bool screenshotRequested = false;

    // Statistics of the last frames, newest at the back.
    static constexpr size_t kHistory = 120;
    std::deque<float> frameMs, gpuMs;
    std::vector<PassTimes> lastPasses;  // one per panel
    double lastFrameMs = 0.0;
    // The frames drawn with the last choice while the one asked for compiled, and the longest of them.
    uint32_t compilingFrames = 0;
    double longestCompilingFrameMs = 0.0;
};

}  // namespace illum
