#include "colour_encoding.h"

#include <algorithm>
#include <cmath>

namespace illum {

uint8_t encodeChannel(float linear, Encoding encoding) {
    double c = std::clamp(double(linear), 0.0, 1.0);
    if (std::isnan(linear)) c = 0.0;
    if (encoding == Encoding::Srgb) c = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return uint8_t(std::lround(c * 255.0));
}

glm::dvec3 khronosPbrNeutral(glm::dvec3 c) {
    for (int i = 0; i < 3; ++i)
        if (!(c[i] > 0.0)) c[i] = 0.0;
    // The names of the specification (KhronosGroup/ToneMapping, PBR_Neutral).
    const double f90 = 0.04, ks = 0.8 - f90, kd = 0.15;
    const double x = std::min({c.r, c.g, c.b});
    const double f = x <= 2.0 * f90 ? x - x * x / (4.0 * f90) : f90;
    c -= f;
    const double p = std::max({c.r, c.g, c.b});
    if (p <= ks) return c;
    const double pn = 1.0 - (1.0 - ks) * (1.0 - ks) / (p + 1.0 - 2.0 * ks);
    const double g = 1.0 / (kd * (p - pn) + 1.0);
    return c * (pn / p) * g + glm::dvec3(pn) * (1.0 - g);
}

glm::dvec3 toneMapped(glm::dvec3 linear, const Tone& tone) {
    glm::dvec3 exposed = linear * std::exp2(tone.exposure);
    return tone.map == ToneMap::Neutral ? khronosPbrNeutral(exposed) : exposed;
}

}  // namespace illum
