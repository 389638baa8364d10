// What the renderer's passes run with: the descriptor set (its layout made
// from one {binding, type} table), the two pipeline layouts, the G-buffer
// pipeline of each layout, and the compute pipelines, one per (method, term,
// view, culling, G-buffer, ...), each made on first use and kept.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "gpu_resources.h"
#include "gpu_types.h"
#include "render_settings.h"
#include "scene.h"
#include "vk_handle.h"

namespace illum {

class VulkanContext;

inline constexpr VkFormat kVisibilityFormat = VK_FORMAT_R32_UINT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
// The attributes layout's two more targets (ILLUM_BINDING_POSITIONS, _NORMALS).
inline constexpr VkFormat kAttributeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

// The colour targets the raster pass writes: the id; then, in the
// attributes layout, the position and the normal, or, with rasterColours
// (RenderPipelines::gbuffer), Gouraud's colour in the position's place.
uint32_t gbufferTargets(GBuffer layout, bool rasterColours);

// gbuffer.vert's push constants.
struct GbufferPushConstants {
    glm::mat4 viewProjection;
    // Where pointLighting's colours for the faces seen from behind start
    // (ILLUM_WRITE_COLOURS), in vec4s; 0 where no material is double-sided.
    uint32_t backColours = 0;
    // strokes.vert's: the id bit of the points or lines drawn (ILLUM_ID_POINT, ILLUM_ID_LINE).
    uint32_t strokeId = 0;
    uint32_t unused[2] = {};
};

// What each binding of the set holds, by its number (ILLUM_BINDING_*).
struct DescriptorContents {
    std::array<VkDescriptorBufferInfo, ILLUM_BINDING_COUNT> buffers{};
    std::array<VkDescriptorImageInfo, ILLUM_BINDING_COUNT> images{};
    std::array<VkBufferView, ILLUM_BINDING_COUNT> texelViews{};

    void buffer(uint32_t binding, const Buffer& b, VkDeviceSize range = VK_WHOLE_SIZE) {
        buffers[binding] = {b.handle(), 0, range};
    }
    void image(uint32_t binding, const Image& i) { images[binding] = {VK_NULL_HANDLE, i.view(), VK_IMAGE_LAYOUT_GENERAL}; }
    void texels(uint32_t binding, VkBufferView view) { texelViews[binding] = view; }
    VkAccelerationStructureKHR shadowScene = VK_NULL_HANDLE;  // ILLUM_BINDING_SHADOW_SCENE, once built
};

class RenderPipelines {
public:
    // `materialInputs`: whether any material varies per pixel (needsMaterialInputs, a specialization constant).
    // `faces`: how the G-buffer pass culls and tests its fragments (faceRules).
    // `opaqueOccluders`: no material's alpha can let a shadow ray through
    // (the shaders' builds without _alpha, whose rays test no alpha).
    // `environment`: the scene has one (ENVIRONMENT, environment.glsl).
    // `strokes`: the scene has points or lines (STROKES, surface.glsl).
    RenderPipelines(const VulkanContext& context, bool materialInputs, FaceRules faces, bool opaqueOccluders,
                    bool environment, bool strokes);

    struct Compute {
        VkPipeline lightPoints = VK_NULL_HANDLE;  // flat and Gouraud only
        VkPipeline cull = VK_NULL_HANDLE;         // Phong with tiled culling only
        VkPipeline shade = VK_NULL_HANDLE;
        VkPipeline shadeOverflowing = VK_NULL_HANDLE;  // likewise: the tiles whose lists overflowed
    };
    // What a frame's compute passes are specialised for, one pipeline set each.
    struct ComputeKey {
        Shading shading = Shading::Phong;
        Specular specular = Specular::Blinn;
        View view = View::Shaded;
        Culling culling = Culling::None;
        GBuffer gbuffer = GBuffer::Visibility;  // the layout itself (layoutOf), not auto
        bool shadows = false;                   // the lights that cast shadows are tested (needs ray queries)
        LightSource source = LightSource::Uniform;  // where the plain loops read the lights (chosen by the count)
        Output output = Output::Linear;             // where the shading pass writes
        uint32_t lightTypes = ILLUM_LIGHT_TYPES_ALL;  // ILLUM_LIGHT_TYPES_*: the lights' types (LightBuffers::types)

