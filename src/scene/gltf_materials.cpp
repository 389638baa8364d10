// glTF's materials: metallic-roughness, unlit, emissive strength, alpha
// modes, and each texture's sampler, KHR_texture_transform and image.
#include <stb_image.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gltf_reading.h"
#include "parallel_for.h"
#include "startup_phases.h"

namespace illum::gltf {
namespace {

class MaterialReader : public FileReader {
public:
    using FileReader::FileReader;

    Materials read() {
        Materials out;
        for (size_t i = 0; i < gltf_.materials.size(); ++i) out.materials.push_back(readMaterial(int(i)));
        decodeImages();
        out.textures = std::move(textures_);
        return out;
    }

private:
    // glTF's sampler: wrapS and wrapT, magFilter and minFilter. No sampler:
    // REPEAT, bilinear, and trilinear between mip levels.
    void readSampler(int index, TextureSlot& slot, const std::string& what) const {
        if (index == -1) return;
        checkIndex(index, gltf_.samplers, what + " sampler");
        const tinygltf::Sampler& sampler = gltf_.samplers[size_t(index)];
        auto wrap = [&](int mode) {
            switch (mode) {
                case TINYGLTF_TEXTURE_WRAP_REPEAT: return Wrap::Repeat;
                case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
                case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
                default: fail(path_, "sampler " + std::to_string(index) + " has an unknown wrap mode " + std::to_string(mode));
            }
        };
        slot.wrapU = wrap(sampler.wrapS);
        slot.wrapV = wrap(sampler.wrapT);
        if (sampler.magFilter != -1 && sampler.magFilter != TINYGLTF_TEXTURE_FILTER_NEAREST &&
            sampler.magFilter != TINYGLTF_TEXTURE_FILTER_LINEAR)
            fail(path_, "sampler " + std::to_string(index) + " has an unknown magFilter " + std::to_string(sampler.magFilter));
        slot.magnifyNearest = sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
        switch (sampler.minFilter) {
            case -1:  // undefined: trilinear, as the sample viewer does
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST: slot.minifyNearest = true, slot.mipmaps = MipFilter::None; break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR: slot.mipmaps = MipFilter::None; break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: slot.minifyNearest = true, slot.mipmaps = MipFilter::Nearest; break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: slot.mipmaps = MipFilter::Nearest; break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: slot.minifyNearest = true; break;
            default: fail(path_, "sampler " + std::to_string(index) + " has an unknown minFilter " + std::to_string(sampler.minFilter));
        }
    }

    // KHR_texture_transform's offset, rotation and scale as one matrix
    // (translation * rotation * scale), and its texCoord override.
    TextureSlot readTextureSlot(int texture, int texCoord, const tinygltf::ExtensionMap& extensions, const std::string& what) {
        TextureSlot slot;
        slot.index = textureFor(texture);
        slot.texCoord = texCoord;
        readSampler(gltf_.textures[size_t(texture)].sampler, slot, what);
        if (auto ext = extensions.find("KHR_texture_transform"); ext != extensions.end()) {
            const tinygltf::Value& t = ext->second;
            auto number = [&](const tinygltf::Value& v) {
                if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()))
                    fail(path_, what + " has a KHR_texture_transform value that is not a finite number");
                return v.GetNumberAsDouble();
            };
            auto pair = [&](const char* key, double fallback) {
                if (!t.Has(key)) return glm::dvec2(fallback);
                const tinygltf::Value& v = t.Get(key);
                if (!v.IsArray() || v.ArrayLen() != 2) fail(path_, what + " has a KHR_texture_transform " + key + " that is not two numbers");
                return glm::dvec2(number(v.Get(0)), number(v.Get(1)));
            };
            glm::dvec2 offset = pair("offset", 0.0), scale = pair("scale", 1.0);
            double rotation = t.Has("rotation") ? number(t.Get("rotation")) : 0.0;
            double c = std::cos(rotation), s = std::sin(rotation);
            // Columns: uv' = (c su u + s sv v + ox, -s su u + c sv v + oy).
            slot.transform = glm::mat3x2(glm::vec2(c * scale.x, -s * scale.x), glm::vec2(s * scale.y, c * scale.y),
                                         glm::vec2(offset));
            if (t.Has("texCoord")) {
                double set = number(t.Get("texCoord"));
                slot.texCoord = set == 0.0 ? 0 : set == 1.0 ? 1 : -1;
            }
        }
        if (slot.texCoord != 0 && slot.texCoord != 1)
            fail(path_, what + " reads a TEXCOORD set other than 0 and 1, which illum does not read");
        return slot;
    }

