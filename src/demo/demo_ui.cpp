#include "demo_ui.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "errors.h"
#include "imgui_vulkan_compat.h"
#include "scene_checks.h"
#include "swapchain.h"
#include "vk_check.h"
#include "vulkan_context.h"
#include "window.h"

namespace illum {
namespace {

void checkImguiResult(VkResult result) {
    if (result < 0) throwVulkanError(result, "an ImGui Vulkan backend call", __FILE__, __LINE__);
}

// A combo box over a name table, in the table's order (which is the enum's).
template <typename Enum, size_t N>
bool comboOf(const char* label, Enum& value, const NameTable<Enum, N>& table) {
    std::array<const char*, N> names;
    for (size_t i = 0; i < N; ++i) names[i] = table[i].name;
    int index = int(value);
    bool changed = ImGui::Combo(label, &index, names.data(), int(N));
    value = table[size_t(index)].value;
    return changed;
}

void plot(const char* label, const std::deque<float>& values) {
    std::vector<float> v(values.begin(), values.end());
    float top = v.empty() ? 1.0f : *std::max_element(v.begin(), v.end());
    char overlay[64];
    std::snprintf(overlay, sizeof(overlay), "%.2f ms", v.empty() ? 0.0f : v.back());
    ImGui::PlotLines(label, v.data(), int(v.size()), 0, overlay, 0.0f, top * 1.1f, ImVec2(0, 50));
}

// Frame time, the scale and each view's passes: first in the panel, so
// that opening a section never pushes them out of sight.
void statistics(DemoState& s) {
    if (!s.compiling.empty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.2f, 1.0f), "%s", s.compiling.c_str());
    ImGui::Text("frame %.2f ms (%.1f fps)", s.lastFrameMs, s.lastFrameMs > 0 ? 1000.0 / s.lastFrameMs : 0.0);
    ImGui::Text("shaded at %ux%u a view (scale %.2f)", s.shadedWidth, s.shadedHeight, s.scale);
    if (s.targetMs > 0.0f) {
        ImGui::Text("the scale holds %.1f ms a frame", s.targetMs);
        ImGui::SliderFloat("largest scale", &s.maxScale, 0.1f, 1.0f, "%.2f");
    } else {
        ImGui::SliderFloat("scale", &s.scale, 0.1f, 1.0f, "%.2f");
    }
    // GPU time per pass, a row per view, named by its method.
    if (!s.lastPasses.empty() && ImGui::BeginTable("passes", 4, ImGuiTableFlags_SizingFixedFit)) {
        for (const char* heading : {"GPU ms", "G-buffer", "lights", "shade"}) ImGui::TableSetupColumn(heading);
        ImGui::TableHeadersRow();
        for (size_t i = 0; i < s.lastPasses.size(); ++i) {
            const PassTimes& t = s.lastPasses[i];
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(shadingName(s.split && i < std::size(kSplitMethods) ? kSplitMethods[i] : s.shading));
            for (double ms : {t.gbuffer, t.lightPoints, t.shade}) {
                ImGui::TableNextColumn();
                ImGui::Text("%.2f", ms);
            }
        }
        ImGui::EndTable();
    }
    plot("frame", s.frameMs);
    plot("GPU", s.gpuMs);
}

}  // namespace

DemoUi::DemoUi(const VulkanContext& context, Window& window, const Swapchain& swapchain) : context_(context) {
    // A render pass that draws over what the blits left in the swapchain image.
    VkAttachmentDescription attachment{};
    attachment.format = swapchain.format();
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    VkSubpassDependency dependency{};
    dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
    dependency.dstSubpass = 0;
    dependency.srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependency.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo passInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    passInfo.attachmentCount = 1;
    passInfo.pAttachments = &attachment;
    passInfo.subpassCount = 1;
    passInfo.pSubpasses = &subpass;
    passInfo.dependencyCount = 1;
    passInfo.pDependencies = &dependency;
    VkRenderPass renderPass;
    VK_CHECK_CREATE(vkCreateRenderPass(context.device, &passInfo, nullptr, &renderPass));
    renderPass_ = OwnedRenderPass(context.device, renderPass);
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 4;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VkDescriptorPool pool;
    VK_CHECK_CREATE(vkCreateDescriptorPool(context.device, &poolInfo, nullptr, &pool));
    pool_ = OwnedDescriptorPool(context.device, pool);
    createFramebuffers(swapchain);
    imgui_.emplace();
    glfw_.emplace(window);
    vulkan_.emplace(context, swapchain, pool_, renderPass_);
    uploadImguiFonts(context);
    // The style's colours are sRGB values; an sRGB swapchain would encode
    // them a second time, so it gets them in linear light.
    VkFormat format = swapchain.format();
    if (format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_A8B8G8R8_SRGB_PACK32)
        for (ImVec4& colour : ImGui::GetStyle().Colors)
            for (float* c : {&colour.x, &colour.y, &colour.z})
                *c = *c <= 0.04045f ? *c / 12.92f : std::pow((*c + 0.055f) / 1.055f, 2.4f);
}

