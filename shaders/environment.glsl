// Light from the surroundings (docs/design.md, "Environment light"): E(N)
// from nine spherical-harmonic coefficients, and the prefiltered ladder
// sampled bilinearly, two levels blended. src/model/environment.cpp is the
// same in C++ (double precision), reading the same floats. Needs the
// specialization constants ENVIRONMENT and SPECULAR, and bindings.glsl.
#ifndef ILLUM_ENVIRONMENT_GLSL
#define ILLUM_ENVIRONMENT_GLSL

const float kPi = 3.14159265358979;

// Where level k of the ladder lies in ILLUM_BINDING_ENVIRONMENT: (first
// texel, width); its height is half. The widths are fixed
// (ILLUM_ENVIRONMENT_WIDTH_*) but the last, the map's own
// (Frame::environment.z), so the place is arithmetic: an array in the frame
// uniform indexed per lane cost lavapipe a gather for each use.
ivec2 levelPlace(int k) {
    const int w0 = ILLUM_ENVIRONMENT_WIDTH_0, w1 = ILLUM_ENVIRONMENT_WIDTH_1, w2 = ILLUM_ENVIRONMENT_WIDTH_2,
              w3 = ILLUM_ENVIRONMENT_WIDTH_3, w4 = ILLUM_ENVIRONMENT_WIDTH_4, w5 = ILLUM_ENVIRONMENT_WIDTH_5,
              w6 = ILLUM_ENVIRONMENT_WIDTH_6;
    int first = (k > 0 ? w0 * w0 / 2 : 0) + (k > 1 ? w1 * w1 / 2 : 0) + (k > 2 ? w2 * w2 / 2 : 0) +
                (k > 3 ? w3 * w3 / 2 : 0) + (k > 4 ? w4 * w4 / 2 : 0) + (k > 5 ? w5 * w5 / 2 : 0) +
                (k > 6 ? w6 * w6 / 2 : 0);
    int width = k == 0 ? w0 : k == 1 ? w1 : k == 2 ? w2 : k == 3 ? w3 : k == 4 ? w4 : k == 5 ? w5 : k == 6 ? w6
                                                                                                   : int(frame.environment.z);
    return ivec2(first, width);
}

// Where unit direction d falls on the equirectangular levels (environment.h,
// equirectCoordinates). The polar angle by atan: lavapipe's acos is coarse
// enough to move a sharp level's sample visibly.
vec2 equirectCoordinates(vec3 d) { return vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), atan(length(d.xz), d.y) / kPi); }

// Level k bilinearly at uv: x wraps around, y clamps at the poles. uv is in
// [0, 1], so a tap is at most one texel off either edge, and a select wraps
// it where % would cost lavapipe an integer division per lane.
vec3 sampleLevel(int k, vec2 uv) {
    ivec2 place = levelPlace(k);
    int w = place.y, h = place.y / 2;
    vec2 coord = uv * vec2(w, h) - 0.5;
    vec2 base = floor(coord);
    vec2 f = coord - base;
    int x0 = int(base.x), y0 = int(base.y);
    int x1 = x0 + 1;
    x0 = x0 < 0 ? x0 + w : x0;
    x1 = x1 >= w ? x1 - w : x1;
    int row0 = place.x + clamp(y0, 0, h - 1) * w, row1 = place.x + clamp(y0 + 1, 0, h - 1) * w;
    vec3 top = mix(texelFetch(environmentTexels, row0 + x0).rgb, texelFetch(environmentTexels, row0 + x1).rgb, f.x);
    vec3 bottom = mix(texelFetch(environmentTexels, row1 + x0).rgb, texelFetch(environmentTexels, row1 + x1).rgb, f.x);
    return mix(top, bottom, f.y);
}

// The ladder along unit direction d at a fractional level, two levels
// blended (environment.h, sampleEnvironment).
vec3 sampleEnvironment(vec3 d, float level) {
    level = clamp(level, 0.0, float(ILLUM_ENVIRONMENT_LEVELS - 1));
    int lower = min(int(floor(level)), ILLUM_ENVIRONMENT_LEVELS - 2);
    vec2 uv = equirectCoordinates(d);
    return mix(sampleLevel(lower, uv), sampleLevel(lower + 1, uv), level - float(lower));
}

// The radiance L(d) itself: the ladder's last level (Whitted's rays that meet nothing).
vec3 environmentRadiance(vec3 d) { return sampleLevel(ILLUM_ENVIRONMENT_LEVELS - 1, equirectCoordinates(d)); }

// E(N), never negative. Frame::irradiance holds the coefficients already
// times their harmonics' constants (EnvironmentBuffers::describe), so that
// each pixel's nine terms are a product and an add each.
vec3 environmentIrradiance(vec3 N) {
    vec3 E = frame.irradiance[0].rgb + N.y * frame.irradiance[1].rgb + N.z * frame.irradiance[2].rgb +
             N.x * frame.irradiance[3].rgb + (N.x * N.y) * frame.irradiance[4].rgb +
             (N.y * N.z) * frame.irradiance[5].rgb + (3.0 * N.z * N.z - 1.0) * frame.irradiance[6].rgb +
             (N.x * N.z) * frame.irradiance[7].rgb + (N.x * N.x - N.y * N.y) * frame.irradiance[8].rgb;
    return max(E, vec3(0.0));
}

// environment.h's lobeLevel and specularEnergy.
float lobeLevel(float exponent) {
    if (exponent < 1.0) return max(exponent, 0.0);
    if (exponent <= 1024.0) return 1.0 + log2(exponent) / 2.0;
    return 7.0 - 1024.0 / exponent;
}

// The model's specular sum over the environment at a point of normal N
// seen along V (toward the eye), for the frame's specular term.
vec3 environmentSpecular(vec3 N, vec3 V, float ns) {
    vec3 R = 2.0 * dot(N, V) * N - V;
    bool phong = SPECULAR == ILLUM_SPECULAR_PHONG;
    float energy = phong ? 2.0 / (ns + 1.0) : 8.0 * (1.0 - exp2(-(ns + 2.0) / 2.0)) / (ns + 2.0);
    return energy * sampleEnvironment(R, lobeLevel(phong ? ns : ns / 4.0));
}

// The ambient light at a normal: E(N) with an environment, else the scene's I_a.
vec3 ambientLight(vec3 N) { return ENVIRONMENT ? environmentIrradiance(N) : frame.ambient.rgb; }

// The environment's specular sum added to the lights' (none without one).
void addEnvironmentSpecular(inout LightSums sums, vec3 N, vec3 V, float ns) {
    if (ENVIRONMENT) sums.specular += environmentSpecular(N, V, ns);
}

// What a pixel whose ray meets nothing shows: the environment at the
// background's level, a whole one (Frame::environment), or the scene's colour.
vec3 backgroundAlong(vec3 d) {
    if (!ENVIRONMENT || frame.environment.x == 0.0) return frame.background.rgb;
    return sampleLevel(int(frame.environment.y), equirectCoordinates(d));
}

#endif
