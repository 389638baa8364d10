// The headless renderer: a G-buffer (visibility buffer) raster pass, then
// compute: for flat and Gouraud a pass that evaluates the lights per face or
// per vertex, and the shading pass per pixel. docs/design.md draws it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "gpu_resources.h"
#include "scene.h"
#include "vulkan_context.h"

namespace illum {

enum class Shading { Flat = 0, Gouraud = 1, Phong = 2 };
enum class Specular { Blinn = 0, Phong = 1 };

const char* shadingName(Shading shading);
const char* specularName(Specular specular);

struct RenderSettings {
    uint32_t width = 1280;
    uint32_t height = 720;
    Shading shading = Shading::Phong;
    Specular specular = Specular::Blinn;
};

// GPU time of each pass from timestamp queries, in milliseconds (0 where a
// pass did not run, or the device has no timestamps).
struct PassTimes {
    double gbuffer = 0.0;
    double lightPoints = 0.0;  // per face (flat) or per vertex (Gouraud)
    double shade = 0.0;
    double total = 0.0;
};

struct RenderResult {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba;             // linear, unclamped; row 0 at the top
    std::vector<uint32_t> triangleIds;   // the visibility buffer: 0 background, else triangle + 1
    PassTimes times;
};

class Renderer {
public:
    // Checks the scene against the device's limits and uploads it; the
    // renderer keeps no reference to `scene`.
    Renderer(const VulkanContext& context, const Scene& scene);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    RenderResult render(const RenderSettings& settings);

private:
    struct Pipelines {
        VkPipeline lightPoints = VK_NULL_HANDLE;
        VkPipeline shade = VK_NULL_HANDLE;
    };
    struct Target {
        uint32_t width = 0, height = 0;
        Image visibility, depth, colour;
        Buffer colourReadback, idReadback;
    };

    void createLayouts();
    void createGbufferPipeline();
    const Pipelines& computePipelines(Shading shading, Specular specular);
    void prepareTarget(uint32_t width, uint32_t height);
    void writeDescriptors();
    void record(VkCommandBuffer cmd, const RenderSettings& settings, const Pipelines& pipelines,
                const glm::mat4& viewProjection);
    void destroy();

    const VulkanContext& context_;
    Camera camera_;
    glm::vec3 ambient_, background_;
    uint32_t lightCount_ = 0, vertexCount_ = 0, indexCount_ = 0;
    bool hasTextures_ = false;

    Buffer vertices_, indices_, materials_, lights_, pointLighting_, texels_, textureInfos_, frame_;
    Target target_;

    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    VkDescriptorSet descriptorSet_ = VK_NULL_HANDLE;
    VkPipelineLayout computeLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout gbufferLayout_ = VK_NULL_HANDLE;
    VkPipeline gbufferPipeline_ = VK_NULL_HANDLE;
    std::map<std::pair<Shading, Specular>, Pipelines> computePipelines_;
    VkQueryPool queries_ = VK_NULL_HANDLE;
};

}  // namespace illum
