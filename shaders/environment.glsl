// Light from the surroundings (docs/design.md, "Environment light"): E(N)
// from nine spherical-harmonic coefficients, and the prefiltered ladder
// sampled bilinearly, two levels blended. src/model/environment.cpp is the
// same in C++ (double precision), reading the same floats. Needs the
// specialization constants ENVIRONMENT and SPECULAR, and bindings.glsl.
#ifndef ILLUM_ENVIRONMENT_GLSL
#define ILLUM_ENVIRONMENT_GLSL

#include "whole_numbers.glsl"

const float kPi = 3.14159265358979;

// The frame's environment values (Frame::irradiance, Frame::environment),
// which readEnvironmentFrame() copies here at the top of main(). Read where
// they are used, inside the shading's branches, lavapipe 22.3 loaded each
// per lane, a gather for every one of E's 27 numbers (docs/design.md,
// "Environment light").
struct EnvironmentFrame {
    vec3 irradiance[9];
    vec4 settings;
    int mapWidth;  // the ladder's last level's, settings.z
};
EnvironmentFrame environmentFrame;

void readEnvironmentFrame() {
    if (!ENVIRONMENT) return;
    for (int i = 0; i < 9; ++i) environmentFrame.irradiance[i] = frame.irradiance[i].rgb;
    environmentFrame.settings = frame.environment;
    environmentFrame.mapWidth = wholeToInt(frame.environment.z);
}

// Where level k of the ladder lies in ILLUM_BINDING_ENVIRONMENT: (first
// texel, width); its height is half. Each level but the last has a slot of
// its own (ILLUM_ENVIRONMENT_SLOT) and a fixed width, a power of 2, whose
// log2 a 4-bit field of log2Widths holds; the last's width is the map's
// (Frame::environment.z). Levels packed end to end cost lavapipe a chain of
// selects to place, and a table in the frame uniform indexed per lane a
// gather for each use.
ivec2 levelPlace(int k) {
    const int log2Widths = findLSB(ILLUM_ENVIRONMENT_WIDTH_0) | findLSB(ILLUM_ENVIRONMENT_WIDTH_1) << 4 |
                           findLSB(ILLUM_ENVIRONMENT_WIDTH_2) << 8 | findLSB(ILLUM_ENVIRONMENT_WIDTH_3) << 12 |
                           findLSB(ILLUM_ENVIRONMENT_WIDTH_4) << 16 | findLSB(ILLUM_ENVIRONMENT_WIDTH_5) << 20 |
                           findLSB(ILLUM_ENVIRONMENT_WIDTH_6) << 24;
    int width = k == ILLUM_ENVIRONMENT_LEVELS - 1 ? environmentFrame.mapWidth : 1 << ((log2Widths >> (4 * k)) & 15);
    return ivec2(k * ILLUM_ENVIRONMENT_SLOT, width);
}

// Where unit direction d falls on the equirectangular levels (environment.h,
// equirectCoordinates). The polar angle by atan: lavapipe's acos is coarse
// enough to move a sharp level's sample visibly. Times 1 / pi, as a
// division by pi stays a division on lavapipe.
vec2 equirectCoordinates(vec3 d) {
    const float inversePi = 1.0 / kPi;
    return vec2(0.5 + atan(d.x, -d.z) * (0.5 * inversePi), atan(length(d.xz), d.y) * inversePi);
}

// Level k bilinearly at uv: x wraps around, y clamps at the poles. uv is in
// [0, 1], so a tap is at most one texel off either edge, and a select wraps
// it where % would cost lavapipe an integer division per lane.
vec3 sampleLevel(int k, vec2 uv) {
    ivec2 place = levelPlace(k);
    int w = place.y, h = place.y / 2;
    vec2 coord = uv * vec2(w, h) - 0.5;
    vec2 base = floor(coord);
    vec2 f = coord - base;
    int x0 = wholeToInt(base.x), y0 = wholeToInt(base.y);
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
    int lower = min(wholeToInt(floor(level)), ILLUM_ENVIRONMENT_LEVELS - 2);
    vec2 uv = equirectCoordinates(d);
    return mix(sampleLevel(lower, uv), sampleLevel(lower + 1, uv), level - float(lower));
}

// The radiance L(d) itself: the ladder's last level (Whitted's rays that meet nothing).
vec3 environmentRadiance(vec3 d) { return sampleLevel(ILLUM_ENVIRONMENT_LEVELS - 1, equirectCoordinates(d)); }

// E(N), never negative. Frame::irradiance holds the coefficients already
// times their harmonics' constants (EnvironmentBuffers::describe), so that
// each pixel's nine terms are a product and an add each.
vec3 environmentIrradiance(vec3 N) {
    vec3 c[9] = environmentFrame.irradiance;
    vec3 E = c[0] + N.y * c[1] + N.z * c[2] + N.x * c[3] + (N.x * N.y) * c[4] + (N.y * N.z) * c[5] +
             (3.0 * N.z * N.z - 1.0) * c[6] + (N.x * N.z) * c[7] + (N.x * N.x - N.y * N.y) * c[8];
    return max(E, vec3(0.0));
}

// environment.h's lobeLevel and specularEnergy.
float lobeLevel(float exponent) {
    if (exponent < 1.0) return max(exponent, 0.0);
    if (exponent <= 1024.0) return 1.0 + log2(exponent) / 2.0;
    return 7.0 - 1024.0 / exponent;
}

// One read of the ladder: along `direction` at a fractional `level`, times
// `weight` (0: nothing to add). The shading pass makes one per pixel, for
// Phong's specular term or for the background: Mesa 22.3 runs every side of
// a branch, so each place that samples the ladder cost every pixel
// (docs/design.md, "Environment light").
struct EnvironmentLookup {
    vec3 direction;
    float level;
    vec3 weight;
};

const EnvironmentLookup kNoEnvironmentLookup = EnvironmentLookup(vec3(0.0, 0.0, 1.0), 0.0, vec3(0.0));

vec3 lookUp(EnvironmentLookup look) { return look.weight * sampleEnvironment(look.direction, look.level); }

// The model's specular sum over the environment at a point of normal N
// seen along V (toward the eye), for the frame's specular term: the lobe's
// energy times the ladder at its level around the reflection vector.
EnvironmentLookup specularLookup(vec3 N, vec3 V, float ns) {
    vec3 R = 2.0 * dot(N, V) * N - V;
    bool phong = SPECULAR == ILLUM_SPECULAR_PHONG;
    float energy = phong ? 2.0 / (ns + 1.0) : 8.0 * (1.0 - exp2(-(ns + 2.0) / 2.0)) / (ns + 2.0);
    return EnvironmentLookup(R, lobeLevel(phong ? ns : ns / 4.0), vec3(energy));
}

// The ambient light at a normal: E(N) with an environment, else the scene's I_a.
vec3 ambientLight(vec3 N) { return ENVIRONMENT ? environmentIrradiance(N) : frame.ambient.rgb; }

// The environment's specular sum added to the lights' (none without one).
void addEnvironmentSpecular(inout LightSums sums, vec3 N, vec3 V, float ns) {
    if (ENVIRONMENT) sums.specular += lookUp(specularLookup(N, V, ns));
}

// True where a pixel whose ray meets nothing shows the environment, else the
// scene's background colour.
bool backgroundShowsEnvironment() { return ENVIRONMENT && environmentFrame.settings.x != 0.0; }

// The environment such a pixel shows along d: the background's level, a whole one (Frame::environment).
EnvironmentLookup backgroundLookup(vec3 d) { return EnvironmentLookup(d, environmentFrame.settings.y, vec3(1.0)); }

#endif