    // An extension's number `key`, where the material has it; a value that is
    // there but no number is refused.
    const tinygltf::Value* extensionNumber(const tinygltf::Material& m, const char* extension, const char* key,
                                           const std::string& name) const {
        auto ext = m.extensions.find(extension);
        if (ext == m.extensions.end() || !ext->second.Has(key)) return nullptr;
        const tinygltf::Value& v = ext->second.Get(key);
        if (!v.IsNumber()) fail(path_, name + " has a " + extension + " " + key + " that is not a number");
        return &v;
    }

    Material readMaterial(int index) {
        const tinygltf::Material& m = gltf_.materials[size_t(index)];
        const auto& pbr = m.pbrMetallicRoughness;
        std::string name = "material " + std::to_string(index);
        Material out;
        out.kind = MaterialKind::MetallicRoughness;
        if (pbr.baseColorFactor.size() >= 3)
            out.baseColor = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
        if (!std::isfinite(out.baseColor.r + out.baseColor.g + out.baseColor.b)) fail(path_, name + " has a non-finite colour");
        out.baseColor = glm::clamp(out.baseColor, 0.0f, 1.0f);
        auto unit = [&](double v, const char* what) {
            if (!std::isfinite(v)) fail(path_, name + " has a non-finite " + what);
            return float(std::clamp(v, 0.0, 1.0));
        };
        out.metallic = unit(pbr.metallicFactor, "metallicFactor");
        out.roughness = unit(pbr.roughnessFactor, "roughnessFactor");
        double strength = 1.0;
        if (auto ext = m.extensions.find("KHR_materials_emissive_strength"); ext != m.extensions.end() &&
                                                                             ext->second.Has("emissiveStrength")) {
            const tinygltf::Value& v = ext->second.Get("emissiveStrength");
            strength = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
            if (!(strength >= 0.0) || !std::isfinite(strength)) fail(path_, name + " has an invalid emissiveStrength");
        }
        if (m.emissiveFactor.size() == 3) {
            glm::dvec3 emissive(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
            out.emission = glm::vec3(glm::clamp(emissive, 0.0, 1.0) * strength);
            if (!std::isfinite(out.emission.r + out.emission.g + out.emission.b)) fail(path_, name + " has a non-finite emission");
        }
        if (pbr.baseColorTexture.index >= 0)
            out.baseColorTexture = readTextureSlot(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                                   pbr.baseColorTexture.extensions, name + " baseColorTexture");
        if (m.emissiveTexture.index >= 0)
            out.emissionTexture = readTextureSlot(m.emissiveTexture.index, m.emissiveTexture.texCoord,
                                                  m.emissiveTexture.extensions, name + " emissiveTexture");
        if (pbr.metallicRoughnessTexture.index >= 0)
            out.metallicRoughnessTexture =
                readTextureSlot(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                pbr.metallicRoughnessTexture.extensions, name + " metallicRoughnessTexture");
        if (m.occlusionTexture.index >= 0) {
            out.occlusionTexture = readTextureSlot(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                                   m.occlusionTexture.extensions, name + " occlusionTexture");
            out.occlusionStrength = unit(m.occlusionTexture.strength, "occlusion strength");
        }
        if (m.normalTexture.index >= 0) {
            out.normalTexture = readTextureSlot(m.normalTexture.index, m.normalTexture.texCoord, m.normalTexture.extensions,
                                                name + " normalTexture");
            out.normalScale = float(m.normalTexture.scale);
            if (!std::isfinite(out.normalScale)) fail(path_, name + " has a non-finite normal scale");
        }
        if (m.extensions.count("KHR_materials_unlit")) out.kind = MaterialKind::Unlit;
        // Whitted's rays (docs/gltf.md, "Ray tracing"): the transmission
        // factor (its texture is not read) and the index of refraction.
        if (const tinygltf::Value* v = extensionNumber(m, "KHR_materials_transmission", "transmissionFactor", name))
            out.transmission = unit(v->GetNumberAsDouble(), "transmissionFactor");
        if (const tinygltf::Value* v = extensionNumber(m, "KHR_materials_ior", "ior", name)) {
            double ior = v->GetNumberAsDouble();
            // 0 is the extension's own stand-in for the default.
            if (!std::isfinite(ior) || (ior < 1.0 && ior != 0.0)) fail(path_, name + " has an ior below 1");
            if (ior >= 1.0) out.ior = float(std::min(ior, 1e6));
        }
        if (pbr.baseColorFactor.size() == 4) out.alpha = unit(pbr.baseColorFactor[3], "base colour alpha");
        if (m.alphaMode == "MASK") {
            out.alphaMode = AlphaMode::Mask;
            if (!(m.alphaCutoff >= 0.0) || !std::isfinite(m.alphaCutoff)) fail(path_, name + " has an invalid alphaCutoff");
            out.alphaCutoff = float(m.alphaCutoff);
        } else if (m.alphaMode == "BLEND") {
            out.alphaMode = AlphaMode::Blend;
        } else if (m.alphaMode != "OPAQUE" && !m.alphaMode.empty()) {
            fail(path_, name + " has the unknown alphaMode '" + m.alphaMode + "'");
        }
        out.doubleSided = m.doubleSided;
        return out;
    }

    // The slot of the image behind glTF texture `index`, checked here and
    // decoded with the others at the end (decodeImages), once.
    int textureFor(int index) {
        checkIndex(index, gltf_.textures, "texture");
        int source = gltf_.textures[size_t(index)].source;
        checkIndex(source, gltf_.images, "image");
        if (auto it = decoded_.find(source); it != decoded_.end()) return it->second;
        const tinygltf::Image& image = gltf_.images[size_t(source)];
        std::string name = "image " + std::to_string(source);
        const unsigned char* bytes = image.image.data();
        size_t size = image.image.size();
        if (image.bufferView >= 0) {
            checkIndex(image.bufferView, gltf_.bufferViews, name + " bufferView");
            const tinygltf::BufferView& bv = gltf_.bufferViews[size_t(image.bufferView)];
            bytes = gltf_.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset;  // range checked in checkBufferViews
            size = bv.byteLength;
        }
        if (size == 0 || size > size_t(std::numeric_limits<int>::max())) fail(path_, name + " is missing or empty");
        int w = 0, h = 0, channels = 0;
        if (!stbi_info_from_memory(bytes, int(size), &w, &h, &channels)) fail(path_, name + " is not an image illum can decode");
        if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide || uint64_t(w) * uint64_t(h) > kMaxImagePixels)
            fail(path_, name + " is " + std::to_string(w) + " x " + std::to_string(h) + ", over the limit of 64 Mpixels");
        images_.push_back({bytes, size, name});
        textures_.emplace_back();
        decoded_[source] = int(textures_.size()) - 1;
        return decoded_[source];
    }

