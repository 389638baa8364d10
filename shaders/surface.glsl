// Recovers the surface under a pixel from the visibility buffer's triangle id:
// the camera ray through the pixel centre is intersected with that triangle,
// which gives perspective-correct barycentrics (also under an orthographic
// camera) without VK_KHR_fragment_shader_barycentric.
#ifndef ILLUM_SURFACE_GLSL
#define ILLUM_SURFACE_GLSL

struct Triangle {
    uint index[3];
    vec3 position[3];
};

Triangle loadTriangle(uint triangle) {
    Triangle t;
    for (int k = 0; k < 3; ++k) {
        t.index[k] = indices[3 * triangle + k];
        t.position[k] = vertices[t.index[k]].position.xyz;
    }
    return t;
}

uint triangleMaterial(Triangle t) { return uint(vertices[t.index[0]].normal.w); }

// The face normal, turned to the side its vertex normals face (the model's flat shading).
vec3 faceNormal(Triangle t) {
    vec3 n = normalize(cross(t.position[1] - t.position[0], t.position[2] - t.position[0]));
    vec3 vertexSide = vertices[t.index[0]].normal.xyz + vertices[t.index[1]].normal.xyz +
                      vertices[t.index[2]].normal.xyz;
    return dot(n, vertexSide) < 0.0 ? -n : n;
}

// The ray through `position` on the image, in pixels (pixel centres are at
// +0.5): a pixel's own ray, or a neighbour's for a texture's footprint.
void cameraRayAt(vec2 position, out vec3 origin, out vec3 direction) {
    vec2 ndc = position / vec2(frame.counts.xy) * 2.0 - 1.0;
    // Image row 0 is the top: +y in NDC points down in Vulkan.
    vec3 offset = ndc.x * frame.right.xyz - ndc.y * frame.up.xyz;
    if (frame.eye.w > 0.5) {
        origin = frame.eye.xyz + offset;
        direction = frame.forward.xyz;
    } else {
        origin = frame.eye.xyz;
        direction = normalize(frame.forward.xyz + offset);
    }
}

void cameraRay(uvec2 pixel, out vec3 origin, out vec3 direction) {
    cameraRayAt(vec2(pixel) + 0.5, origin, direction);
}

// Barycentrics of the ray's hit on the triangle's plane (Moeller-Trumbore),
// not clamped: a neighbouring pixel's ray may pass outside the triangle.
vec3 planeBarycentrics(Triangle t, vec3 origin, vec3 direction) {
    vec3 e1 = t.position[1] - t.position[0];
    vec3 e2 = t.position[2] - t.position[0];
    vec3 p = cross(direction, e2);
    float det = dot(e1, p);
    if (abs(det) < 1e-30) return vec3(1.0 / 3.0);
    vec3 s = origin - t.position[0];
    float u = dot(s, p) / det;
    float v = dot(direction, cross(s, e1)) / det;
    return vec3(1.0 - u - v, u, v);
}

// The same, clamped into the triangle: the rasteriser only reports pixels
// whose centre is inside, so clamping removes rounding, not information.
vec3 rayBarycentrics(Triangle t, vec3 origin, vec3 direction) {
    vec3 b = max(planeBarycentrics(t, origin, direction), vec3(0.0));
    return b / (b.x + b.y + b.z);
}

// Barycentrics on the triangle's plane, none clamped, of the rays through
// the centres of `pixel` and of the pixels right of and below it: the
// texture footprint (ray differentials) that picks a mip level.
void footprintBarycentrics(Triangle t, uvec2 pixel, out vec3 centre, out vec3 right, out vec3 below) {
    vec3 origin, direction;
    cameraRayAt(vec2(pixel) + vec2(0.5, 0.5), origin, direction);
    centre = planeBarycentrics(t, origin, direction);
    cameraRayAt(vec2(pixel) + vec2(1.5, 0.5), origin, direction);
    right = planeBarycentrics(t, origin, direction);
    cameraRayAt(vec2(pixel) + vec2(0.5, 1.5), origin, direction);
    below = planeBarycentrics(t, origin, direction);
}

