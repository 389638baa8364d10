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
    Reader(const std::string& path, const tinygltf::Model& gltf) : path_(path), gltf_(gltf) {}

    Model read() {
        for (const std::string& ext : gltf_.extensionsRequired)
            if (ext != "KHR_lights_punctual" && ext != "KHR_materials_emissive_strength")
                fail(path_, "requires the unsupported extension " + ext);
        checkBufferViews();
        Model model;
        for (size_t i = 0; i < gltf_.materials.size(); ++i) model.materials.push_back(readMaterial(int(i)));
        walkNodes(model);
        model.textures = std::move(textures_);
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

    // The bytes of accessor `index`, checked: returns element pointers via `at`.
    struct View {
        const unsigned char* base = nullptr;
        size_t stride = 0;
        size_t count = 0;
        int componentType = 0;
        bool normalized = false;
        const unsigned char* at(size_t i) const { return base + i * stride; }
    };

    View accessorView(int index, const std::string& what, std::initializer_list<int> types,
                      std::initializer_list<int> components) const {
        checkIndex(index, gltf_.accessors, what + " accessor");
        const tinygltf::Accessor& a = gltf_.accessors[size_t(index)];
        std::string name = "accessors[" + std::to_string(index) + "] (" + what + ")";
        if (a.sparse.isSparse) fail(path_, name + " is sparse, which illum does not read");
        if (std::find(types.begin(), types.end(), a.type) == types.end()) fail(path_, name + " has the wrong element type");
        if (std::find(components.begin(), components.end(), a.componentType) == components.end())
            fail(path_, name + " has the wrong component type");
        if (a.count == 0) fail(path_, name + " is empty");
        if (a.count > kMaxVertices * 3) fail(path_, name + " has too many elements");
        if (a.bufferView < 0) fail(path_, name + " has no buffer view");
        checkIndex(a.bufferView, gltf_.bufferViews, name + " bufferView");
        const tinygltf::BufferView& bv = gltf_.bufferViews[size_t(a.bufferView)];
        size_t element = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType))) *
                         size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
        size_t stride = bv.byteStride ? bv.byteStride : element;
        if (stride < element) fail(path_, name + ": byteStride is smaller than one element");
        // offset + stride * (count - 1) + element <= view length, without overflow.
        uint64_t length = bv.byteLength;
        if (a.byteOffset > length || element > length - a.byteOffset ||
            (a.count - 1) > (length - a.byteOffset - element) / stride)
            fail(path_, name + " runs past the end of its buffer view");
        View v;
        v.base = gltf_.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset + a.byteOffset;
        v.stride = stride;
        v.count = a.count;
        v.componentType = a.componentType;
        v.normalized = a.normalized;
        return v;
    }

    std::vector<glm::vec3> readVec3(int index, const std::string& what) const {
        View v = accessorView(index, what, {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT});
        std::vector<glm::vec3> out(v.count);
        for (size_t i = 0; i < v.count; ++i) {
            std::memcpy(&out[i], v.at(i), sizeof(glm::vec3));
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
                fail(path_, what + " " + std::to_string(i) + " is not finite (NaN or Inf)");
        }
        return out;
    }

    std::vector<glm::vec2> readTexcoords(int index) const {
        View v = accessorView(index, "TEXCOORD", {TINYGLTF_TYPE_VEC2},
                              {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
        std::vector<glm::vec2> out(v.count);
        for (size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.at(i);
            for (int k = 0; k < 2; ++k) {
                float value;
                if (v.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) std::memcpy(&value, p + 4 * k, 4);
                else if (v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) value = p[k] / 255.0f;
                else { uint16_t s; std::memcpy(&s, p + 2 * k, 2); value = s / 65535.0f; }
                if (!std::isfinite(value)) fail(path_, "TEXCOORD " + std::to_string(i) + " is not finite");
                out[i][k] = value;
            }
        }
        return out;
    }

    std::vector<uint32_t> readIndices(int index, size_t vertexCount) const {
        View v = accessorView(index, "indices", {TINYGLTF_TYPE_SCALAR},
                              {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
        std::vector<uint32_t> out(v.count);
        for (size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.at(i);
            uint32_t value;
            if (v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) value = *p;
            else if (v.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) { uint16_t s; std::memcpy(&s, p, 2); value = s; }
            else std::memcpy(&value, p, 4);
            if (value >= vertexCount)
                fail(path_, "index " + std::to_string(value) + " is past the vertex count " + std::to_string(vertexCount));
            out[i] = value;
        }
        return out;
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
        part.positions = readVec3(position->second, "POSITION");
        if (auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end()) {
            part.normals = readVec3(normal->second, "NORMAL");
            if (part.normals.size() != part.positions.size()) fail(path_, "NORMAL and POSITION counts differ");
            for (glm::vec3& n : part.normals) {
                if (!(glm::length(n) > 0.0f)) fail(path_, "a NORMAL has zero length");
                n = glm::normalize(n);
            }
        }
        if (prim.material >= 0 || prim.material < -1) checkIndex(prim.material, gltf_.materials, "material");
        part.material = prim.material;
        int texCoord = prim.material >= 0 ? texCoordSet_[size_t(prim.material)] : 0;
        if (auto uv = prim.attributes.find("TEXCOORD_" + std::to_string(texCoord)); uv != prim.attributes.end()) {
            part.texcoords = readTexcoords(uv->second);
            if (part.texcoords.size() != part.positions.size()) fail(path_, "TEXCOORD and POSITION counts differ");
        }
        std::vector<uint32_t> indices;
        if (prim.indices >= 0 || prim.indices < -1) {
            indices = readIndices(prim.indices, part.positions.size());
        } else {
            indices.resize(part.positions.size());
            for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);
        }
        part.indices = triangles(std::move(indices), mode);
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
        if (!gltf_.scenes.empty()) {
            int scene = gltf_.defaultScene >= 0 ? gltf_.defaultScene : 0;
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
            if (node.camera >= 0 && !model.camera) model.camera = readCamera(node.camera, world);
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
        light.intensity = colour * float(l.intensity);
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

    Material readMaterial(int index) {
        const tinygltf::Material& m = gltf_.materials[size_t(index)];
        const auto& pbr = m.pbrMetallicRoughness;
        Material out;
        glm::vec3 base(1.0f);
        if (pbr.baseColorFactor.size() >= 3) base = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
        double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
        double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
        if (!std::isfinite(base.r + base.g + base.b)) fail(path_, "material " + std::to_string(index) + " has a non-finite colour");
        out.kd = glm::clamp(base, 0.0f, 1.0f);
        out.ka = out.kd;
        // Metals reflect their own colour, dielectrics a grey; rougher is dimmer and wider.
        out.ks = float(1.0 - 0.5 * roughness) * glm::mix(glm::vec3(0.25f), out.kd, float(metallic));
        double r4 = std::max(roughness * roughness * roughness * roughness, 1e-4);
        out.ns = float(std::clamp(2.0 / r4 - 2.0, 1.0, 2048.0));
        if (m.emissiveFactor.size() == 3)
            out.emission = glm::clamp(glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]), 0.0f, 1e6f);
        // One TEXCOORD set per material: the base colour's (the emissive texture shares it).
        int texCoord = 0;
        if (pbr.baseColorTexture.index >= 0) {
            out.baseColorTexture = textureFor(pbr.baseColorTexture.index);
            texCoord = pbr.baseColorTexture.texCoord;
        } else if (m.emissiveTexture.index >= 0) {
            texCoord = m.emissiveTexture.texCoord;
        }
        if (m.emissiveTexture.index >= 0) out.emissionTexture = textureFor(m.emissiveTexture.index);
        if (texCoord < 0 || texCoord > 7) fail(path_, "material " + std::to_string(index) + " has an invalid texCoord");
        texCoordSet_.push_back(texCoord);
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
    std::vector<Texture> textures_;
    std::map<int, int> decoded_;
    std::vector<int> texCoordSet_;
    uint64_t totalVertices_ = 0;
};

}  // namespace

Model loadGltf(const std::string& path) {
    return loadGltfFromMemory(readInputFile(path, kMaxFileBytes, "larger than 512 MiB"), path);
}

Model loadGltfFromMemory(const std::vector<unsigned char>& bytes, const std::string& path) {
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
    return Reader(path, gltf).read();
}

}  // namespace illum
