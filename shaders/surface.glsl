// Recovers the surface under a pixel from the G-buffer (recoverSurface, at
// the end). From the visibility buffer's triangle id: the camera ray through
// the pixel centre is intersected with that triangle, which gives
// perspective-correct barycentrics (also under an orthographic camera)
// without VK_KHR_fragment_shader_barycentric. From the attributes layout:
// the position and normal the rasteriser interpolated, and the triangle only
// where a pass needs more.
#ifndef ILLUM_SURFACE_GLSL
#define ILLUM_SURFACE_GLSL

// ILLUM_GBUFFER_*: which layout the raster pass wrote.
layout(constant_id = ILLUM_CONST_GBUFFER) const int GBUFFER = ILLUM_GBUFFER_VISIBILITY;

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

// Whether the camera sees t from behind: glTF's front is the side from which
// its corners run counter-clockwise, the side cross(p1 - p0, p2 - p0) points
// to. The same for every point of the triangle (it is flat), and the same
// rule as the G-buffer pipeline's culling.
bool seenFromBehind(Triangle t) {
    vec3 n = cross(t.position[1] - t.position[0], t.position[2] - t.position[0]);
    vec3 toEye = frame.eye.w > 0.5 ? -frame.forward.xyz : frame.eye.xyz - t.position[0];
    return dot(n, toEye) < 0.0;
}

// The camera's rays (Frame::eye, forward, right, up and the image's size),
// which readCameraFrame() copies here at the top of main(), as
// environment.glsl's EnvironmentFrame: read where the rays are made, inside
// the shading's branches, lavapipe 22.3 loaded each number lane by lane.
// Every pass that makes a camera ray (cameraRayAt) calls readCameraFrame().
struct CameraFrame {
    vec3 eye;
    bool orthographic;
    vec3 forward, right, up;
    vec2 imageSize;
};
CameraFrame cameraFrame;

void readCameraFrame() {
    cameraFrame = CameraFrame(frame.eye.xyz, frame.eye.w > 0.5, frame.forward.xyz, frame.right.xyz, frame.up.xyz,
                              vec2(frame.counts.xy));
}

// The ray through `position` on the image, in pixels (pixel centres are at
// +0.5): a pixel's own ray, or a neighbour's for a texture's footprint.
void cameraRayAt(vec2 position, out vec3 origin, out vec3 direction) {
    vec2 ndc = position / cameraFrame.imageSize * 2.0 - 1.0;
    // Image row 0 is the top: +y in NDC points down in Vulkan.
    vec3 offset = ndc.x * cameraFrame.right - ndc.y * cameraFrame.up;
    if (cameraFrame.orthographic) {
        origin = cameraFrame.eye + offset;
        direction = cameraFrame.forward;
    } else {
        origin = cameraFrame.eye;
        direction = normalize(cameraFrame.forward + offset);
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

// V points from the surface to the eye, under either camera.
vec3 viewVector(vec3 P) { return normalize(frame.eye.xyz - P); }

struct Surface {
    uint triangle;
    Triangle t;  // with the triangle (recoverSurface's withTriangle), else undefined
    vec3 b;      // the pixel ray's barycentrics in t, clamped into it: likewise
    vec3 P;
    vec3 N;      // the vertex normals interpolated at P, unit
    uint material;
    bool fromBehind;  // the camera sees the face's back
};

// The surface under `pixel`, whose G-buffer id is `id` (not 0). Under the
// attributes layout, only a pass that reads t or b (flat's face, Gouraud's
// vertices, the textures, the shadow rays' lift) pays for the triangle:
// withTriangle is a constant in each pass, so the unused path compiles away.
Surface recoverSurface(uvec2 pixel, uint id, bool withTriangle) {
    Surface s;
    s.triangle = id - 1u;
    if (GBUFFER == ILLUM_GBUFFER_ATTRIBUTES) {
        vec4 positionMaterial = imageLoad(positions, ivec2(pixel));
        vec4 normalFacing = imageLoad(normals, ivec2(pixel));
        s.P = positionMaterial.xyz;
        s.material = uint(positionMaterial.w);
        s.N = normalize(normalFacing.xyz);
        s.fromBehind = normalFacing.w < 0.0;
        if (withTriangle) {
            s.t = loadTriangle(s.triangle);
            vec3 origin, direction;
            cameraRay(pixel, origin, direction);
            s.b = rayBarycentrics(s.t, origin, direction);
        }
    } else {
        s.t = loadTriangle(s.triangle);
        s.P = surfacePoint(s.t, pixel, s.b);
        s.material = triangleMaterial(s.t);
        s.N = normalize(s.b.x * vertices[s.t.index[0]].normal.xyz + s.b.y * vertices[s.t.index[1]].normal.xyz +
                        s.b.z * vertices[s.t.index[2]].normal.xyz);
        s.fromBehind = seenFromBehind(s.t);
    }
    return s;
}

// The scene has points or lines (Scene::points, Scene::lines): without,
// their branch compiles out, which lavapipe would otherwise run for every
// pixel (it runs both sides of a branch).
layout(constant_id = ILLUM_CONST_STROKES) const bool STROKES = false;

// Whether the visibility buffer's id is a point's or a line's (strokes.frag).
bool isStroke(uint id) { return STROKES && (id & (ILLUM_ID_POINT | ILLUM_ID_LINE)) != 0u; }

// The colour of the point or line a pixel shows, unlit (docs/gltf.md,
// "Points and lines"): its vertex's; along a segment, its two ends' mixed
// at the segment's point nearest the pixel's camera ray, which makes the
// blend perspective-correct. reference_pixel.cpp's strokeColour is this in C++.
vec3 strokeColour(uvec2 pixel, uint id) {
    uint first = id & ILLUM_ID_VERTEX_MASK;
    vec3 c0 = vertices[first].colour.rgb;
    if ((id & ILLUM_ID_LINE) == 0u) return c0;
    vec3 origin, direction;
    cameraRay(pixel, origin, direction);
    vec3 p0 = vertices[first].position.xyz, e = vertices[first + 1u].position.xyz - p0, w = p0 - origin;
    float a = dot(e, e), b = dot(e, direction), c = dot(direction, direction);
    float denominator = a * c - b * b;
    float t = denominator > 1e-12 * a * c ? clamp((b * dot(direction, w) - c * dot(e, w)) / denominator, 0.0, 1.0) : 0.0;
    return mix(c0, vertices[first + 1u].colour.rgb, t);
}

#endif
