// The headless renderer: a G-buffer raster pass (a visibility buffer, or
// also the interpolated attributes: RenderSettings::gbuffer), then
// compute: for flat and Gouraud a pass that evaluates the lights per face or
// per vertex; for Phong with tiled culling a pass that lists each screen
// tile's lights; and the shading pass per pixel. docs/design.md draws it.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <cstdint>
#include <vector>

#include "acceleration_structure.h"
#include "bvh_buffers.h"
#include "environment_buffers.h"
#include "gpu_resources.h"
#include "gpu_types.h"
#include "light_buffers.h"
#include "render_pipelines.h"
#include "render_settings.h"
#include "scene.h"
#include "scene_buffers.h"
#include "vk_handle.h"
#include "vulkan_context.h"

namespace illum {

struct RenderResult {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba;             // linear, unclamped; row 0 at the top
    std::vector<uint32_t> triangleIds;   // with Readback::ColourAndTriangleIds: 0 background, else triangle + 1
    PassTimes times;
};

class Renderer {
public:
    // The shaded image's format: linear light, unclamped.
    static constexpr VkFormat kColourFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
    static constexpr VkFormat kDisplayFormat = VK_FORMAT_R8G8B8A8_UNORM;  // Output::SrgbRgba, SrgbBgra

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

    // One frame, rendered and read back (waits for the GPU): the colours,
    // and the visibility buffer's triangle ids when asked for.
    enum class Readback { Colour, ColourAndTriangleIds };
    RenderResult render(const RenderSettings& settings, Readback readback = Readback::Colour);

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
    static constexpr uint32_t kMaxPanels = 4;
    // Makes the pipelines that frames of these settings run and that are not
    // made yet, at once, on worker threads, so that none of those frames
    // waits for a shader compile. The light loops' are the lights' of now: a
    // light edited into a type no other light has, or past a loop's count,
    // makes its frame compile once.
    void preparePipelines(const std::vector<RenderSettings>& frames) { preparePipelines(pipelinesFor(frames)); }
    // The same in two steps, for a caller that makes them on a thread of its
    // own while it renders: what the frames need (read on the renderer's
    // thread: it depends on the lights), then making it (on any thread;
    // `cancel`, once true, starts no more), and whether it is all made.
    struct PipelineSet {
        std::vector<RenderPipelines::ComputeKey> keys;
        std::vector<RenderPipelines::RasterKey> rasters;
    };
    PipelineSet pipelinesFor(const std::vector<RenderSettings>& frames) const;
    void preparePipelines(const PipelineSet& set, const std::atomic<bool>* cancel = nullptr,
                          const RenderPipelines::Progress& madeOne = nullptr, size_t workers = SIZE_MAX) {
        pipelines_.prepare(set.keys, set.rasters, cancel, madeOne, workers);
    }
    bool pipelinesReady(const PipelineSet& set) const { return pipelines_.ready(set.keys, set.rasters); }
    // The frames of every polygon method, term and view (culled ones too
    // with `culling`) in `gbuffer` and `output`: the demo's choices. Not
    // Whitted's: its pipelines take the longest, and are made when asked for.
    static std::vector<RenderSettings> everyPolygonMethod(bool culling, GBuffer gbuffer, Output output);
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
    // The layout a frame of `settings` rasterises in this scene (layoutOf).
    GBuffer gbufferLayout(const RenderSettings& settings) const {
        return layoutOf(settings, pipelines_.materialInputs());
    }
    // Whether any material of the scene varies per pixel (needsMaterialInputs).
    bool materialInputs() const { return pipelines_.materialInputs(); }
    // Sizes the targets, brings every buffer a frame with `settings` reads
    // up to date (waiting for the device at most once) and writes the frame
    // constants.
    void prepareFrame(const RenderSettings& settings);
    // One call per pass (renderer_passes.cpp).
    void recordFrame(VkCommandBuffer cmd, const RenderSettings& settings, uint32_t panel);
    VkImage colourImage() const { return target_.colour.handle(); }
    // What a frame with a display output (RenderSettings::output) wrote, in kDisplayFormat, likewise left.
    VkImage displayImage() const { return target_.display.handle(); }
    PassTimes passTimes(uint32_t panel) const;
    // What the frame's Whitted panel traced (its last, if several), once the
    // submission has finished: zero where no panel was Whitted's.
    struct RayCounts {
        uint64_t secondary = 0;  // reflected and refracted rays
        uint64_t shadow = 0;     // shadow rays, at every hit
    };
    RayCounts rayCounts() const;

private:
    struct Target {
        uint32_t width = 0, height = 0;
        Image visibility, depth, colour;
        // The attributes layout's (ILLUM_BINDING_POSITIONS, _NORMALS): the
        // target's size once a frame has used that layout, else 1x1 and unused.
        Image positions, normals;
        bool attributes = false;
        Image display;           // ILLUM_BINDING_DISPLAY: the target's size once a frame wrote it, else 1x1
        bool displayed = false;
        // The raster pass's colour targets, in attachment order: the id, then the attributes.
        std::array<const Image*, 3> gbufferImages() const { return {&visibility, &positions, &normals}; }
        Buffer colourReadback;
        Buffer idReadback;  // made by the first render() that reads the ids
    };
    enum Timestamp : uint32_t { kStart, kAfterLightPoints, kAfterGbuffer, kAfterCull, kAfterShade, kTimestampCount };