// The members go after this, and the last frame may still use them.
DemoUi::~DemoUi() { vkDeviceWaitIdle(context_.device); }

DemoUi::ImguiContext::ImguiContext() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsDark();
}

uint32_t DemoUi::panelPixels() const {
    return uint32_t(std::lround(kPanelWidth * ImGui::GetIO().DisplayFramebufferScale.x));
}
DemoUi::ImguiContext::~ImguiContext() { ImGui::DestroyContext(); }

DemoUi::ImguiGlfwBackend::ImguiGlfwBackend(Window& window) {
    if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true)) throw Error("ImGui's GLFW backend failed to start");
}
DemoUi::ImguiGlfwBackend::~ImguiGlfwBackend() { ImGui_ImplGlfw_Shutdown(); }

DemoUi::ImguiVulkanBackend::ImguiVulkanBackend(const VulkanContext& context, const Swapchain& swapchain,
                                               VkDescriptorPool pool, VkRenderPass renderPass) {
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance;
    info.PhysicalDevice = context.physicalDevice;
    info.Device = context.device;
    info.QueueFamily = context.queueFamily;
    info.Queue = context.queue;
    info.DescriptorPool = pool;
    info.MinImageCount = std::max(2u, swapchain.minImageCount());
    info.ImageCount = uint32_t(swapchain.images().size());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImguiResult;
    if (!ImGui_ImplVulkan_Init(&info, renderPass)) throw Error("ImGui's Vulkan backend failed to start");
}
DemoUi::ImguiVulkanBackend::~ImguiVulkanBackend() { ImGui_ImplVulkan_Shutdown(); }

void DemoUi::createFramebuffers(const Swapchain& swapchain) {
    framebuffers_.clear();
    for (size_t i = 0; i < swapchain.images().size(); ++i) {
        VkImageView view = swapchain.view(i);
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_;
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = swapchain.extent().width;
        info.height = swapchain.extent().height;
        info.layers = 1;
        VkFramebuffer framebuffer;
        VK_CHECK_CREATE(vkCreateFramebuffer(context_.device, &info, nullptr, &framebuffer));
        framebuffers_.emplace_back(context_.device, framebuffer);
    }
}

void DemoUi::swapchainRecreated(const Swapchain& swapchain) {
    createFramebuffers(swapchain);
    ImGui_ImplVulkan_SetMinImageCount(std::max(2u, swapchain.minImageCount()));
}

bool DemoUi::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool DemoUi::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

