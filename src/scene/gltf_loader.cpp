#include "gltf_loader.h"

#include <nlohmann/json.hpp>
#include <stb_image.h>
#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "errors.h"
#include "input_file.h"
#include "json_depth.h"
#include "scene_checks.h"
#include "tinygltf_compat.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kMaxFileBytes = 512ull << 20;      // any file a model reads
constexpr uint64_t kMaxImagePixels = 64ull << 20;     // 8192 x 8192
constexpr int kMaxImageSide = 16384;
constexpr size_t kMaxNodeDepth = 1024;
constexpr uint64_t kMaxVertices = kMaxSceneVertices;  // so a model always fits a scene

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
    throw Error(path + ": " + problem);
}

uint32_t le32(const unsigned char* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (uint32_t(p[3]) << 24); }

// The GLB container, checked before tinygltf reads it (it over-reads a BIN
// chunk that runs up to 8 bytes past the end). Returns the JSON chunk.
std::string checkGlb(const std::string& path, const std::vector<unsigned char>& bytes) {
    if (bytes.size() < 12 || std::memcmp(bytes.data(), "glTF", 4) != 0) fail(path, "not a GLB file (bad magic)");
    if (le32(&bytes[4]) != 2) fail(path, "GLB version " + std::to_string(le32(&bytes[4])) + " (only 2 is read)");
    uint64_t total = le32(&bytes[8]);
    if (total > bytes.size()) fail(path, "truncated GLB (header says " + std::to_string(total) + " bytes, file has " + std::to_string(bytes.size()) + ")");
    uint64_t offset = 12;
    std::string json;
    for (int chunk = 0; offset < total; ++chunk) {
        if (offset + 8 > total) fail(path, "truncated GLB chunk header");
        uint64_t length = le32(&bytes[offset]);
        uint32_t type = le32(&bytes[offset + 4]);
        if (offset + 8 + length > total) fail(path, "truncated GLB chunk (runs past the end of the file)");
        if (chunk == 0) {
            if (type != 0x4E4F534Au) fail(path, "GLB does not start with a JSON chunk");
            json.assign(reinterpret_cast<const char*>(&bytes[offset + 8]), length);
        }
        offset += 8 + length;
    }
    if (json.empty()) fail(path, "GLB has no JSON chunk");
    return json;
}

// A buffer of byteLength 0 makes tinygltf throw std::out_of_range.
void checkBufferLengths(const std::string& path, const std::string& json) {
    nlohmann::json doc = nlohmann::json::parse(json, nullptr, false);
    if (doc.is_discarded()) fail(path, "malformed JSON");
    if (!doc.is_object()) fail(path, "JSON is not an object");
    if (!doc.contains("buffers")) return;
    const auto& buffers = doc["buffers"];
    if (!buffers.is_array()) fail(path, "'buffers' is not an array");
    for (size_t i = 0; i < buffers.size(); ++i) {
        const auto& length = buffers[i].is_object() ? buffers[i].value("byteLength", nlohmann::json()) : nlohmann::json();
        if (!length.is_number() || !(length.get<double>() >= 1.0))
            fail(path, "buffers[" + std::to_string(i) + "].byteLength must be >= 1");
    }
}

// Integer component types, for the attribute rules (Reader::ElementRule).
const std::vector<int> kSignedInts = {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT};
const std::vector<int> kUnsignedSmallInts = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
const std::vector<int> kAllSmallInts = {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                        TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};

// Extensions illum reads (a file may require them), and optional ones it
// does not note as ignored: they change nothing a Phong renderer shows.
const std::set<std::string> kReadExtensions = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                               "KHR_materials_unlit", "KHR_texture_transform", "KHR_mesh_quantization"};
const std::set<std::string> kIgnoredExtensions = {};

struct FileAccess {
    fs::path root;  // canonical folder of the model
};

