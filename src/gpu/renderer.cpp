#include "renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "camera.h"
#include "errors.h"
#include "gpu_barriers.h"
#include "material_mapping.h"
#include "startup_phases.h"
#include "vk_check.h"

namespace illum {
namespace {

constexpr uint64_t kMaxPixels = 1ull << 26;  // 8192 x 8192: ~3 GiB of targets and readback
constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

// The per-pixel diffuse and specular sums that shading in several passes keeps.
uint64_t lightSumBytes(const RenderSettings& settings) {
    return uint64_t(settings.width) * settings.height * 2 * sizeof(glm::vec4);
}

// Screen tiles of ILLUM_TILE_SIZE pixels across `pixels`.
uint32_t tilesAcross(uint32_t pixels) { return (pixels + ILLUM_TILE_SIZE - 1) / ILLUM_TILE_SIZE; }

// What the light points pass writes: a diffuse and a specular sum per face
// (flat) or per vertex (Gouraud), and per vertex again for the flipped
// normals when a material is double-sided.
uint64_t pointLightingBytes(const Scene& scene) {
    uint64_t vertexSums = uint64_t(scene.vertices.size()) * (anyDoubleSided(scene) ? 2 : 1);
    return std::max<uint64_t>(vertexSums, scene.indices.size() / 3) * 2 * sizeof(glm::vec4);
}

// `context`, once the scene is known to fit its limits and illum's: nothing is made before.
const VulkanContext& checkedFor(const Scene& scene, const VulkanContext& context) {
    if (scene.vertices.size() >= (1u << 24))
        throw Error("the scene has " + std::to_string(scene.vertices.size()) + " vertices; illum takes at most 16,777,215");
    if (scene.materials.size() >= (1u << 24)) throw Error("the scene has too many materials");
    LightBuffers::checkCount(context, scene.lights.size());
    checkStorageRange(context, uint64_t(scene.vertices.size()) * sizeof(gpu::Vertex), "the vertices");
    checkStorageRange(context, pointLightingBytes(scene), "the per-vertex light sums");
    return context;
}

}  // namespace

Renderer::Renderer(const VulkanContext& context, const Scene& scene)
    : context_(checkedFor(scene, context)),
      camera_(scene.camera),
      ambient_(scene.ambient),
      background_(scene.background),
      bounds_(scene.bounds),
      vertexCount_(uint32_t(scene.vertices.size())),
      indexCount_(uint32_t(scene.indices.size())),
      pointCount_(uint32_t(scene.points.size())),
      lineCount_(uint32_t(scene.lines.size())),
      backFaceSums_(anyDoubleSided(scene)),
      opaqueOccluders_(std::none_of(scene.materials.begin(), scene.materials.end(),
                                    [](const Material& m) { return m.alphaMode != AlphaMode::Opaque; })),
      environmentBackground_(scene.environmentBackground),
      backgroundBlur_(scene.backgroundBlur),
      pipelines_(context, needsMaterialInputs(scene), faceRules(scene), opaqueOccluders_, scene.environment != nullptr,
                 !scene.points.empty() || !scene.lines.empty()),
      lights_(context),
      scene_(context, scene),
      bvh_(context),
      environment_(context, scene.environment) {
    // The compute path's BVH is built from these when a light first casts shadows.
    if (!context.rayQueries) {
        positions_.reserve(scene.vertices.size());
        for (const Vertex& v : scene.vertices) positions_.push_back(v.position);
        indices_ = scene.indices;
    }
    setLights(scene.lights);
    raysPerHit_ = secondaryRays(scene.materials);
    pointLighting_ = Buffer(context, pointLightingBytes(scene), kStorage, MemoryUse::DeviceLocal);
    frame_ = Buffer(context, sizeof(gpu::Frame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
    probeReadback_ = Buffer(context, sizeof(uint32_t), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    rayCounts_ = Buffer(context, sizeof(glm::uvec4), kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    if (context.timestampsSupported) {
        VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        info.queryCount = kTimestampCount * kMaxPanels;
        VkQueryPool pool;
        VK_CHECK_CREATE(vkCreateQueryPool(context.device, &info, nullptr, &pool));
        queries_ = OwnedQueryPool(context.device, pool);
    }
}

// The members go after this, and a frame in flight may still use them.
Renderer::~Renderer() { vkDeviceWaitIdle(context_.device); }

void Renderer::setLights(const std::vector<Light>& lights) {
    const size_t shadowing = size_t(std::count_if(lights.begin(), lights.end(), [](const Light& l) { return l.shadows; }));
    const bool shadows = shadowing > 0;
    const uint32_t mostShadowing = context_.quirks.maxShadowingLights;
    if (!context_.rayQueries && mostShadowing && shadowing > mostShadowing)
        throw Error(std::to_string(shadowing) + " lights cast shadows; " + context_.chosenDevice().driver +
                    " takes at most " + std::to_string(mostShadowing) +
                    " through the BVH in compute (its shader loops stop after 65,535 iterations): use fewer, or Mesa 25");
    vkDeviceWaitIdle(context_.device);  // the buffers may be in use by a frame in flight
    descriptorsStale_ |= lights_.set(lights);
    shadows_ = shadows;
    shadowingLights_ = uint32_t(shadowing);
    if (shadows) buildRays();
}

void Renderer::buildRays() {
    if (raysBuilt()) return;
    PhaseTimer phase(context_.rayQueries ? "rays: the acceleration structure" : "rays: the BVH");
    if (context_.rayQueries) {
        shadowScene_ = std::make_unique<SceneAccelerationStructure>(context_, scene_.vertices, vertexCount_, scene_.indices,
                                                                    indexCount_ / 3, opaqueOccluders_);
    } else {
        bvh_ = BvhBuffers(context_, positions_, indices_);
        positions_ = {};
        indices_ = {};
    }
    descriptorsStale_ = true;
}

void Renderer::checkRayBudget(uint32_t depth) const {
    const DriverQuirks& quirks = context_.quirks;
    if (!quirks.maxLights) return;
    // The tree's secondary rays at most: raysPerHit_ + raysPerHit_^2 + ... to the depth.
    uint64_t secondary = 0, level = 1;
    for (uint32_t k = 0; k < depth && raysPerHit_; ++k) secondary += level *= raysPerHit_;
    const uint64_t shadowing = shadowingLights_;
    const uint64_t traversals = secondary * (1 + shadowing) + shadowing;
    const uint64_t evaluations = (secondary + 1) * lights_.count();
    const std::string driver = context_.chosenDevice().driver;
    const std::string tree = "--depth " + std::to_string(depth) + " traces up to " + std::to_string(secondary) +
                             " rays a pixel here";
    if (!context_.rayQueries && quirks.maxShadowingLights && traversals > quirks.maxShadowingLights)
        throw Error(tree + ", with " + std::to_string(shadowing) + " shadow rays at each hit; " + driver +
                    " takes at most " + std::to_string(quirks.maxShadowingLights) +
                    " traversals of the BVH a pixel (its shader loops stop after 65,535 iterations): use a smaller "
                    "--depth, fewer shadowing lights, or Mesa 25");
    if (evaluations > quirks.maxLights)
        throw Error(tree + ", each hit lit by " + std::to_string(lights_.count()) + " lights; " + driver +
                    " takes at most " + std::to_string(quirks.maxLights) +
                    " light evaluations a pixel (its shader loops stop after 65,535 iterations): use a smaller "
                    "--depth, fewer lights, or Mesa 25");
}

void Renderer::setMaterials(const std::vector<Material>& materials) {
    scene_.setMaterials(context_, materials);
    raysPerHit_ = secondaryRays(materials);
}

Renderer::TileStats Renderer::tileStats() const {
    TileStats stats;
    const auto* counts = static_cast<const glm::uvec4*>(tileCounts_.mapped());
    uint64_t pixels = 0;
    double weighted = 0.0;
    for (uint32_t t = 0; t < tilesX_ * tilesY_; ++t) {
        uint32_t listed = counts[t].x == ILLUM_TILE_OVERFLOW ? lights_.count() : counts[t].x;
        stats.overflowingTiles += counts[t].x == ILLUM_TILE_OVERFLOW;
        stats.maxLightsPerTile = std::max(stats.maxLightsPerTile, listed);
        weighted += double(listed) * counts[t].y;
        pixels += counts[t].y;
    }
    stats.meanLightsPerPixel = pixels ? weighted / double(pixels) : 0.0;
    return stats;
}

uint32_t Renderer::triangleAt(uint32_t x, uint32_t y) {
    if (x >= target_.width || y >= target_.height) return 0;
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageOffset = {int32_t(x), int32_t(y), 0};
        region.imageExtent = {1, 1, 1};
        vkCmdCopyImageToBuffer(cmd, target_.visibility.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               probeReadback_.handle(), 1, &region);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    });
    uint32_t id;
    std::memcpy(&id, probeReadback_.mapped(), sizeof(id));
    return id;
}

void Renderer::checkImageSize(const VulkanContext& context, uint32_t width, uint32_t height) {
    if (width == 0 || height == 0) throw Error("image size must be at least 1x1");
    uint32_t maxSide = context.properties.limits.maxImageDimension2D;
    if (width > maxSide || height > maxSide)
        throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                    " is over the device's limit of " + std::to_string(maxSide) + " per side");
    if (uint64_t(width) * height > kMaxPixels)
        throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) + " is over illum's limit of 67,108,864 pixels");
}