void DemoUi::build(DemoState& s, const char* deviceName, bool docked) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGuiWindowFlags flags = 0;
    if (docked) {
        ImGui::SetNextWindowPos(ImVec2(display.x - kPanelWidth, 0), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(kPanelWidth, display.y), ImGuiCond_Always);
        ImGui::SetNextWindowBgAlpha(1.0f);
        flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;
    } else {
        ImGui::SetNextWindowPos(ImVec2(std::max(display.x - kPanelWidth - 10, 0.0f), 10), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(kPanelWidth, std::min(display.y - 20.0f, 640.0f)), ImGuiCond_FirstUseEver);
    }
    ImGui::Begin("illum", nullptr, flags);
    ImGui::PushItemWidth(-170.0f);  // the rest of the line for the labels, which then fit
    ImGui::TextUnformatted(deviceName);
    statistics(s);

    if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) {
        // The keys 1 2 3 4 pick the methods in the table's order; B toggles the term.
        for (size_t i = 0; i < kShadingNames.size(); ++i) {
            std::string label = std::string(kShadingNames[i].name) + " (" + std::to_string(i + 1) + ")";
            if (i > 0) ImGui::SameLine();
            if (ImGui::RadioButton(label.c_str(), s.shading == kShadingNames[i].value)) s.shading = kShadingNames[i].value;
        }
        ImGui::TextUnformatted("specular term:");
        for (size_t i = 0; i < kSpecularNames.size(); ++i) {
            ImGui::SameLine();
            if (ImGui::RadioButton(kSpecularNames[i].name, s.specular == kSpecularNames[i].value))
                s.specular = kSpecularNames[i].value;
        }
        ImGui::SameLine();
        ImGui::TextUnformatted("(B)");
        comboOf("view (V)", s.view, kViewNames);
        comboOf("tone map", s.tone.map, kToneMapNames);
        float exposure = float(s.tone.exposure);
        if (ImGui::SliderFloat("exposure EV", &exposure, -5.0f, 5.0f, "%+.1f")) s.tone.exposure = exposure;
        int depth = int(s.depth);
        if (ImGui::SliderInt("Whitted's depth", &depth, 0, int(kMaxDepth))) s.depth = uint32_t(depth);
        ImGui::Checkbox("split: flat | Gouraud | Phong | Whitted (S)", &s.split);
        bool tiled = s.culling == Culling::Tiled;
        if (ImGui::Checkbox("tiled light culling (C)", &tiled)) s.culling = tiled ? Culling::Tiled : Culling::None;
        ImGui::TextUnformatted("shadows (H):");
        for (const auto& choice : kShadowChoiceNames) {
            ImGui::SameLine();
            if (ImGui::RadioButton(choice.name, s.shadows == choice.value) && s.shadows != choice.value) {
                s.shadows = choice.value;
                s.lightsChanged = true;
            }
        }
    }

    if (s.materialPicked) {
        ImGui::SetNextItemOpen(true);
        s.materialPicked = false;
    }
    if (ImGui::CollapsingHeader("Material (click an object)") && !s.materials.empty()) {
        ImGui::SliderInt("material", &s.selectedMaterial, 0, int(s.materials.size()) - 1);
        Material& m = s.materials[size_t(s.selectedMaterial)];
        bool changed = false;
        // A glTF material's k_a, k_d, k_s and n_s follow from these (docs/gltf.md).
        if (m.kind == MaterialKind::Coefficients) {
            changed |= ImGui::ColorEdit3("ka", &m.ka.x, ImGuiColorEditFlags_Float);
            changed |= ImGui::ColorEdit3("kd", &m.kd.x, ImGuiColorEditFlags_Float);
            changed |= ImGui::ColorEdit3("ks", &m.ks.x, ImGuiColorEditFlags_Float);
            changed |= ImGui::DragFloat("ns", &m.ns, 0.5f, 0.0f, 4096.0f);
        } else {
            changed |= ImGui::ColorEdit3(m.kind == MaterialKind::Unlit ? "colour (unlit)" : "base colour", &m.baseColor.x,
                                         ImGuiColorEditFlags_Float);
        }
        if (m.kind == MaterialKind::MetallicRoughness) {
            changed |= ImGui::SliderFloat("metallic", &m.metallic, 0.0f, 1.0f);
            changed |= ImGui::SliderFloat("roughness", &m.roughness, 0.0f, 1.0f);
        }
        if (m.kind != MaterialKind::Unlit)
            changed |= ImGui::ColorEdit3("emission", &m.emission.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
        // Which textures the material reads (they scale what the sliders set).
        const char* slotNames[] = {"base colour", "emission", "metallic-roughness", "occlusion", "normal"};
        auto slots = textureSlots(m);
        bool any = false;
        for (size_t i = 0; i < slots.size(); ++i)
            if (slots[i]->index >= 0) {
                ImGui::Text("%s texture: %d (TEXCOORD_%d)", slotNames[i], slots[i]->index, slots[i]->texCoord);
                any = true;
            }
        if (!any) ImGui::TextUnformatted("no textures");
        m.ns = std::max(m.ns, 0.0f);
        s.materialsChanged |= changed;
    }

    if (s.explained && s.explained->fresh) {
        ImGui::SetNextItemOpen(true);
        s.explained->fresh = false;
    }
    if (ImGui::CollapsingHeader("Pixel (Ctrl+click)")) {
        if (!s.explained) {
            ImGui::TextWrapped("Ctrl+click a pixel: the model's sum there, term by term, the lights by what they add.");
        } else {
            if (s.explained->light >= 0)
                ImGui::Text("light %d adds most (%s)", s.explained->light,
                            s.explained->lightOnScreen ? "ringed in the view" : "not in the view");
            ImGui::BeginChild("explanation", ImVec2(0, 260), true, ImGuiWindowFlags_HorizontalScrollbar);
            ImGui::TextUnformatted(s.explained->text.c_str());
            ImGui::EndChild();
            if (ImGui::Button("clear")) s.explained.reset();
        }
    }

    if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (s.environment.empty())
            ImGui::ColorEdit3("ambient", &s.ambient.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
        else
            ImGui::TextWrapped("environment %s: its E(N) is the ambient (--environment none for a colour)",
                               s.environment.c_str());
        int removed = -1;
        for (size_t i = 0; i < s.lights.size(); ++i) {
            Light& l = s.lights[i];
            ImGui::PushID(int(i));
            std::string title = "light " + std::to_string(i) + " (" + nameOf(kLightTypeNames, l.type) + ")";
            if (ImGui::TreeNode(title.c_str())) {
                const Light before = l;
                bool changed = comboOf("type", l.type, kLightTypeNames);
                // I_l shown as a colour and a strength: I_l = colour * strength.
                float strength = std::max({l.intensity.r, l.intensity.g, l.intensity.b});
                glm::vec3 colour = strength > 0.0f ? l.intensity / strength : glm::vec3(1.0f);
                bool edited = ImGui::ColorEdit3("colour", &colour.x, ImGuiColorEditFlags_Float);
                edited |= ImGui::DragFloat("intensity", &strength, 0.01f, 0.0f, 1e6f);
                if (edited) l.intensity = colour * std::max(strength, 0.0f);
                changed |= edited;
                if (l.type != LightType::Directional) changed |= ImGui::DragFloat3("position", &l.position.x, 0.05f);
                if (l.type != LightType::Point) changed |= ImGui::DragFloat3("direction", &l.direction.x, 0.02f);
                if (l.type != LightType::Directional) {
                    changed |= ImGui::DragFloat3("a0 a1 a2", &l.attenuation.x, 0.005f, 0.0f, 100.0f);
                    changed |= ImGui::DragFloat("range (0: none)", &l.range, 0.05f, 0.0f, 1e6f);
                }
                if (l.type == LightType::Spot) {
                    changed |= ImGui::SliderFloat("cutoff deg", &l.cutoffDeg, 0.1f, 90.0f);
                    changed |= ImGui::DragFloat("exponent", &l.exponent, 0.1f, 0.0f, 1000.0f);
                }
                if (ImGui::Button("remove")) removed = int(i);
                if (changed && glm::length(l.direction) > 0.0f) l.direction = glm::normalize(l.direction);
                // The model's one rule (lightProblem): an edit that breaks it is not taken.
                if (changed && lightProblem(l)) l = before;
                s.lightsChanged |= changed;
                ImGui::TreePop();
            }
            ImGui::PopID();
        }
        if (removed >= 0) {
            s.lights.erase(s.lights.begin() + removed);
            s.lightsChanged = true;
        }
        if (ImGui::Button("add point light")) {
            Light l;
            l.position = {0.0f, 3.0f, 2.0f};
            l.attenuation = {1.0f, 0.0f, 0.05f};
            s.lights.push_back(l);
            s.lightsChanged = true;
        }
        int count = int(s.proceduralCount);
        if (ImGui::InputInt("procedural lights (+/-)", &count, 1, 64)) {
            s.proceduralCount = uint32_t(std::clamp(count, 0, 1 << 20));
            s.lightsChanged = true;
        }
        ImGui::Checkbox("paused (space)", &s.paused);
        float speed = float(s.speed);
        if (ImGui::SliderFloat("speed rad/s", &speed, -3.0f, 3.0f)) s.speed = speed;
    }

    ImGui::PopItemWidth();
    ImGui::End();
    // The explained pixel and its strongest light, marked over the view.
    if (s.explained) {
        ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
        auto toScreen = [&](glm::vec2 p) { return ImVec2(p.x / scale.x, p.y / scale.y); };
        ImDrawList* marks = ImGui::GetForegroundDrawList();
        ImVec2 at = toScreen(s.explained->pixel + glm::vec2(0.5f));
        marks->AddLine(ImVec2(at.x - 8, at.y), ImVec2(at.x + 8, at.y), IM_COL32(255, 255, 0, 255), 1.5f);
        marks->AddLine(ImVec2(at.x, at.y - 8), ImVec2(at.x, at.y + 8), IM_COL32(255, 255, 0, 255), 1.5f);
        if (s.explained->lightOnScreen) {
            ImVec2 light = toScreen(*s.explained->lightOnScreen);
            marks->AddCircle(light, 12.0f, IM_COL32(255, 255, 0, 255), 0, 2.0f);
            std::string label = "light " + std::to_string(s.explained->light);
            marks->AddText(ImVec2(light.x + 14, light.y - 7), IM_COL32(255, 255, 0, 255), label.c_str());
        }
    }
    ImGui::Render();
}

void DemoUi::record(VkCommandBuffer cmd, uint32_t image, VkExtent2D extent) {
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = framebuffers_.at(image).get();
    begin.renderArea = {{0, 0}, extent};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
}

}  // namespace illum