bool insideRoot(const FileAccess& access, const std::string& file, fs::path* resolved) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::path(file), ec);
    if (ec) return false;
    auto [rootEnd, _] = std::mismatch(access.root.begin(), access.root.end(), p.begin(), p.end());
    if (rootEnd != access.root.end()) return false;
    if (resolved) *resolved = p;
    return fs::is_regular_file(p, ec);
}

// Says whether the file is there at all: readWholeFile then refuses one
// outside the model's folder with a message that says so.
bool fileExists(const std::string& file, void*) {
    std::error_code ec;
    return fs::is_regular_file(file, ec);
}

std::string expandFilePath(const std::string& file, void*) { return file; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
    const FileAccess& access = *static_cast<FileAccess*>(user);
    fs::path resolved;
    if (!insideRoot(access, file, &resolved)) {
        if (err) *err += "'" + file + "' is missing or outside the model's folder; ";
        return false;
    }
    std::error_code ec;
    if (fs::file_size(resolved, ec) > kMaxFileBytes) {
        if (err) *err += "'" + file + "' is larger than 512 MiB; ";
        return false;
    }
    std::ifstream in(resolved, std::ios::binary);
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return bool(in) || in.eof();
}

// tinygltf 2.9 asks for a file's size before it reads it; the same confinement.
bool fileSize(size_t* size, std::string* err, const std::string& file, void* user) {
    const FileAccess& access = *static_cast<FileAccess*>(user);
    fs::path resolved;
    std::error_code ec;
    if (!insideRoot(access, file, &resolved) || (*size = size_t(fs::file_size(resolved, ec)), ec)) {
        if (err) *err += "'" + file + "' is missing or outside the model's folder; ";
        return false;
    }
    return true;
}

bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Keeps the encoded bytes for illum to decode after validation; an image in a
// buffer view is left alone here (tinygltf hands over an unchecked pointer).
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
    image->as_is = true;
    if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

// Validates a tinygltf model, then reads it into a Model.
class Reader {
public:
    Reader(const std::string& path, const tinygltf::Model& gltf, const GltfOptions& options)
        : path_(path), gltf_(gltf), options_(options) {}

    Model read() {
        for (const std::string& ext : gltf_.extensionsRequired)
            if (!kReadExtensions.count(ext)) fail(path_, "requires the unsupported extension " + ext);
        for (const std::string& ext : gltf_.extensionsUsed)
            if (!kReadExtensions.count(ext) && !kIgnoredExtensions.count(ext))
                notes_.push_back(path_ + ": ignores the optional extension " + ext);
        checkBufferViews();
        Model model;
        for (size_t i = 0; i < gltf_.materials.size(); ++i) model.materials.push_back(readMaterial(int(i)));
        if (std::any_of(model.materials.begin(), model.materials.end(),
                        [](const Material& m) { return m.alphaMode == AlphaMode::Blend; }))
            notes_.push_back(path_ + ": blended materials are drawn by stochastic transparency (docs/gltf.md, \"Alpha\"); "
                                     "--samples 16 smooths their grain");
        walkNodes(model);
        model.textures = std::move(textures_);
        model.notes = std::move(notes_);
        return model;
    }

private:
    template <typename T>
    void checkIndex(int index, const std::vector<T>& list, const std::string& what) const {
        if (index < 0 || size_t(index) >= list.size())
            fail(path_, what + " " + std::to_string(index) + " does not exist (" + std::to_string(list.size()) + " defined)");
    }

    void checkBufferViews() const {
        for (size_t i = 0; i < gltf_.bufferViews.size(); ++i) {
            const tinygltf::BufferView& view = gltf_.bufferViews[i];
            std::string name = "bufferViews[" + std::to_string(i) + "]";
            checkIndex(view.buffer, gltf_.buffers, name + ".buffer");
            uint64_t size = gltf_.buffers[size_t(view.buffer)].data.size();
            if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
                fail(path_, name + " runs past the end of its buffer");
        }
    }

