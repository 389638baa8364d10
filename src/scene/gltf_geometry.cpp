// A primitive's geometry: its accessors checked and decoded (every
// component type glTF and KHR_mesh_quantization allow, strides, sparse
// substitutions), its indices and modes made a triangle list.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gltf_reading.h"

namespace illum::gltf {
namespace {

// Integer component types, for the attribute rules (ElementRule).
const std::vector<int> kSignedInts = {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT};
const std::vector<int> kUnsignedSmallInts = {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
const std::vector<int> kAllSmallInts = {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                        TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};

// Accessors decoded, checked as they are read.
class AccessorReader : public FileReader {
public:
    using FileReader::FileReader;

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

    // Segment lists from LINES, LINE_LOOP and LINE_STRIP; POINTS as they are.
    std::vector<uint32_t> strokes(std::vector<uint32_t> in, int mode) const {
        if (mode == TINYGLTF_MODE_POINTS) return in;
        if (mode == TINYGLTF_MODE_LINE) {
            if (in.size() % 2) fail(path_, "a LINES primitive has " + std::to_string(in.size()) + " indices (not a multiple of 2)");
            return in;
        }
        std::vector<uint32_t> out;
        for (size_t i = 1; i < in.size(); ++i) out.insert(out.end(), {in[i - 1], in[i]});
        if (mode == TINYGLTF_MODE_LINE_LOOP && in.size() > 1) out.insert(out.end(), {in.back(), in.front()});
        return out;
    }

    // The primitive's index list, or 0, 1, 2, ... where it has none.
    std::vector<uint32_t> primitiveIndices(const tinygltf::Primitive& prim, size_t vertexCount) const {
        if (prim.indices >= 0 || prim.indices < -1) return readIndices(prim.indices, vertexCount);
        std::vector<uint32_t> indices(vertexCount);
        for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
        return indices;
    }

    std::vector<glm::vec3> primitivePositions(const tinygltf::Primitive& prim) const {
        auto position = prim.attributes.find("POSITION");
        if (position == prim.attributes.end()) fail(path_, "a primitive has no POSITION");
        return readPositions(position->second);
    }

    StrokePart readStrokePrimitive(const tinygltf::Primitive& prim) const {
        StrokePart part;
        part.kind = prim.mode == TINYGLTF_MODE_POINTS ? StrokeKind::Points : StrokeKind::Lines;
        part.positions = primitivePositions(prim);
        auto colour = prim.attributes.find("COLOR_0");
        if (colour != prim.attributes.end()) {
            part.colours = readColours(colour->second);
            if (part.colours.size() != part.positions.size()) fail(path_, "COLOR_0 and POSITION counts differ");
        }
        if (prim.material >= 0 || prim.material < -1) checkIndex(prim.material, gltf_.materials, "material");
        part.material = prim.material;
        part.indices = strokes(primitiveIndices(prim, part.positions.size()), prim.mode);
        return part;
    }

    std::optional<MeshPart> readPrimitive(const tinygltf::Primitive& prim, const std::vector<Material>& materials) const {
        // tinygltf gives a mode the file leaves out as triangles (4), so a
        // negative one is the file's own, as invalid as 7.
        const int mode = prim.mode;
        if (mode < 0 || mode > 6) fail(path_, "primitive mode " + std::to_string(mode) + " is not valid (0 to 6)");
        if (strokeMode(mode)) return std::nullopt;  // readStrokePrimitive's
        MeshPart part;
        part.positions = primitivePositions(prim);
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
        part.indices = triangles(primitiveIndices(prim, part.positions.size()), mode);
        // A normal map needs tangents: generated where the file has none, as glTF asks.
        const TextureSlot* normalMap = part.material >= 0 ? &materials[size_t(part.material)].normalTexture : nullptr;
        if (normalMap && normalMap->index >= 0 && part.tangents.empty()) {
            if (part.normals.empty()) part.normals = averagedFaceNormals(part.positions, part.indices);
            std::vector<glm::vec2> uvs = normalMap->texCoord == 1 ? part.texcoords1 : part.texcoords;
            uvs.resize(part.positions.size(), glm::vec2(0.0f));  // none: every direction is as good
            part.tangents = generatedTangents(part.positions, part.normals, uvs, part.indices);
        }
        return part;
    }
};

}  // namespace

void checkBufferViews(const FileReader& file) { AccessorReader(file.path_, file.gltf_).checkBufferViews(); }

std::optional<MeshPart> readPrimitive(const FileReader& file, const tinygltf::Primitive& primitive,
                                      const std::vector<Material>& materials) {
    return AccessorReader(file.path_, file.gltf_).readPrimitive(primitive, materials);
}

StrokePart readStrokePrimitive(const FileReader& file, const tinygltf::Primitive& primitive) {
    return AccessorReader(file.path_, file.gltf_).readStrokePrimitive(primitive);
}

}  // namespace illum::gltf