// The surface point under the pixel centre on triangle t, and its barycentrics.
// cull.comp and shade.comp both call this, so they agree on every point.
vec3 surfacePoint(Triangle t, uvec2 pixel, out vec3 b) {
    vec3 origin, direction;
    cameraRay(pixel, origin, direction);
    b = rayBarycentrics(t, origin, direction);
    return b.x * t.position[0] + b.y * t.position[1] + b.z * t.position[2];
}

float srgbToLinear(float c) {
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

// Texel index i on an axis of n texels, wrapped as `mode` (ILLUM_WRAP_*).
int wrapTexel(int i, int n, uint mode) {
    if (mode == ILLUM_WRAP_CLAMP_TO_EDGE) return clamp(i, 0, n - 1);
    if (mode == ILLUM_WRAP_MIRRORED_REPEAT) {
        int period = ((i % (2 * n)) + 2 * n) % (2 * n);
        return period < n ? period : 2 * n - 1 - period;
    }
    return ((i % n) + n) % n;
}

vec3 texel(TextureInfo info, int x, int y, uint samplerMode, bool srgb) {
    int w = int(info.offsetSize.y), h = int(info.offsetSize.z);
    x = wrapTexel(x, w, samplerMode & 3u);
    y = wrapTexel(y, h, (samplerMode >> 2) & 3u);
    vec3 c = unpackUnorm4x8(texels[info.offsetSize.x + uint(y * w + x)]).rgb;
    return srgb ? vec3(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)) : c;
}

// One level, bilinear, or nearest: the same four texels, with the weights
// snapped to 0 or 1 (lavapipe runs both sides of a branch, so one path
// serves both filters). sRGB textures are decoded to linear before filtering.
vec3 sampleLevel(TextureInfo info, vec2 uv, bool nearest, uint samplerMode, bool srgb) {
    vec2 coord = uv * vec2(info.offsetSize.yz) - 0.5;
    vec2 base = floor(coord);
    vec2 f = coord - base;
    if (nearest) f = step(vec2(0.5), f);
    int x = int(base.x), y = int(base.y);
    vec3 top = mix(texel(info, x, y, samplerMode, srgb), texel(info, x + 1, y, samplerMode, srgb), f.x);
    vec3 bottom = mix(texel(info, x, y + 1, samplerMode, srgb), texel(info, x + 1, y + 1, samplerMode, srgb), f.x);
    return mix(top, bottom, f.y);
}

// The texture at `uv`, filtered as `samplerMode` says (Material::samplers).
// `dx`, `dy`: how uv changes to the next pixel right and down. Their longer
// side, in level-0 texels, is the footprint: its log2 is the level of detail
// (0 or less: magnified, level 0 with the magnification filter). Minified,
// the levels are level 0 (no mipmaps), the nearest level, or the two
// nearest blended (trilinear). Always two samples, for the same reason as above.
vec3 sampleTexture(uint firstLevel, vec2 uv, vec2 dx, vec2 dy, uint samplerMode, bool srgb) {
    if (firstLevel == ILLUM_NO_TEXTURE) return vec3(1.0);
    TextureInfo info = textures[firstLevel];
    vec2 size = vec2(info.offsetSize.yz);
    vec2 a = dx * size, b = dy * size;
    float lod = 0.5 * log2(max(max(dot(a, a), dot(b, b)), 1e-30));
    bool magnified = !(lod > 0.0);
    uint mip = magnified ? ILLUM_MIP_NONE : (samplerMode >> ILLUM_MIP_SHIFT) & 3u;
    bool nearest = (samplerMode & (magnified ? ILLUM_SAMPLER_MAGNIFY_NEAREST : ILLUM_SAMPLER_MINIFY_NEAREST)) != 0u;
    float top = float(info.offsetSize.w - 1u);
    float level = mip == ILLUM_MIP_NONE ? 0.0 : mip == ILLUM_MIP_NEAREST ? min(floor(lod + 0.5), top) : min(lod, top);
    uint lower = uint(floor(level)), upper = min(lower + 1u, uint(top));
    return mix(sampleLevel(textures[firstLevel + lower], uv, nearest, samplerMode, srgb),
               sampleLevel(textures[firstLevel + upper], uv, nearest, samplerMode, srgb), level - float(lower));
}

// V points from the surface to the eye, under either camera.
vec3 viewVector(vec3 P) { return normalize(frame.eye.xyz - P); }

#endif