    // A run of `count` elements of `element` bytes, `stride` apart, at
    // `byteOffset` in buffer view `view`, checked without overflow.
    const unsigned char* checkedRun(int view, uint64_t byteOffset, uint64_t count, size_t element, size_t stride,
                                    const std::string& name) const {
        checkIndex(view, gltf_.bufferViews, name + " bufferView");
        const tinygltf::BufferView& bv = gltf_.bufferViews[size_t(view)];
        // offset + stride * (count - 1) + element <= view length.
        uint64_t length = bv.byteLength;
        if (byteOffset > length || element > length - byteOffset || (count - 1) > (length - byteOffset - element) / stride)
            fail(path_, name + " runs past the end of its buffer view");
        return gltf_.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset + byteOffset;
    }

    // Which element and component types an attribute may have: floats, and the
    // integer component types read normalised (glTF's `normalized`) or as
    // they are. KHR_mesh_quantization's are among them.
    struct ElementRule {
        std::vector<int> types;
        bool floats;
        std::vector<int> normalized;
        std::vector<int> plain;
    };

    static double component(const unsigned char* p, int componentType, bool normalized) {
        switch (componentType) {
            case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(v / 127.0, -1.0) : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
            case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0, -1.0) : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0 : v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
            default: { float v; std::memcpy(&v, p, 4); return v; }
        }
    }

    // Accessor `index`, checked and decoded: `count` elements of `components`
    // numbers each, as T (float for attributes, uint32_t for indices), with
    // its sparse substitutions applied (an accessor without a buffer view is
    // zeros, as glTF says). At most `maxCount` elements, so that a small file
    // of sparse zeros cannot ask for more memory than a scene may have.
    template <typename T>
    struct Elements {
        size_t count = 0;
        size_t components = 0;
        std::vector<T> values;
        T at(size_t element, size_t k) const { return values[element * components + k]; }
    };

    template <typename T>
    Elements<T> readElements(int index, const std::string& what, const ElementRule& rule, uint64_t maxCount) const {
        checkIndex(index, gltf_.accessors, what + " accessor");
        const tinygltf::Accessor& a = gltf_.accessors[size_t(index)];
        std::string name = "accessors[" + std::to_string(index) + "] (" + what + ")";
        if (std::find(rule.types.begin(), rule.types.end(), a.type) == rule.types.end())
            fail(path_, name + " has the wrong element type");
        bool isFloat = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        const auto& ints = a.normalized ? rule.normalized : rule.plain;
        if (isFloat ? (!rule.floats || a.normalized)
                    : std::find(ints.begin(), ints.end(), a.componentType) == ints.end())
            fail(path_, name + " has the wrong component type");
        if (a.count == 0) fail(path_, name + " is empty");
        if (a.count > maxCount) fail(path_, name + " has too many elements");
        size_t componentSize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
        Elements<T> out;
        out.count = a.count;
        out.components = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
        out.values.assign(out.count * out.components, T(0));
        size_t element = componentSize * out.components;
        auto decode = [&](const unsigned char* p, size_t i) {
            for (size_t k = 0; k < out.components; ++k)
                out.values[i * out.components + k] = T(component(p + k * componentSize, a.componentType, a.normalized));
        };
        if (a.bufferView >= 0 || a.bufferView < -1) {
            checkIndex(a.bufferView, gltf_.bufferViews, name + " bufferView");
            const tinygltf::BufferView& bv = gltf_.bufferViews[size_t(a.bufferView)];
            size_t stride = bv.byteStride ? bv.byteStride : element;
            if (stride < element) fail(path_, name + ": byteStride is smaller than one element");
            const unsigned char* base = checkedRun(a.bufferView, a.byteOffset, a.count, element, stride, name);
            for (size_t i = 0; i < out.count; ++i) decode(base + i * stride, i);
        } else if (!a.sparse.isSparse) {
            fail(path_, name + " has neither a buffer view nor sparse values");
        }
        if (a.sparse.isSparse) applySparse(a, name, element, decode);
        return out;
    }

    // Sparse storage: `count` strictly increasing indices, each below the
    // accessor's count, and as many tightly packed replacement elements.
    template <typename Decode>
    void applySparse(const tinygltf::Accessor& a, const std::string& name, size_t element, Decode& decode) const {
        const auto& sparse = a.sparse;
        if (sparse.count <= 0 || size_t(sparse.count) > a.count)
            fail(path_, name + " has a sparse count outside 1 to its count");
        int indexType = sparse.indices.componentType;
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(path_, name + " has sparse indices of the wrong component type");
        size_t indexSize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(indexType)));
        if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) fail(path_, name + " has a negative sparse byteOffset");
        const unsigned char* indices = checkedRun(sparse.indices.bufferView, uint64_t(sparse.indices.byteOffset),
                                                  uint64_t(sparse.count), indexSize, indexSize, name + " sparse indices");
        const unsigned char* values = checkedRun(sparse.values.bufferView, uint64_t(sparse.values.byteOffset),
                                                 uint64_t(sparse.count), element, element, name + " sparse values");
        double previous = -1.0;
        for (size_t i = 0; i < size_t(sparse.count); ++i) {
            double target = component(indices + i * indexSize, indexType, false);
            if (target >= double(a.count)) fail(path_, name + " has a sparse index past its count");
            if (target <= previous) fail(path_, name + " has sparse indices that do not increase");
            previous = target;
            decode(values + i * element, size_t(target));
        }
    }

    std::vector<glm::vec3> readVec3(int index, const std::string& what, const ElementRule& rule) const {
        Elements<float> e = readElements<float>(index, what, rule, kMaxVertices);
        std::vector<glm::vec3> out(e.count);
        for (size_t i = 0; i < e.count; ++i) {
            out[i] = glm::vec3(e.at(i, 0), e.at(i, 1), e.at(i, 2));
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
                fail(path_, what + " " + std::to_string(i) + " is not finite (NaN, Inf, or outside the float range)");
        }
        return out;
    }

    std::vector<glm::vec3> readPositions(int index) const {
        return readVec3(index, "POSITION", {{TINYGLTF_TYPE_VEC3}, true, kAllSmallInts, kAllSmallInts});
    }

    std::vector<glm::vec3> readNormals(int index) const {
        return readVec3(index, "NORMAL", {{TINYGLTF_TYPE_VEC3}, true, kSignedInts, {}});
    }

    // Unit xyz, and w the bitangent's sign (glTF's is 1 or -1).
    std::vector<glm::vec4> readTangents(int index) const {
        Elements<float> e = readElements<float>(index, "TANGENT", {{TINYGLTF_TYPE_VEC4}, true, kSignedInts, {}}, kMaxVertices);
        std::vector<glm::vec4> out(e.count);
        for (size_t i = 0; i < e.count; ++i) {
            glm::vec3 t(e.at(i, 0), e.at(i, 1), e.at(i, 2));
            float length = glm::length(t);
            if (!(length > 0.0f) || !std::isfinite(length) || !std::isfinite(e.at(i, 3)))
                fail(path_, "TANGENT " + std::to_string(i) + " is zero or not finite");
            out[i] = glm::vec4(t / length, e.at(i, 3) < 0.0 ? -1.0f : 1.0f);
        }
        return out;
    }

    std::vector<glm::vec2> readTexcoords(int index, const std::string& what) const {
        Elements<float> e = readElements<float>(index, what, {{TINYGLTF_TYPE_VEC2}, true, kAllSmallInts, kAllSmallInts}, kMaxVertices);
        std::vector<glm::vec2> out(e.count);
        for (size_t i = 0; i < e.count; ++i) {
            out[i] = glm::vec2(e.at(i, 0), e.at(i, 1));
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y))
                fail(path_, what + " " + std::to_string(i) + " is not finite");
        }
        return out;
    }

    // A VEC3 or VEC4 COLOR_0 (a VEC3's alpha is 1).
    std::vector<glm::vec4> readColours(int index) const {
        Elements<float> e = readElements<float>(index, "COLOR_0", {{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, true, kUnsignedSmallInts, {}},
                                                kMaxVertices);
        std::vector<glm::vec4> out(e.count);
        for (size_t i = 0; i < e.count; ++i) {
            out[i] = glm::vec4(e.at(i, 0), e.at(i, 1), e.at(i, 2), e.components == 4 ? e.at(i, 3) : 1.0f);
            if (!(out[i].r >= 0.0f && out[i].g >= 0.0f && out[i].b >= 0.0f) || !std::isfinite(out[i].r + out[i].g + out[i].b))
                fail(path_, "COLOR_0 " + std::to_string(i) + " is negative or not finite");
            if (!(out[i].a >= 0.0f && out[i].a <= 1.0f)) fail(path_, "COLOR_0 " + std::to_string(i) + " has an alpha outside [0, 1]");
        }
        return out;
    }

    std::vector<uint32_t> readIndices(int index, size_t vertexCount) const {
        Elements<uint32_t> e = readElements<uint32_t>(index, "indices",
                                                      {{TINYGLTF_TYPE_SCALAR}, false, {},
                                                       {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}},
                                                      kMaxVertices * 3);
        for (uint32_t value : e.values)
            if (value >= vertexCount)
                fail(path_, "index " + std::to_string(value) + " is past the vertex count " + std::to_string(vertexCount));
        return std::move(e.values);
    }

    // Triangle lists from TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN.
    std::vector<uint32_t> triangles(std::vector<uint32_t> in, int mode) const {
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (in.size() % 3) fail(path_, "a TRIANGLES primitive has " + std::to_string(in.size()) + " indices (not a multiple of 3)");
            return in;
        }
        std::vector<uint32_t> out;
        for (size_t i = 2; i < in.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_FAN) out.insert(out.end(), {in[0], in[i - 1], in[i]});
            else if (i % 2 == 0) out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
            else out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});
        }
        return out;
    }

    void readPrimitive(const tinygltf::Primitive& prim, const glm::mat4& world, Model& model) {
        int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode < 0 || mode > 6) fail(path_, "primitive mode " + std::to_string(prim.mode) + " is not valid");
        if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
            mode == TINYGLTF_MODE_LINE_STRIP)
            return;  // points and lines have no surface to shade
        auto position = prim.attributes.find("POSITION");
        if (position == prim.attributes.end()) fail(path_, "a primitive has no POSITION");
        MeshPart part;
        part.positions = readPositions(position->second);
        size_t count = part.positions.size();
        auto attribute = [&](const char* name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? std::optional<int>() : std::optional<int>(it->second);
        };
        auto sameCount = [&](size_t n, const char* name) {
            if (n != count) fail(path_, std::string(name) + " and POSITION counts differ");
        };
        if (std::optional<int> normal = attribute("NORMAL")) {
            part.normals = readNormals(*normal);
            sameCount(part.normals.size(), "NORMAL");
            for (glm::vec3& n : part.normals) {
                if (!(glm::length(n) > 0.0f)) fail(path_, "a NORMAL has zero length");
                n = glm::normalize(n);
            }
        }
        if (std::optional<int> uv = attribute("TEXCOORD_0")) {
            part.texcoords = readTexcoords(*uv, "TEXCOORD_0");
            sameCount(part.texcoords.size(), "TEXCOORD_0");
        }
        if (std::optional<int> uv = attribute("TEXCOORD_1")) {
            part.texcoords1 = readTexcoords(*uv, "TEXCOORD_1");
            sameCount(part.texcoords1.size(), "TEXCOORD_1");
        }
        if (std::optional<int> colour = attribute("COLOR_0")) {
            part.colours = readColours(*colour);
            sameCount(part.colours.size(), "COLOR_0");
        }
        if (std::optional<int> tangent = attribute("TANGENT")) {
            part.tangents = readTangents(*tangent);
            sameCount(part.tangents.size(), "TANGENT");
        }
        if (prim.material >= 0 || prim.material < -1) checkIndex(prim.material, gltf_.materials, "material");
        part.material = prim.material;
        std::vector<uint32_t> indices;
        if (prim.indices >= 0 || prim.indices < -1) {
            indices = readIndices(prim.indices, part.positions.size());
        } else {
            indices.resize(part.positions.size());
            for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
        }
        part.indices = triangles(std::move(indices), mode);
        // A normal map needs tangents: generated where the file has none, as glTF asks.
        const TextureSlot* normalMap = part.material >= 0 ? &model.materials[size_t(part.material)].normalTexture : nullptr;
        if (normalMap && normalMap->index >= 0 && part.tangents.empty()) {
            if (part.normals.empty()) part.normals = averagedFaceNormals(part.positions, part.indices);
            std::vector<glm::vec2> uvs = normalMap->texCoord == 1 ? part.texcoords1 : part.texcoords;
            uvs.resize(part.positions.size(), glm::vec2(0.0f));  // none: every direction is as good
            part.tangents = generatedTangents(part.positions, part.normals, uvs, part.indices);
        }
        totalVertices_ += part.positions.size();
        if (totalVertices_ > kMaxVertices) fail(path_, "more than " + std::to_string(kMaxVertices) + " vertices");
        transformPart(part, world);
        model.parts.push_back(std::move(part));
    }

    glm::mat4 localMatrix(const tinygltf::Node& node, int index) const {
        auto finite = [&](const std::vector<double>& values) {
            for (double v : values)
                if (!std::isfinite(v)) fail(path_, "node " + std::to_string(index) + " has a non-finite transform");
        };
        finite(node.matrix);
        finite(node.translation);
        finite(node.rotation);
        finite(node.scale);
        // Finite as doubles can still overflow the floats the renderer uses.
        auto fitsFloat = [&](const glm::dmat4& m) {
            glm::mat4 single(m);
            for (int i = 0; i < 16; ++i)
                if (!std::isfinite(glm::value_ptr(single)[i]))
                    fail(path_, "node " + std::to_string(index) + " has a transform outside the 32-bit float range");
            return single;
        };
        if (node.matrix.size() == 16) {
            glm::dmat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = node.matrix[size_t(i)];
            return fitsFloat(m);
        }
        glm::dmat4 m(1.0);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) {
            glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            if (glm::length(q) == 0.0) fail(path_, "node " + std::to_string(index) + " has a zero rotation quaternion");
            m *= glm::mat4_cast(glm::normalize(q));
        }
        if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        return fitsFloat(m);
    }

    // Depth-first over the default scene, with an explicit stack and a visited
    // set: a cycle, or a node with two parents, is an error.
    void walkNodes(Model& model) {
        std::vector<int> roots;
        if (options_.scene && *options_.scene >= gltf_.scenes.size())
            fail(path_, "--scene " + std::to_string(*options_.scene) + ": the file has " +
                            std::to_string(gltf_.scenes.size()) + " scene(s)");
        if (!gltf_.scenes.empty()) {
            int scene = options_.scene ? int(*options_.scene) : gltf_.defaultScene >= 0 ? gltf_.defaultScene : 0;
            checkIndex(scene, gltf_.scenes, "scene");
            roots = gltf_.scenes[size_t(scene)].nodes;
        } else {
            std::set<int> children;
            for (const tinygltf::Node& n : gltf_.nodes) children.insert(n.children.begin(), n.children.end());
            for (int i = 0; i < int(gltf_.nodes.size()); ++i)
                if (!children.count(i)) roots.push_back(i);
        }
        struct Entry { int node; glm::mat4 parent; size_t depth; };
        std::vector<Entry> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f), 1});
        std::vector<bool> visited(gltf_.nodes.size(), false);
        while (!stack.empty()) {
            Entry e = stack.back();
            stack.pop_back();
            checkIndex(e.node, gltf_.nodes, "node");
            if (visited[size_t(e.node)]) fail(path_, "node " + std::to_string(e.node) + " is reached twice (a cycle in the node graph)");
            visited[size_t(e.node)] = true;
            if (e.depth > kMaxNodeDepth) fail(path_, "node hierarchy deeper than " + std::to_string(kMaxNodeDepth));
            const tinygltf::Node& node = gltf_.nodes[size_t(e.node)];
            glm::mat4 world = e.parent * localMatrix(node, e.node);
            if (node.mesh >= 0 || node.mesh < -1) {
                checkIndex(node.mesh, gltf_.meshes, "mesh");
                for (const tinygltf::Primitive& prim : gltf_.meshes[size_t(node.mesh)].primitives)
                    readPrimitive(prim, world, model);
            }
            if (node.camera >= 0 || node.camera < -1) {
                checkIndex(node.camera, gltf_.cameras, "camera");
                model.cameras.push_back({node.camera, gltf_.cameras[size_t(node.camera)].name, readCamera(node.camera, world)});
            }
            if (auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end() &&
                                                                        ext->second.Has("light"))
                model.lights.push_back(readLight(ext->second.Get("light").GetNumberAsInt(), world));
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
                stack.push_back({*it, world, e.depth + 1});
        }
    }

    Camera readCamera(int index, const glm::mat4& world) const {
        checkIndex(index, gltf_.cameras, "camera");
        const tinygltf::Camera& c = gltf_.cameras[size_t(index)];
        Camera camera;
        camera.eye = glm::vec3(0.0f);
        camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
        camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
        double znear, zfar;
        if (c.type == "orthographic") {
            camera.orthoHeight = float(2.0 * c.orthographic.ymag);
            znear = c.orthographic.znear;
            zfar = c.orthographic.zfar;
        } else {
            camera.fovYDeg = float(glm::degrees(c.perspective.yfov));
            znear = c.perspective.znear;
            zfar = c.perspective.zfar > 0.0 ? c.perspective.zfar : znear * 1e6;  // 0: infinite
        }
        if (!(znear > 0.0) || !(zfar > znear) || !std::isfinite(zfar) || !(camera.fovYDeg > 0.0f && camera.fovYDeg < 180.0f) ||
            (c.type == "orthographic" && !(camera.orthoHeight > 0.0f)))
            fail(path_, "camera " + std::to_string(index) + " has invalid parameters");
        camera.nearPlane = float(znear);
        camera.farPlane = float(zfar);
        return transformCamera(camera, world);
    }

    Light readLight(int index, const glm::mat4& world) const {
        checkIndex(index, gltf_.lights, "KHR_lights_punctual light");
        const tinygltf::Light& l = gltf_.lights[size_t(index)];
        Light light;
        glm::vec3 colour(1.0f);
        if (l.color.size() == 3) colour = glm::vec3(l.color[0], l.color[1], l.color[2]);
        // glTF's colour and intensity are each >= 0 (their product could hide two negatives).
        if (!(l.intensity >= 0.0) || colour.r < 0 || colour.g < 0 || colour.b < 0)
            fail(path_, "light " + std::to_string(index) + " has an invalid colour or intensity");
        // glTF's diffuse BRDF is base / pi where the model's is k_d (= base):
        // the model's I_l is glTF's intensity / pi for the same radiance.
        light.intensity = colour * float(l.intensity / M_PI);
        light.position = glm::vec3(0.0f);
        light.direction = glm::vec3(0.0f, 0.0f, -1.0f);  // lights shine down their node's -z
        // glTF's inverse-square law, and its range window, which is the model's.
        light.attenuation = glm::vec3(0.0f, 0.0f, 1.0f);
        light.range = float(l.range);
        std::optional<LightType> type = valueNamed(kLightTypeNames, l.type);  // KHR_lights_punctual's names are illum's
        if (!type) fail(path_, "light " + std::to_string(index) + " has unknown type '" + l.type + "'");
        light.type = *type;
        if (light.type == LightType::Spot) {
            double outer = l.spot.outerConeAngle;
            light.cutoffDeg = float(glm::degrees(outer));  // NaN or out of (0, 90] fails lightProblem below
            // glTF fades from the inner to the outer cone; the model has cos^a.
            // a is chosen so that the light is down to a quarter at the outer edge.
            light.exponent = outer < 1e-3 ? 0.0f : float(std::log(0.25) / std::log(std::cos(outer)));
        }
        // The model's rule (lightProblem), in glTF's terms.
        if (std::optional<LightProblem> p = lightProblem(light)) {
            std::string field = p->field, which = "light " + std::to_string(index);
            if (field == "cutoff_deg" || field == "exponent") fail(path_, "spot " + which + " has an invalid cone");
            if (field == "range") fail(path_, which + " has an invalid range");
            fail(path_, which + " has an invalid colour or intensity");
        }
        return transformLight(light, world);
    }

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

    // Decodes the image behind glTF texture `index` (once) and returns its slot.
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
        unsigned char* pixels = stbi_load_from_memory(bytes, int(size), &w, &h, &channels, 4);
        if (!pixels) fail(path_, name + " could not be decoded: " + stbi_failure_reason());
        Texture texture;
        texture.width = uint32_t(w);
        texture.height = uint32_t(h);
        texture.texels.resize(size_t(w) * size_t(h));
        std::memcpy(texture.texels.data(), pixels, texture.texels.size() * 4);
        stbi_image_free(pixels);
        textures_.push_back(std::move(texture));
        decoded_[source] = int(textures_.size()) - 1;
        return decoded_[source];
    }

    std::string path_;
    const tinygltf::Model& gltf_;
    GltfOptions options_;
    std::vector<Texture> textures_;
    std::map<int, int> decoded_;
    std::vector<std::string> notes_;
    uint64_t totalVertices_ = 0;
};

}  // namespace

