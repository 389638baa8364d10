#include "image_output.h"

#include <stb_image_write.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "errors.h"

namespace illum {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    auto* bytes = static_cast<unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
    std::string temporary = path + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw Error(path + ": cannot be written (" + std::strerror(errno) + ")");
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        out.flush();
        if (!out) {
            out.close();
            std::remove(temporary.c_str());
            throw Error(path + ": write failed (disk full?)");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::string why = std::strerror(errno);
        std::remove(temporary.c_str());
        throw Error(path + ": cannot be written (" + why + ")");
    }
}

void writePng(const std::string& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba8) {
    std::vector<unsigned char> bytes;
    if (!stbi_write_png_to_func(appendBytes, &bytes, int(width), int(height), 4, rgba8.data(), int(width * 4)))
        throw Error(path + ": PNG encoding failed");
    writeFileAtomically(path, bytes);
}

bool isSupportedImagePath(const std::string& path) {
    std::string ext = lowerExtension(path);
    return ext == ".png" || ext == ".pfm";
}

void writeTextFile(const std::string& path, const std::string& text) {
    writeFileAtomically(path, std::vector<uint8_t>(text.begin(), text.end()));
}

void writeImage(const std::string& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                Encoding encoding, const Tone& tone) {
    std::string ext = lowerExtension(path);
    std::vector<unsigned char> bytes;
    size_t pixels = size_t(width) * height;
    if (ext == ".png") {
        std::vector<uint8_t> rgba8(pixels * 4);
        for (size_t i = 0; i < pixels; ++i) {
            const float* p = &rgba[4 * i];
            const glm::dvec3 shown = toneMapped({p[0], p[1], p[2]}, tone);
            for (int c = 0; c < 3; ++c) rgba8[4 * i + c] = encodeChannel(float(shown[c]), encoding);
            rgba8[4 * i + 3] = 255;
        }
        writePng(path, width, height, rgba8);
        return;
    } else if (ext == ".pfm") {
        std::string header = "PF\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
        bytes.assign(header.begin(), header.end());
        bytes.reserve(header.size() + pixels * 12);
        for (uint32_t row = height; row-- > 0;) {  // PFM stores the bottom row first
            for (uint32_t x = 0; x < width; ++x) {
                const float* p = &rgba[(size_t(row) * width + x) * 4];
                const auto* b = reinterpret_cast<const unsigned char*>(p);
                bytes.insert(bytes.end(), b, b + 12);  // little-endian, as the -1.0 scale says
            }
        }
    } else {
        throw Error(path + ": unknown image type (use .png or .pfm)");
    }
    writeFileAtomically(path, bytes);
}

bool readPfm(const std::string& path, uint32_t& width, uint32_t& height, std::vector<float>& rgb) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    double scale;
    if (!(in >> magic >> width >> height >> scale) || magic != "PF" || scale >= 0) return false;
    in.get();  // the single whitespace after the scale
    std::vector<float> bottomUp(size_t(width) * height * 3);
    if (!in.read(reinterpret_cast<char*>(bottomUp.data()), std::streamsize(bottomUp.size() * 4))) return false;
    rgb.resize(bottomUp.size());
    for (uint32_t row = 0; row < height; ++row)
        std::memcpy(&rgb[size_t(row) * width * 3], &bottomUp[size_t(height - 1 - row) * width * 3], size_t(width) * 12);
    return true;
}

std::vector<float> boxDownsample(const std::vector<float>& rgba, uint32_t width, uint32_t height, uint32_t factor) {
    uint32_t w = width / factor, h = height / factor;
    std::vector<float> out(size_t(w) * h * 4, 0.0f);
    const float weight = 1.0f / float(factor * factor);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) {
                double sum = 0.0;
                for (uint32_t dy = 0; dy < factor; ++dy)
                    for (uint32_t dx = 0; dx < factor; ++dx)
                        sum += rgba[((size_t(y) * factor + dy) * width + size_t(x) * factor + dx) * 4 + size_t(k)];
                out[(size_t(y) * w + x) * 4 + size_t(k)] = float(sum * weight);
            }
    return out;
}

}  // namespace illum
