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

}  // namespace illum
