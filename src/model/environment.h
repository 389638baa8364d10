// Light from the surroundings (docs/design.md, "Environment light"): an
// equirectangular map of radiance L(w), and what the model reads of it,
// made once per scene. The irradiance E(N) as nine spherical-harmonic
// coefficients, and the map prefiltered with Phong's normalised lobe at a
// ladder of exponents, for the specular term and the background. The GPU
// reads the same floats (shaders/environment.glsl); the CPU reference
// samples them here the same way, in double precision.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace illum {

// Radiance over the sphere of directions, equirectangular: column x at
// azimuth 2 pi ((x + 0.5) / width - 0.5) about +y, 0 looking down -z (glTF's
// front); row y at polar angle pi (y + 0.5) / height from +y, row 0 at the top.
struct EquirectMap {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<glm::vec3> texels;  // rows top to bottom
};

// Where a unit direction falls on an equirectangular map: u in [0, 1) around, v in [0, 1] down.
glm::dvec2 equirectCoordinates(const glm::dvec3& direction);
// The unit direction at the centre of texel (x, y) of a width x height map.
glm::dvec3 equirectDirection(uint32_t x, uint32_t y, uint32_t width, uint32_t height);

// The prefiltered ladder: level 0 is Phong's lobe of exponent 0 (the
// hemisphere around the direction), level k of 1..6 the lobe of exponent
// 4^(k-1), and the last the map itself (at most kSharpestWidth wide).
inline constexpr int kEnvironmentLevels = 8;
inline constexpr uint32_t kSharpestWidth = 512;
double levelExponent(int level);  // +infinity for the last
// A prefiltered level's width, and that of the chain's level it is filtered
// from (the last level's is the map's own).
uint32_t levelWidth(int level);

struct EnvironmentLevel {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec4> texels;  // rgb radiance (w unused), rows top to bottom, as the GPU reads them
};

struct Environment {
    std::string name;  // "room", or the .hdr's path
    // E(N) = sum_i irradiance[i] Y_i(N): the map's projection on the nine
    // real spherical harmonics, convolved with max(0, N.w) and divided by
    // pi, so that a constant map of radiance c gives E = c.
    std::array<glm::vec3, 9> irradiance{};
    std::array<EnvironmentLevel, kEnvironmentLevels> levels;
};

// Builds the coefficients and the ladder from `map` (which may be of any
// size: the ladder's levels are box-filtered down from it).
std::shared_ptr<const Environment> prefilterEnvironment(std::string name, const EquirectMap& map);

// The nine real spherical harmonics at a unit direction, in the order of
// Environment::irradiance: each a constant (kHarmonicScales) times 1, y,
// z, x, xy, yz, 3z^2 - 1, xz, x^2 - y^2.
inline constexpr std::array<double, 9> kHarmonicScales = {0.282095, 0.488603, 0.488603, 0.488603, 1.092548,
                                                          1.092548, 0.315392, 1.092548, 0.546274};
std::array<double, 9> sphericalHarmonics(const glm::dvec3& d);

// E(N), never negative (nine coefficients can ring below 0 around a small bright source).
glm::dvec3 environmentIrradiance(const Environment& environment, const glm::dvec3& N);

// The ladder bilinearly sampled at a direction (u wrapping, v clamped), at a
// fractional level: two levels blended, as the shaders do.
glm::dvec3 sampleEnvironment(const Environment& environment, const glm::dvec3& direction, double level);

// The level the background shows at a blur from 0 (sharp: the map
// itself) to 1 (level 0), in the ladder's whole steps.
int backgroundLevel(double blur);

// Where the lobe of a Phong exponent e falls on the ladder: e itself below
// 1 (between levels 0 and 1), 1 + log4(e) up to 1024, and from there
// 7 - 1024 / e toward the map itself.
double lobeLevel(double exponent);

// The model's specular sum over the environment, as if each direction were
// a light of radiance L(w) dw (docs/design.md, "Environment light"):
// (1 / pi) integral L(w) s(w) dw, with s the specular term's (V.R)^ns or
// (N.H)^ns. It is the lobe's energy times the map prefiltered with it around
// R, the mirror direction of V: Phong's lobe is (R.w)^ns, Blinn's is taken
// as Phong's of ns / 4.
double specularEnergy(double ns, bool phongTerm);
double specularLobeExponent(double ns, bool phongTerm);
glm::dvec3 environmentSpecular(const Environment& environment, const glm::dvec3& R, double ns, bool phongTerm);

}  // namespace illum
