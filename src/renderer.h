// The headless renderer: a G-buffer (visibility buffer) raster pass, then
// compute: for flat and Gouraud a pass that evaluates the lights per face or
// per vertex; for Phong with tiled culling a pass that lists each screen
// tile's lights; and the shading pass per pixel. docs/design.md draws it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "gpu_resources.h"
#include "gpu_types.h"
#include "scene.h"
#include "vulkan_context.h"

namespace illum {

enum class Shading { Flat = 0, Gouraud = 1, Phong = 2 };
enum class Specular { Blinn = 0, Phong = 1 };
// What the shading pass writes: the model's sum, or one of its parts (debug views).
enum class View { Shaded = 0, Normals = 1, Positions = 2, Ambient = 3, Diffuse = 4, Specular = 5 };

const char* shadingName(Shading shading);
const char* specularName(Specular specular);
// Which lights each evaluation of the model visits: all of them, or only those
// that can reach it. Tiled, Phong's per-pixel loop takes its screen tile's
// list (a cull pass makes the lists); flat and Gouraud take each face's or
// vertex's lights from its cell of the world-space light grid, with no cull
// pass. Culling needs lights with a range to gain anything.
enum class Culling { None = 0, Tiled = 1 };

const char* viewName(View view);
const char* cullingName(Culling culling);

struct RenderSettings {
    uint32_t width = 1280;
    uint32_t height = 720;
    Shading shading = Shading::Phong;
    Specular specular = Specular::Blinn;
    View view = View::Shaded;
    Culling culling = Culling::None;
};

// GPU time of each pass from timestamp queries, in milliseconds (0 where a
// pass did not run, or the device has no timestamps).
struct PassTimes {
    double gbuffer = 0.0;
    double lightPoints = 0.0;  // per face (flat) or per vertex (Gouraud)
    double cull = 0.0;         // tiled culling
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

    // Throws Error when a width x height target is over the device's or
    // illum's limits; render() checks too, callers check first so that a
    // bad size fails before the scene is uploaded.
    static void checkImageSize(const VulkanContext& context, uint32_t width, uint32_t height);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // One frame, rendered and read back (waits for the GPU).
    RenderResult render(const RenderSettings& settings);

    // What may change between frames (the demo's controls and animation).
    void setCamera(const Camera& camera) { camera_ = camera; }
    void setAmbient(const glm::vec3& ambient) { ambient_ = ambient; }
    void setLights(const std::vector<Light>& lights);
    void setMaterials(const std::vector<Material>& materials);  // as many as the scene had

    // The frame as a caller records it into its own command buffer:
    // prepareFrame() once per frame (sizes the targets, writes the frame
    // constants), then recordFrame() for each panel, each followed by the
    // caller's use of colourImage() (left in TRANSFER_SRC_OPTIMAL). Panels
    // share the targets, so they must all have the same size; their
    // pipelines (method, term, view) may differ. passTimes() once the
    // submission has finished.
    static constexpr uint32_t kMaxPanels = 3;
    // Makes the pipelines of every method, term and view now (culled ones
    // too with `culling`), so that no later frame waits for a shader compile.
    void createAllPipelines(bool culling);
    // The triangle id (0: background, else triangle + 1) the last frame left
    // at pixel (x, y) of its panel size. Waits for the GPU.
    uint32_t triangleAt(uint32_t x, uint32_t y);

    // After a frame with tiled culling: the lights listed per covered pixel's
    // tile (mean over covered pixels, and the most in one tile). An
    // overflowing tile counts as all lights.
    struct TileStats {
        double meanLightsPerPixel = 0.0;
        uint32_t maxLightsPerTile = 0;
        uint32_t overflowingTiles = 0;
    };
    TileStats tileStats() const;
    void prepareFrame(const RenderSettings& settings);
    void recordFrame(VkCommandBuffer cmd, const RenderSettings& settings, uint32_t panel);
    VkImage colourImage() const { return target_.colour.handle(); }
    PassTimes passTimes(uint32_t panel) const;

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
    const Pipelines& computePipelines(Shading shading, Specular specular, View view, Culling culling);
    void uploadLightGrid(const std::vector<Light>& lights);
    void uploadUniformLights(const std::vector<gpu::Light>& lights);
    // Point, then spot, then directional lights, each in the given order; `points` and `spots` get their counts.
    static std::vector<Light> sortLightsByType(const std::vector<Light>& lights, uint32_t& points, uint32_t& spots);
    void prepareTarget(uint32_t width, uint32_t height);
    // 1, or one per ILLUM_UNIFORM_LIGHTS lights where Phong's plain loop reads them in blocks.
    uint32_t shadePasses(const RenderSettings& settings) const;
    void writeDescriptors();
    void destroy();

    const VulkanContext& context_;
    Camera camera_;
    glm::vec3 ambient_, background_;
    Bounds bounds_;
    glm::mat4 viewProjection_{1.0f};
    uint32_t lightCount_ = 0, vertexCount_ = 0, indexCount_ = 0;
    bool hasTextures_ = false;

    Buffer vertices_, indices_, materials_, lights_, pointLighting_, texels_, textureInfos_, frame_;
    Buffer gridCells_, gridLights_, globalLights_, tileLights_, tileCounts_;
    Buffer uniformLights_;
    bool uniformLightsStale_ = false;  // more than one block: uploaded by the first frame that shades in passes
    Buffer partialSums_;               // per pixel: diffuse, specular sums so far (several shading passes)
    glm::vec3 gridOrigin_{0.0f}, gridCell_{1.0f};
    glm::uvec3 gridDims_{1u};
    uint32_t globalLightCount_ = 0;
    uint32_t pointLightCount_ = 0, spotLightCount_ = 0;  // the first lights of the GPU's list, by type
    std::vector<Light> lightsForGrid_;  // for the light grid, built only for frames that cull
    bool gridStale_ = true;
    uint32_t tilesX_ = 0, tilesY_ = 0;
    Target target_;

    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    VkDescriptorSet descriptorSet_ = VK_NULL_HANDLE;
    VkPipelineLayout computeLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout gbufferLayout_ = VK_NULL_HANDLE;
    VkPipeline gbufferPipeline_ = VK_NULL_HANDLE;
    std::map<std::tuple<Shading, Specular, View, Culling>, Pipelines> computePipelines_;
    VkPipeline cullPipeline_ = VK_NULL_HANDLE;
    VkQueryPool queries_ = VK_NULL_HANDLE;
    struct PassesRun {
        bool lightPoints = false, cull = false;
    };
    std::array<PassesRun, kMaxPanels> passesRun_{};  // per panel, for passTimes()
};

}  // namespace illum