Model loadGltf(const std::string& path, const GltfOptions& options) {
    return loadGltfFromMemory(readInputFile(path, kMaxFileBytes, "larger than 512 MiB"), path, options);
}

Model loadGltfFromMemory(const std::vector<unsigned char>& bytes, const std::string& path, const GltfOptions& options) {
    if (bytes.size() > kMaxFileBytes) fail(path, "larger than 512 MiB");
    bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    std::string lower = path;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!binary && lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".glb") == 0)
        fail(path, "not a GLB file (bad magic)");
    std::string json = binary ? checkGlb(path, bytes) : std::string(bytes.begin(), bytes.end());
    checkJsonDepth(path, json.data(), json.size());
    checkBufferLengths(path, json);

    std::error_code ec;
    FileAccess access{fs::weakly_canonical(fs::absolute(path), ec).parent_path()};
    tinygltf::TinyGLTF loader;
    if (!setGltfFileAccess(loader, {fileExists, expandFilePath, readWholeFile, refuseWrite, fileSize, &access}))
        fail(path, "tinygltf refused illum's file access callbacks");
    loader.SetImageLoader(keepImageBytes, nullptr);
    tinygltf::Model gltf;
    std::string err, warn;
    std::string baseDir = fs::path(path).parent_path().string();
    bool ok = false;
    try {
        if (binary)
            ok = loader.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir);
        else
            ok = loader.LoadASCIIFromString(&gltf, &err, &warn, json.data(), unsigned(json.size()), baseDir);
    } catch (const std::exception& e) {
        fail(path, std::string("tinygltf failed: ") + e.what());
    }
    if (!ok) {
        for (char& c : err)
            if (c == '\n') c = ' ';
        while (!err.empty() && (err.back() == ' ' || err.back() == ';')) err.pop_back();
        fail(path, err.empty() ? "could not be loaded" : err);
    }
    Model model = Reader(path, gltf, options).read();
    model.name = fs::path(path).filename().string();
    return model;
}

}  // namespace illum