    void prepareTarget(uint32_t width, uint32_t height, bool attributes, bool display);
    // 1, or one per ILLUM_UNIFORM_LIGHTS lights where Phong's plain loop reads them in blocks.
    uint32_t shadePasses(const RenderSettings& settings) const;
    // Where the frame's plain loops read the lights: the pipelines' constant.
    LightSource lightSource(const RenderSettings& settings) const;
    // What a frame of `settings` runs, in its compute passes and its raster pass.
    RenderPipelines::ComputeKey computeKey(const RenderSettings& settings) const;
    RenderPipelines::RasterKey rasterKey(const RenderSettings& settings) const;
    void writeDescriptors();
    // Builds the scene's rays (the acceleration structure or the BVH) the
    // first time a frame needs them; the geometry never changes after. The
    // device must be idle.
    void buildRays();
    bool raysBuilt() const { return context_.rayQueries ? shadowScene_ != nullptr || indexCount_ == 0 : positions_.empty(); }
    // Throws Error where the device's shader loops cannot hold the rays a
    // Whitted frame of `depth` may trace (DriverQuirks).
    void checkRayBudget(uint32_t depth) const;

    // The passes of recordFrame, in order.
    void timestamp(VkCommandBuffer cmd, VkPipelineStageFlags2 stage, uint32_t panel, Timestamp which) const;
    // `strokes`: the points' and the lines' pipelines (null where there are none).
    void recordGbufferPass(VkCommandBuffer cmd, const RenderSettings& settings, VkPipeline pipeline,
                           const std::array<VkPipeline, 2>& strokes, uint32_t targets) const;
    void recordLightPointsPass(VkCommandBuffer cmd, const RenderSettings& settings, VkPipeline pipeline) const;
    void recordCullPass(VkCommandBuffer cmd, VkPipeline pipeline) const;
    void recordShadePasses(VkCommandBuffer cmd, const RenderSettings& settings, const RenderPipelines::Compute& pipelines) const;
    void bindLightBlock(VkCommandBuffer cmd, uint32_t pass) const;

    const VulkanContext& context_;
    Camera camera_;
    glm::vec3 ambient_, background_;
    Bounds bounds_;
    glm::mat4 viewProjection_{1.0f};
    uint32_t vertexCount_ = 0, indexCount_ = 0;
    uint32_t pointCount_ = 0, lineCount_ = 0;  // Scene::points, Scene::lines: after the triangles in scene_.indices
    bool backFaceSums_ = false;  // some material is double-sided: Gouraud sums the flipped normals too
    bool opaqueOccluders_ = true;  // no material's alpha lets a shadow ray through
    bool shadows_ = false;         // some light casts shadows
    uint32_t shadowingLights_ = 0;  // how many
    // The most rays a hit on one of the scene's materials casts (0, 1 or 2:
    // secondaryRays), which bounds a Whitted frame's ray tree.
    uint32_t raysPerHit_ = 0;
    bool environmentBackground_;  // Scene::environmentBackground and backgroundBlur
    float backgroundBlur_;

    RenderPipelines pipelines_;
    LightBuffers lights_;
    SceneBuffers scene_;  // vertices, indices, materials, textures
    Buffer pointLighting_, frame_;
    // Made when a light first casts shadows or a frame is first Whitted's (ray queries).
    std::unique_ptr<SceneAccelerationStructure> shadowScene_;
    BvhBuffers bvh_;  // likewise for the compute path; until then one node that no ray enters
    EnvironmentBuffers environment_;
    // The compute path's input for the BVH, kept until it is built.
    std::vector<glm::vec3> positions_;
    std::vector<uint32_t> indices_;
    Buffer tileLights_, tileCounts_;
    Buffer overflowingTiles_;  // the cull pass's overflowing tiles, and the indirect dispatch over them
    Buffer partialSums_;  // per pixel: diffuse, specular sums so far (several shading passes)
    Buffer probeReadback_;  // triangleAt()'s one pixel
    Buffer rayCounts_;      // ILLUM_BINDING_RAY_COUNTS, read by rayCounts()
    bool raysCounted_ = false;  // the last frame had a Whitted panel
    uint32_t tilesX_ = 0, tilesY_ = 0;
    Target target_;
    bool descriptorsStale_ = true;  // a bound buffer or image was made anew since the set was written

    OwnedQueryPool queries_;
    struct PassesRun {
        bool lightPoints = false, cull = false;
    };
    std::array<PassesRun, kMaxPanels> passesRun_{};  // per panel, for passTimes()
};

}  // namespace illum