    // Every image textureFor found, on worker threads (stb_image keeps its
    // failure reason per thread); a failure names the first image, in the
    // file's order, that could not be decoded.
    void decodeImages() {
        std::vector<std::string> failures(images_.size());
        PhaseTimer phase(path_ + ": " + std::to_string(images_.size()) + " images decoded, on worker threads");
        parallelFor(images_.size(), [&](size_t i) {
            int w = 0, h = 0, channels = 0;
            unsigned char* pixels = stbi_load_from_memory(images_[i].bytes, int(images_[i].size), &w, &h, &channels, 4);
            if (!pixels) {
                failures[i] = images_[i].name + " could not be decoded: " + stbi_failure_reason();
                return;
            }
            Texture& texture = textures_[i];
            texture.width = uint32_t(w);
            texture.height = uint32_t(h);
            texture.texels.resize(size_t(w) * size_t(h));
            std::memcpy(texture.texels.data(), pixels, texture.texels.size() * 4);
            stbi_image_free(pixels);
        });
        for (const std::string& failure : failures)
            if (!failure.empty()) fail(path_, failure);
    }

    struct EncodedImage {
        const unsigned char* bytes;  // in the file's buffers, which outlive the reader
        size_t size;
        std::string name;
    };
    std::vector<EncodedImage> images_;  // textures_[i]'s, until decodeImages
    std::vector<Texture> textures_;
    std::map<int, int> decoded_;
};

}  // namespace

Materials readMaterials(const FileReader& file) { return MaterialReader(file.path_, file.gltf_).read(); }

}  // namespace illum::gltf
