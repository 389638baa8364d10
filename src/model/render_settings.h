// What one frame is asked for: the size, the shading method, the specular
// term, the debug view, the light culling, the G-buffer's layout and the
// output image, with each enum's names; and what the frame's passes cost.
#pragma once

#include <cstdint>

#include "colour_encoding.h"
#include "named_values.h"

namespace illum {

// Whitted: ray tracing, the global method the model names: Phong's local
// model at the pixel's surface, plus k_r times what the reflected ray
// finds and k_t times what the refracted ray finds, to RenderSettings::depth
// bounces (docs/design.md, "Whitted ray tracing").
enum class Shading { Flat = 0, Gouraud = 1, Phong = 2, Whitted = 3 };
enum class Specular { Blinn = 0, Phong = 1 };
// What the shading pass writes: the model's sum, or one of its parts (debug views).
enum class View { Shaded = 0, Normals = 1, Positions = 2, Ambient = 3, Diffuse = 4, Specular = 5 };
// Which lights each evaluation of the model visits: all of them, or only those
// that can reach it. Tiled, Phong's per-pixel loop takes its screen tile's
// list (a cull pass makes the lists); flat and Gouraud take each face's or
// vertex's lights from its cell of the world-space light grid, with no cull
// pass. Culling needs lights with a range to gain anything.
enum class Culling { None = 0, Tiled = 1 };
// Where a pass's plain loop over the lights reads them (shaders/shared_types.h,
// ILLUM_LIGHTS_*): the renderer chooses by the light count, a pipeline each.
enum class LightSource { Uniform = 0, Blocks = 1, Texels = 2 };
// What the raster pass leaves the compute passes (docs/design.md, "Two
// G-buffers"): the visibility buffer's triangle ids, from which they recover
// the surface; or also the position and normal as the rasteriser
// interpolated them, from which Phong shades without the triangle; or, auto,
// each method's faster one (layoutOf).
enum class GBuffer { Visibility = 0, Attributes = 1, Auto = 2 };
// What the shading pass writes (shaders/shared_types.h, ILLUM_OUTPUT_*): the
// linear 32-bit floats that files and readback take (colourImage), or, for a
// window that shows the image at its size, sRGB-encoded bytes in the
// window's channel order (displayImage), which presenting copies as they are.
enum class Output { Linear = 0, SrgbRgba = 1, SrgbBgra = 2 };
// How shadow rays are cast (--rays; a device's choice, made once with its
// context): by the device's ray queries, through the scene's BVH in a
// compute shader (any device), or, auto, ray queries where the device has
// them and the compute path elsewhere, or where it is measured faster
// (src/gpu/driver_quirks.h). The same images, but at an occluder's edges.
enum class RayPath { Auto, Query, Compute };

inline constexpr NameTable<Shading, 4> kShadingNames{{{Shading::Flat, "flat"},
                                                     {Shading::Gouraud, "gouraud"},
                                                     {Shading::Phong, "phong"},
                                                     {Shading::Whitted, "whitted"}}};
inline constexpr NameTable<Specular, 2> kSpecularNames{{{Specular::Blinn, "blinn"}, {Specular::Phong, "phong"}}};
inline constexpr NameTable<View, 6> kViewNames{{{View::Shaded, "shaded"},
                                                {View::Normals, "normals"},
                                                {View::Positions, "positions"},
                                                {View::Ambient, "ambient"},
                                                {View::Diffuse, "diffuse"},
                                                {View::Specular, "specular"}}};
inline constexpr NameTable<Culling, 2> kCullingNames{{{Culling::None, "none"}, {Culling::Tiled, "tiled"}}};
inline constexpr NameTable<GBuffer, 3> kGBufferNames{
    {{GBuffer::Visibility, "visibility"}, {GBuffer::Attributes, "attributes"}, {GBuffer::Auto, "auto"}}};

inline constexpr NameTable<RayPath, 3> kRayPathNames{
    {{RayPath::Auto, "auto"}, {RayPath::Query, "query"}, {RayPath::Compute, "compute"}}};

inline const char* shadingName(Shading shading) { return nameOf(kShadingNames, shading); }

// Whitted's bounces (RenderSettings::depth, --depth): 3 unless asked, at most 16.
inline constexpr uint32_t kDefaultDepth = 3;
inline constexpr uint32_t kMaxDepth = 16;

// Whether a method evaluates the lights at each pixel's own point and
// normal (Phong, and Whitted at its primary hit).
inline bool perPixel(Shading shading) { return shading == Shading::Phong || shading == Shading::Whitted; }
inline const char* specularName(Specular specular) { return nameOf(kSpecularNames, specular); }
inline const char* viewName(View view) { return nameOf(kViewNames, view); }
inline const char* cullingName(Culling culling) { return nameOf(kCullingNames, culling); }
inline const char* gbufferName(GBuffer gbuffer) { return nameOf(kGBufferNames, gbuffer); }

struct RenderSettings {
    uint32_t width = 1280;
    uint32_t height = 720;
    Shading shading = Shading::Phong;
    Specular specular = Specular::Blinn;
    View view = View::Shaded;
    Culling culling = Culling::None;
    GBuffer gbuffer = GBuffer::Auto;
    Output output = Output::Linear;
    // Whitted only: a hit at depth k (the pixel's own is 0) casts its
    // reflected and refracted rays only if k < depth; 0 is Phong.
    uint32_t depth = kDefaultDepth;
    // Applied by the shading pass to the sum it writes: the demo's
    // --exposure and --tonemap. `render` leaves it as is and maps the linear
    // sum when it writes a PNG (writeImage), so that a PFM stays linear.
    Tone tone;
};

// The layout a frame of `settings` rasterises, for a scene where some
// material varies per pixel or none does (`materialInputs`:
// needsMaterialInputs). Auto is the faster one on lavapipe
// (docs/design.md, "Two G-buffers"): the attributes for Phong and Whitted, which then
// shades without reading the triangle, and for Gouraud where no material
// varies per pixel, whose colours the raster pass then interpolates
// (rasterInterpolatesColours); else the visibility buffer, since flat and
// textured Gouraud read the triangle either way.
inline GBuffer layoutOf(const RenderSettings& settings, bool materialInputs) {
    if (settings.gbuffer != GBuffer::Auto) return settings.gbuffer;
    const bool attributes = perPixel(settings.shading) || (settings.shading == Shading::Gouraud && !materialInputs);
    return attributes ? GBuffer::Attributes : GBuffer::Visibility;
}

// Whether the raster pass interpolates the vertices' colours itself, for the
// shading pass to copy (docs/design.md, "Two G-buffers"): Gouraud under the
// attributes layout where no material varies per pixel, in the views whose
// colour light_points.comp makes. It also sets shade.comp's RASTER_COLOURS
// (RenderPipelines::compute).
inline bool rasterInterpolatesColours(const RenderSettings& settings, bool materialInputs) {
    return settings.shading == Shading::Gouraud && layoutOf(settings, materialInputs) == GBuffer::Attributes &&
           !materialInputs && settings.view != View::Normals && settings.view != View::Positions;
}

// GPU time of each pass from timestamp queries, in milliseconds (0 where a
// pass did not run, or the device has no timestamps).
struct PassTimes {
    double gbuffer = 0.0;
    double lightPoints = 0.0;  // per face (flat) or per vertex (Gouraud)
    double cull = 0.0;         // tiled culling
    double shade = 0.0;
    double total = 0.0;
};

}  // namespace illum
