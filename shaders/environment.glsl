// Light from the surroundings (docs/design.md, "Environment light"): E(N)
// from nine spherical-harmonic coefficients, and the prefiltered ladder
// sampled bilinearly, two levels blended. src/model/environment.cpp is the
// same in C++ (double precision), reading the same floats. Needs the
// specialization constants ENVIRONMENT and SPECULAR, and bindings.glsl.
#ifndef ILLUM_ENVIRONMENT_GLSL
#define ILLUM_ENVIRONMENT_GLSL

const float kPi = 3.14159265358979;

// Texel (x, y) of a level (Frame::environmentLevels): x wraps around, y clamps at the poles.
vec3 environmentTexel(uvec4 level, int x, int y) {
    int w = int(level.y), h = int(level.z);
    x = ((x % w) + w) % w;
    y = clamp(y, 0, h - 1);
    return texelFetch(environmentTexels, int(level.x) + y * w + x).rgb;
}

vec3 sampleEnvironmentLevel(uvec4 level, vec2 uv) {
    vec2 coord = uv * vec2(level.yz) - 0.5;
    vec2 base = floor(coord);
    vec2 f = coord - base;
    int x = int(base.x), y = int(base.y);
    vec3 top = mix(environmentTexel(level, x, y), environmentTexel(level, x + 1, y), f.x);
    vec3 bottom = mix(environmentTexel(level, x, y + 1), environmentTexel(level, x + 1, y + 1), f.x);
    return mix(top, bottom, f.y);
}

// The ladder along unit direction d at a fractional level (environment.h, sampleEnvironment).
vec3 sampleEnvironment(vec3 d, float level) {
    level = clamp(level, 0.0, float(ILLUM_ENVIRONMENT_LEVELS - 1));
    int lower = min(int(floor(level)), ILLUM_ENVIRONMENT_LEVELS - 2);
    vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * kPi), atan(length(d.xz), d.y) / kPi);
    return mix(sampleEnvironmentLevel(frame.environmentLevels[lower], uv),
               sampleEnvironmentLevel(frame.environmentLevels[lower + 1], uv), level - float(lower));
}

// The radiance L(d) itself: the ladder's last level (Whitted's rays that meet nothing).
vec3 environmentRadiance(vec3 d) { return sampleEnvironment(d, float(ILLUM_ENVIRONMENT_LEVELS - 1)); }

// E(N), never negative.
vec3 environmentIrradiance(vec3 N) {
    float Y[9] = float[9](0.282095, 0.488603 * N.y, 0.488603 * N.z, 0.488603 * N.x, 1.092548 * N.x * N.y,
                          1.092548 * N.y * N.z, 0.315392 * (3.0 * N.z * N.z - 1.0), 1.092548 * N.x * N.z,
                          0.546274 * (N.x * N.x - N.y * N.y));
    vec3 E = vec3(0.0);
    for (int i = 0; i < 9; ++i) E += Y[i] * frame.irradiance[i].rgb;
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
// background's blur (Frame::environment), or the scene's colour.
vec3 backgroundAlong(vec3 d) {
    if (!ENVIRONMENT || frame.environment.x == 0.0) return frame.background.rgb;
    return sampleEnvironment(d, frame.environment.y);
}

#endif
