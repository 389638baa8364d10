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

void cameraRay(uvec2 pixel, out vec3 origin, out vec3 direction) {
    vec2 ndc = (vec2(pixel) + 0.5) / vec2(frame.counts.xy) * 2.0 - 1.0;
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

// Barycentrics of the ray's hit on the triangle's plane (Moeller-Trumbore),
// clamped into the triangle: the rasteriser only reports pixels whose centre
// is inside, so clamping removes rounding, not information.
vec3 rayBarycentrics(Triangle t, vec3 origin, vec3 direction) {
    vec3 e1 = t.position[1] - t.position[0];
    vec3 e2 = t.position[2] - t.position[0];
    vec3 p = cross(direction, e2);
    float det = dot(e1, p);
    if (abs(det) < 1e-30) return vec3(1.0 / 3.0);
    vec3 s = origin - t.position[0];
    float u = dot(s, p) / det;
    float v = dot(direction, cross(s, e1)) / det;
    vec3 b = max(vec3(1.0 - u - v, u, v), vec3(0.0));
    return b / (b.x + b.y + b.z);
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

// Nearest or bilinear as `samplerMode` says (Material::samplers), no mipmaps;
// sRGB textures are decoded to linear before filtering.
vec3 sampleTexture(uint textureIndex, vec2 uv, uint samplerMode, bool srgb) {
    if (textureIndex == ILLUM_NO_TEXTURE) return vec3(1.0);
    TextureInfo info = textures[textureIndex];
    vec2 size = vec2(info.offsetSize.yz);
    if ((samplerMode & ILLUM_SAMPLER_NEAREST) != 0u) {
        vec2 nearest = floor(uv * size);
        return texel(info, int(nearest.x), int(nearest.y), samplerMode, srgb);
    }
    vec2 coord = uv * size - 0.5;
    vec2 base = floor(coord);
    vec2 f = coord - base;
    int x = int(base.x), y = int(base.y);
    vec3 top = mix(texel(info, x, y, samplerMode, srgb), texel(info, x + 1, y, samplerMode, srgb), f.x);
    vec3 bottom = mix(texel(info, x, y + 1, samplerMode, srgb), texel(info, x + 1, y + 1, samplerMode, srgb), f.x);
    return mix(top, bottom, f.y);
}

// V points from the surface to the eye, under either camera.
vec3 viewVector(vec3 P) { return normalize(frame.eye.xyz - P); }

#endif
