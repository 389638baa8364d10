// Keys and clicks: the key bindings, picking a material, and Ctrl+click's
// explanation of a pixel by the CPU reference.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <iterator>

#include "camera.h"
#include "demo_loop.h"
#include "explain.h"

namespace illum {

void Demo::connectInput() {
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
}

int Demo::keyCode(const std::string& name) {
    // GLFW's key for each of kDemoKeys' names, in its order: the names are
    // written once, where the command line checks --at's keys too.
    constexpr int codes[] = {GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_3, GLFW_KEY_4, GLFW_KEY_B, GLFW_KEY_KP_ADD, GLFW_KEY_KP_SUBTRACT,
                             GLFW_KEY_SPACE, GLFW_KEY_R, GLFW_KEY_P, GLFW_KEY_F12, GLFW_KEY_S, GLFW_KEY_H,
                             GLFW_KEY_V, GLFW_KEY_U, GLFW_KEY_C, GLFW_KEY_ESCAPE};
    static_assert(std::size(codes) + 1 == std::size(kDemoKeys), "a code for each name (kDemoKeys ends in nullptr)");
    for (size_t i = 0; kDemoKeys[i]; ++i)
        if (name == kDemoKeys[i]) return codes[i];
    return GLFW_KEY_UNKNOWN;
}

void Demo::press(int key) {
    switch (key) {
        case GLFW_KEY_1: state_.shading = Shading::Flat; break;
        case GLFW_KEY_2: state_.shading = Shading::Gouraud; break;
        case GLFW_KEY_3: state_.shading = Shading::Phong; break;
        case GLFW_KEY_4: state_.shading = Shading::Whitted; break;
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

void Demo::pick(uint32_t x, uint32_t y) {
    ShadedPixel at = shadedPixel(x, y);
    uint32_t id = renderer_.triangleAt(at.x, at.y);
    if (id == 0) return;
    state_.selectedMaterial = int(scene_.vertices[scene_.indices[3 * size_t(id - 1)]].material);
    state_.materialPicked = true;
}

void Demo::explain(uint32_t x, uint32_t y) {
    const ShadedPixel at = shadedPixel(x, y);
    const uint32_t panel = at.panel, px = at.x, py = at.y;
    const VkExtent2D shaded = shadedSize();
    RenderSettings settings{shaded.width, shaded.height, state_.split ? kSplitMethods[panel] : state_.shading,
                            state_.specular};
    settings.depth = state_.depth;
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
    pixel.tone = state_.tone;
    pixel.model = reference::explainPixel(shown, *textureChains_, settings, renderer_.materialInputs(), px, py,
                                          renderer_.triangleAt(px, py), true);
    DemoState::Explained explained;
    explained.text = explanationText(shown, pixel);
    explained.pixel = glm::vec2(x, y);
    explained.panel = panel;
    explained.light = strongestLight(shown, pixel.model);
    state_.explained = std::move(explained);
}

void Demo::placeExplainedLight() {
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

}  // namespace illum