// The device is idle.
void Renderer::prepareTarget(uint32_t width, uint32_t height, bool attributes, bool display) {
    target_ = Target{};
    target_.visibility = Image(context_, width, height, kVisibilityFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
    // 32 bytes a pixel more: only for a frame that asks for them.
    const uint32_t attributeWidth = attributes ? width : 1, attributeHeight = attributes ? height : 1;
    for (Image* image : {&target_.positions, &target_.normals})
        *image = Image(context_, attributeWidth, attributeHeight, kAttributeFormat,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    target_.attributes = attributes;
    target_.depth = Image(context_, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                          VK_IMAGE_ASPECT_DEPTH_BIT);
    target_.colour = Image(context_, width, height, Renderer::kColourFormat,
                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    // Likewise the window's bytes (Output), only for a frame that writes them.
    target_.display = Image(context_, display ? width : 1, display ? height : 1, kDisplayFormat,
                            VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
    target_.displayed = display;
    uint64_t pixels = uint64_t(width) * height;
    target_.colourReadback = Buffer(context_, pixels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    tilesX_ = tilesAcross(width);
    tilesY_ = tilesAcross(height);
    uint64_t tiles = uint64_t(tilesX_) * tilesY_;
    // The lists themselves only once a frame culls (prepareFrame): they are large.
    tileLights_ = Buffer(context_, 0, kStorage, MemoryUse::DeviceLocal);
    // Likewise the running light sums, only for a frame shaded in several passes.
    partialSums_ = Buffer(context_, 0, kStorage, MemoryUse::DeviceLocal);
    // Read by tileStats() on the host.
    tileCounts_ = Buffer(context_, tiles * 16, kStorage, MemoryUse::Readback);
    std::memset(tileCounts_.mapped(), 0, tiles * 16);
    overflowingTiles_ = Buffer(context_, 16 + tiles * 4,
                               kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUse::DeviceLocal);
    target_.width = width;
    target_.height = height;
    descriptorsStale_ = true;
}

// Called only by prepareFrame, with the device idle.
void Renderer::writeDescriptors() {
    DescriptorContents contents;
    contents.buffer(ILLUM_BINDING_FRAME, frame_);
    contents.buffer(ILLUM_BINDING_VERTICES, scene_.vertices);
    contents.buffer(ILLUM_BINDING_INDICES, scene_.indices);
    contents.texels(ILLUM_BINDING_MATERIALS, scene_.materialTexels);
    contents.buffer(ILLUM_BINDING_POINT_LIGHTING, pointLighting_);
    contents.buffer(ILLUM_BINDING_TEXELS, scene_.texels);
    contents.buffer(ILLUM_BINDING_TEXTURE_INFOS, scene_.textureInfos);
    contents.buffer(ILLUM_BINDING_TILE_LIGHTS, tileLights_);
    contents.buffer(ILLUM_BINDING_TILE_COUNTS, tileCounts_);
    contents.buffer(ILLUM_BINDING_OVERFLOWING_TILES, overflowingTiles_);
    contents.buffer(ILLUM_BINDING_PARTIAL_SUMS, partialSums_);
    contents.buffer(ILLUM_BINDING_RAY_COUNTS, rayCounts_);
    contents.image(ILLUM_BINDING_VISIBILITY, target_.visibility);
    contents.image(ILLUM_BINDING_OUTPUT, target_.colour);
    contents.image(ILLUM_BINDING_POSITIONS, target_.positions);
    contents.image(ILLUM_BINDING_NORMALS, target_.normals);
    contents.image(ILLUM_BINDING_DISPLAY, target_.display);
    lights_.describe(contents);
    bvh_.describe(contents);
    environment_.describe(contents);
    if (shadowScene_) contents.shadowScene = shadowScene_->topLevel();
    pipelines_.writeDescriptorSet(contents);
    descriptorsStale_ = false;
}

Renderer::RayCounts Renderer::rayCounts() const {
    if (!raysCounted_) return {};
    glm::uvec4 counts;
    std::memcpy(&counts, rayCounts_.mapped(), sizeof(counts));
    return {counts.x, counts.y};
}

uint32_t Renderer::shadePasses(const RenderSettings& settings) const {
    // (Whitted's rays sum every light at each hit: its loop is never in blocks.)
    bool plainLoop = settings.shading == Shading::Phong && settings.culling == Culling::None &&
                     (settings.view == View::Shaded || settings.view == View::Diffuse || settings.view == View::Specular);
    if (!plainLoop || lights_.count() <= ILLUM_UNIFORM_LIGHTS) return 1;
    // Sums too large for one storage buffer (lavapipe: 128 MiB, about 2048x2048): one pass over the storage buffer.
    if (lightSumBytes(settings) > context_.properties.limits.maxStorageBufferRange) return 1;
    return (lights_.count() + ILLUM_UNIFORM_LIGHTS - 1) / ILLUM_UNIFORM_LIGHTS;
}

LightSource Renderer::lightSource(const RenderSettings& settings) const {
    if (shadePasses(settings) > 1) return LightSource::Blocks;
    // Tiled Phong reads its tiles' lists from the texel buffer whatever this says: it shares the default's key.
    if (perPixel(settings.shading) && settings.culling == Culling::Tiled) return LightSource::Uniform;
    return lights_.count() > ILLUM_UNIFORM_LIGHTS ? LightSource::Texels : LightSource::Uniform;
}

RenderPipelines::ComputeKey Renderer::computeKey(const RenderSettings& settings) const {
    return {settings.shading, settings.specular, settings.view, settings.culling, gbufferLayout(settings), shadows_,
            lightSource(settings), settings.output, lights_.types()};
}

RenderPipelines::RasterKey Renderer::rasterKey(const RenderSettings& settings) const {
    return {gbufferLayout(settings), rasterInterpolatesColours(settings, pipelines_.materialInputs()), pointCount_ > 0,
            lineCount_ > 0};
}

Renderer::PipelineSet Renderer::pipelinesFor(const std::vector<RenderSettings>& frames) const {
    PipelineSet set;
    for (const RenderSettings& settings : frames) {
        set.keys.push_back(computeKey(settings));
        set.rasters.push_back(rasterKey(settings));
    }
    return set;
}

std::vector<RenderSettings> Renderer::everyPolygonMethod(bool culling, GBuffer gbuffer, Output output) {
    std::vector<RenderSettings> frames;
    for (const auto& shading : kShadingNames) {
        if (shading.value == Shading::Whitted) continue;
        for (const auto& specular : kSpecularNames)
            for (const auto& view : kViewNames)
                for (Culling c : {Culling::None, Culling::Tiled}) {
                    if (c == Culling::Tiled && !culling) continue;
                    RenderSettings settings;
                    settings.shading = shading.value;
                    settings.specular = specular.value;
                    settings.view = view.value;
                    settings.culling = c;
                    settings.gbuffer = gbuffer;
                    settings.output = output;
                    frames.push_back(settings);
                }
    }
    return frames;
}

void Renderer::prepareFrame(const RenderSettings& settings) {
    checkImageSize(context_, settings.width, settings.height);
    // Auto: a panel of this frame may be Phong's (the demo's split view).
    // A target keeps its attribute images once made: a frame of either layout can follow.
    const bool attributes = settings.gbuffer != GBuffer::Visibility;
    const bool display = settings.output != Output::Linear;
    const bool newTarget = settings.width != target_.width || settings.height != target_.height ||
                           (attributes && !target_.attributes) || (display && !target_.displayed);
    // Every method culls with the light grid; Phong's tiles also need their lists.
    const bool grid = settings.culling == Culling::Tiled;
    const bool tileLists = grid && perPixel(settings.shading);
    const bool whitted = settings.shading == Shading::Whitted;
    if (whitted) {
        if (settings.depth > kMaxDepth) throw Error("Whitted's depth is at most " + std::to_string(kMaxDepth));
        checkRayBudget(settings.depth);
    }
    // A Whitted frame is prepared for Phong's panels too (the demo's split
    // view prepares once for all its panels): Phong's plain loop may need
    // the light blocks, which Whitted's never reads.
    RenderSettings phong = settings;
    if (whitted) phong.shading = Shading::Phong;
    const bool blocks = shadePasses(phong) > 1;
    const uint64_t listBytes =
        tileLists ? uint64_t(tilesAcross(settings.width)) * tilesAcross(settings.height) * ILLUM_TILE_CAPACITY * 4 : 0;
    if (tileLists)
        checkStorageRange(context_, listBytes, "the tile light lists of " + std::to_string(settings.width) + "x" +
                                                  std::to_string(settings.height) + " (use a smaller --size to cull)");
    const uint64_t sumBytes = blocks ? lightSumBytes(settings) : 0;
    // Anything to remake waits for the frame in flight, once.
    if (newTarget || lights_.stale(grid, blocks) || tileLights_.size() < listBytes || partialSums_.size() < sumBytes ||
        descriptorsStale_ || (whitted && !raysBuilt())) {
        vkDeviceWaitIdle(context_.device);
        if (whitted) buildRays();
        if (newTarget)
            prepareTarget(settings.width, settings.height, attributes || target_.attributes, display || target_.displayed);
        descriptorsStale_ |= lights_.update(grid, blocks);
        if (tileLights_.size() < listBytes) {
            tileLights_ = Buffer(context_, listBytes, kStorage, MemoryUse::DeviceLocal);
            descriptorsStale_ = true;
        }
        if (partialSums_.size() < sumBytes) {
            partialSums_ = Buffer(context_, sumBytes, kStorage, MemoryUse::DeviceLocal);
            descriptorsStale_ = true;
        }
        if (descriptorsStale_) writeDescriptors();
    }

    CameraRays camera = cameraRays(camera_, settings.width, settings.height);
    gpu::Frame frame{};
    frame.viewProjection = glm::mat4(camera.viewProjection);
    frame.eye = glm::vec4(glm::vec3(camera.eye), camera.orthographic ? 1.0f : 0.0f);
    frame.forward = glm::vec4(glm::vec3(camera.forward), 0.0f);
    frame.right = glm::vec4(glm::vec3(camera.right), 0.0f);
    frame.up = glm::vec4(glm::vec3(camera.up), 0.0f);
    frame.ambient = glm::vec4(ambient_, 0.0f);
    frame.background = glm::vec4(background_, 1.0f);
    frame.boundsMin = glm::vec4(bounds_.min, 0.0f);
    frame.boundsMax = glm::vec4(bounds_.max, 0.0f);
    frame.counts = glm::uvec4(settings.width, settings.height, 0, indexCount_ / 3);
    frame.counts2 = glm::uvec4(vertexCount_, 0, 0, whitted ? settings.depth : 0);
    frame.tiles = glm::uvec4(tilesX_, tilesY_, 0, 0);
    // Shadow rays start this far off the surface, scaled to the scene (docs/design.md, "Shadows").
    float diagonal = std::max(glm::length(bounds_.max - bounds_.min), 1e-6f);
    frame.shadowRays = glm::vec4(float(ILLUM_SHADOW_RAY_OFFSET) * diagonal, 2.0f * diagonal, 0.0f, 0.0f);
    frame.tone = glm::vec4(float(std::exp2(settings.tone.exposure)), settings.tone.map == ToneMap::Neutral ? 1.0f : 0.0f,
                           0.0f, 0.0f);
    lights_.describe(frame);
    environment_.describe(frame, environmentBackground_, backgroundBlur_);
    std::memcpy(frame_.mapped(), &frame, sizeof(frame));
    viewProjection_ = frame.viewProjection;
}

RenderResult Renderer::render(const RenderSettings& settings, Readback readback) {
    prepareFrame(settings);
    const bool ids = readback == Readback::ColourAndTriangleIds;
    const uint64_t pixels = uint64_t(settings.width) * settings.height;
    if (ids && !target_.idReadback.handle())
        target_.idReadback = Buffer(context_, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        recordFrame(cmd, settings, 0);
        // Both images are left in TRANSFER_SRC_OPTIMAL.
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {settings.width, settings.height, 1};
        vkCmdCopyImageToBuffer(cmd, target_.colour.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               target_.colourReadback.handle(), 1, &region);
        if (ids)
            vkCmdCopyImageToBuffer(cmd, target_.visibility.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   target_.idReadback.handle(), 1, &region);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                      VK_ACCESS_2_HOST_READ_BIT);
    });

    RenderResult result;
    result.width = settings.width;
    result.height = settings.height;
    result.rgba.resize(pixels * 4);
    std::memcpy(result.rgba.data(), target_.colourReadback.mapped(), pixels * 16);
    if (ids) {
        result.triangleIds.resize(pixels);
        std::memcpy(result.triangleIds.data(), target_.idReadback.mapped(), pixels * 4);
    }
    result.times = passTimes(0);
    return result;
}

}  // namespace illum