        auto tied() const { return std::tie(shading, specular, view, culling, gbuffer, shadows, source, output, lightTypes); }
        bool operator<(const ComputeKey& other) const { return tied() < other.tied(); }
    };
    // The compute shaders' constants, in the order of kConstantEntries. Every
    // field is 4 bytes, so the bytes compare as the values do.
    struct ComputeConstants {
        int32_t shading = ILLUM_SHADING_PHONG;
        int32_t specular = ILLUM_SPECULAR_BLINN;
        VkBool32 materialInputs = VK_FALSE;
        int32_t view = ILLUM_VIEW_SHADED;
        VkBool32 culling = VK_FALSE;
        VkBool32 shadows = VK_FALSE;
        int32_t source = ILLUM_LIGHTS_UNIFORM;
        int32_t gbuffer = ILLUM_GBUFFER_VISIBILITY;
        int32_t output = ILLUM_OUTPUT_LINEAR;
        int32_t lightTypes = ILLUM_LIGHT_TYPES_ALL;
        VkBool32 rasterColours = VK_FALSE;
        VkBool32 overflowingTiles = VK_FALSE;
        VkBool32 environment = VK_FALSE;
        VkBool32 strokes = VK_FALSE;
    };
    const Compute& compute(const ComputeKey& key);
    // A raster pass a frame runs: gbuffer()'s, and strokes()' where the scene has points or lines.
    struct RasterKey {
        GBuffer layout = GBuffer::Visibility;
        bool rasterColours = false;
        bool points = false, lines = false;
    };
    // Makes every pipeline these frames need that is not made yet, at once,
    // on worker threads, so that no later frame waits for a shader compile.
    // It may run on a thread of its own while frames are recorded (every
    // member here takes the same lock); `cancel`, once true, starts no more.
    // `madeOne(done, total)`, where given, is called after each pipeline, on
    // the worker thread that made it, one call at a time.
    using Progress = std::function<void(size_t done, size_t total)>;
    // `workers`: at most this many threads at once (all cores by default).
    void prepare(const std::vector<ComputeKey>& keys, const std::vector<RasterKey>& rasters,
                 const std::atomic<bool>* cancel = nullptr, const Progress& madeOne = nullptr,
                 size_t workers = SIZE_MAX);
    // Whether every pipeline of these keys is made: a frame of them waits for no compile.
    bool ready(const std::vector<ComputeKey>& keys, const std::vector<RasterKey>& rasters) const;

    // Writes every binding: the shaders use them all statically, which Vulkan
    // requires to be valid on every driver (docs/design.md, "Driver quirks").
    // The set must not be in use by the device.
    void writeDescriptorSet(const DescriptorContents& contents);

    // The raster pass that writes `layout` (made on first use); with
    // `rasterColours` (attributes only), Gouraud's interpolated colours in
    // the position's place and no normals (rasterInterpolatesColours).
    VkPipeline gbuffer(GBuffer layout, bool rasterColours = false);
    // The same pass's pipeline for the scene's points or lines (strokes.vert), for the same targets.
    VkPipeline strokes(StrokeKind kind, GBuffer layout, bool rasterColours = false);
    VkPipelineLayout gbufferLayout() const { return gbufferLayout_; }
    bool materialInputs() const { return materialInputs_; }
    VkPipelineLayout computeLayout() const { return computeLayout_; }
    VkDescriptorSet descriptorSet() const { return descriptorSet_; }

private:
    // A compute pipeline's recipe: its SPIR-V and the constants it is specialised with.
    struct ComputeRecipe {
        std::string shader;
        ComputeConstants constants;
        bool operator<(const ComputeRecipe& other) const;
        bool operator==(const ComputeRecipe& other) const;
        std::string describe() const;  // for the startup log
    };
    // What the compute passes of a key run (none where a pass does not).
    struct ComputePlan {
        std::optional<ComputeRecipe> lightPoints, cull, shade, shadeOverflowing;
    };
    ComputePlan plan(const ComputeKey& key) const;

    void createLayouts();
    static size_t rasterSlot(GBuffer layout, bool rasterColours);  // the index in gbuffer_, points_, lines_
    OwnedPipeline& gbufferSlot(GBuffer layout, bool rasterColours);
    OwnedPipeline& strokeSlot(StrokeKind kind, GBuffer layout, bool rasterColours);
    // Triangles (std::nullopt) or strokes. `concurrent`: made beside others,
    // on a worker thread (the startup log's StartupPhase::concurrent).
    OwnedPipeline createGbufferPipeline(GBuffer layout, bool rasterColours, std::optional<StrokeKind> strokes,
                                        bool concurrent) const;
    OwnedPipeline createComputePipeline(const ComputeRecipe& recipe, bool concurrent) const;
    VkPipeline pipelineFor(const std::optional<ComputeRecipe>& recipe);
    const Compute& computeLocked(const ComputeKey& key);  // compute(), with mutex_ held

    const VulkanContext& context_;
    bool materialInputs_;
    bool opaqueOccluders_;
    bool environment_;
    bool strokes_;
    FaceRules faces_;
    OwnedDescriptorSetLayout setLayout_;
    OwnedDescriptorPool descriptorPool_;
    VkDescriptorSet descriptorSet_ = VK_NULL_HANDLE;  // freed with its pool
    OwnedPipelineLayout computeLayout_, gbufferLayout_;
    // By GBuffer, then the attributes with rasterised colours: the triangles', the points', the lines'.
    std::array<OwnedPipeline, 3> gbuffer_, points_, lines_;
    // Guards the pipelines made (the three arrays above, and these maps): prepare() may run on another thread.
    mutable std::mutex mutex_;
    std::map<ComputeRecipe, OwnedPipeline> byRecipe_;  // every compute pipeline made; compute() hands out views of them
    std::map<ComputeKey, Compute> byKey_;
};

}  // namespace illum
