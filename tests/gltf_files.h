// Writes small glTF files for the tests: a valid one-triangle model, and
// broken copies of it, one defect each.
#pragma once

#include <nlohmann/json.hpp>

#include <glm/glm.hpp>

#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace illum::test {

struct TriangleGltf {
    nlohmann::json json;
    std::vector<unsigned char> bin;
};

// Three positions (float VEC3) then three unsigned-short indices.
inline TriangleGltf triangleGltf() {
    TriangleGltf t;
    float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint16_t indices[4] = {0, 1, 2, 0};  // padded to 4 bytes
    t.bin.resize(sizeof(positions) + sizeof(indices));
    std::memcpy(t.bin.data(), positions, sizeof(positions));
    std::memcpy(t.bin.data() + sizeof(positions), indices, sizeof(indices));
    t.json = nlohmann::json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "buffers": [{"uri": "triangle.bin", "byteLength": 44}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
    })");
    return t;
}

// Appends `bytes` (padded to 4) to the buffer as a new buffer view; returns its index.
inline int addBufferView(TriangleGltf& t, const std::vector<unsigned char>& bytes) {
    size_t offset = t.bin.size();
    t.bin.insert(t.bin.end(), bytes.begin(), bytes.end());
    while (t.bin.size() % 4) t.bin.push_back(0);
    t.json["buffers"][0]["byteLength"] = t.bin.size();
    t.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
    return int(t.json["bufferViews"].size()) - 1;
}

// An accessor with `fields` (componentType, count, type, ...) over `bytes`; returns its index.
inline int addAccessor(TriangleGltf& t, const std::vector<unsigned char>& bytes, nlohmann::json fields) {
    fields["bufferView"] = addBufferView(t, bytes);
    t.json["accessors"].push_back(fields);
    return int(t.json["accessors"].size()) - 1;
}

template <typename T>
std::vector<unsigned char> bytesOf(std::initializer_list<T> values) {
    std::vector<unsigned char> out(values.size() * sizeof(T));
    std::memcpy(out.data(), values.begin(), out.size());
    return out;
}

// The triangle's TEXCOORD_0 as a sparse accessor: no buffer view (zeros),
// then `indices` (unsigned bytes) replaced by `values` (float VEC2 each).
inline int addSparseTexcoords(TriangleGltf& t, std::initializer_list<uint8_t> indices, std::initializer_list<float> values) {
    nlohmann::json sparse = {{"count", indices.size()},
                             {"indices", {{"bufferView", addBufferView(t, bytesOf(indices))}, {"componentType", 5121}}},
                             {"values", {{"bufferView", addBufferView(t, bytesOf(values))}}}};
    t.json["accessors"].push_back({{"componentType", 5126}, {"count", 3}, {"type", "VEC2"}, {"sparse", sparse}});
    int accessor = int(t.json["accessors"].size()) - 1;
    t.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = accessor;
    return accessor;
}

// A 1 x 1 PNG, for materials that need a texture.
inline const char* kOnePixelPng = "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==";

inline void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// Writes <dir>/<name>.gltf and its own <dir>/<name>.bin (a buffer URI
// changed away from "triangle.bin" is left as it is).
inline std::string writeGltf(const std::string& dir, const std::string& name, TriangleGltf t) {
    std::string path = dir + "/" + name + ".gltf";
    if (t.json["buffers"][0].value("uri", "") == "triangle.bin") t.json["buffers"][0]["uri"] = name + ".bin";
    std::ofstream(path) << t.json.dump();
    writeBytes(dir + "/" + name + ".bin", t.bin);
    return path;
}

inline std::vector<unsigned char> glbBytes(TriangleGltf t) {
    t.json["buffers"][0].erase("uri");
    std::string json = t.json.dump();
    while (json.size() % 4) json += ' ';
    std::vector<unsigned char> bin = t.bin;
    while (bin.size() % 4) bin.push_back(0);
    auto put32 = [](std::vector<unsigned char>& out, uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back((v >> (8 * i)) & 0xff);
    };
    std::vector<unsigned char> out = {'g', 'l', 'T', 'F'};
    put32(out, 2);
    put32(out, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put32(out, uint32_t(json.size()));
    put32(out, 0x4E4F534A);  // JSON
    out.insert(out.end(), json.begin(), json.end());
    put32(out, uint32_t(bin.size()));
    put32(out, 0x004E4942);  // BIN
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

// Broken copies of the triangle, one defect each, written into `dir`, with a
// part of the message each must give.
struct BrokenGltf {
    std::string name;
    std::string path;
    std::string expected;
};

inline std::vector<BrokenGltf> brokenGltfFiles(const std::string& dir) {
    std::filesystem::create_directories(dir);
    auto variant = [&](const char* name, std::function<void(TriangleGltf&)> change) {
        TriangleGltf t = triangleGltf();
        change(t);
        return writeGltf(dir, name, t);
    };
    auto glb = [&](const char* name, std::function<void(std::vector<unsigned char>&)> change) {
        std::vector<unsigned char> bytes = glbBytes(triangleGltf());
        change(bytes);
        std::string path = dir + "/" + name + ".glb";
        writeBytes(path, bytes);
        return path;
    };
    // A real file outside the model's folder, for the escape to reach.
    writeBytes(std::filesystem::path(dir).parent_path().string() + "/triangle.bin", triangleGltf().bin);
    std::string malformed = dir + "/malformed.gltf";
    std::ofstream(malformed) << "{\"asset\": {\"version\": \"2.0\"";
    nlohmann::json deep = nlohmann::json::object();
    for (int i = 0; i < 500; ++i) deep = nlohmann::json{{"x", deep}};
    // One normal per vertex after the indices, for the normal defects.
    auto withNormals = [](TriangleGltf& t, glm::vec3 first) {
        float normals[9] = {first.x, first.y, first.z, 0, 0, 1, 0, 0, 1};
        size_t offset = t.bin.size();
        t.bin.resize(offset + sizeof(normals));
        std::memcpy(t.bin.data() + offset, normals, sizeof(normals));
        t.json["buffers"][0]["byteLength"] = t.bin.size();
        t.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", sizeof(normals)}});
        t.json["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
        t.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
    };
    // A small PNG that claims 10000 x 10000 pixels: stb would try to decode it.
    // Whole chunks (IHDR, a 5-byte IDAT, IEND): Debian 13's stb reads past
    // IHDR before it reports the size, and refuses a file cut after it.
    std::string hugePng = "iVBORw0KGgoAAAANSUhEUgAAJxAAACcQCAYAAAC6TmInAAAAC0lEQVR4nGNgAAIAAAUAAXpeqz8AAAAASUVORK5CYII=";
    // json::array() throughout: a one-element braced list is an array to one
    // compiler and a copy to another.
    using nlohmann::json;
    auto withTexture = [](TriangleGltf& t, const std::string& base64Png) {
        json texture = {{"index", 0}};
        json pbr = {{"baseColorTexture", texture}};
        t.json["materials"] = json::array({json{{"pbrMetallicRoughness", pbr}}});
        t.json["textures"] = json::array({json{{"source", 0}}});
        t.json["images"] = json::array({json{{"uri", "data:image/png;base64," + base64Png}}});
        t.json["meshes"][0]["primitives"][0]["material"] = 0;
    };
    auto withLight = [](TriangleGltf& t, json light) {
        t.json["extensionsUsed"] = json::array({"KHR_lights_punctual"});
        t.json["extensions"]["KHR_lights_punctual"]["lights"] = json::array({light});
        t.json["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        t.json["scenes"][0]["nodes"].push_back(1);
    };
    float nan = std::numeric_limits<float>::quiet_NaN();
    return {
        {"accessor_too_many_elements", variant("hugecount", [](auto& t) { t.json["accessors"][0]["count"] = 200000000; }),
         "has too many elements"},
        {"node_hierarchy_too_deep", variant("deepnodes", [](auto& t) {
             nlohmann::json nodes = nlohmann::json::array();
             for (int i = 0; i < 1100; ++i) nodes.push_back({{"children", {i + 1}}});
             nodes.push_back({{"mesh", 0}});
             t.json["nodes"] = nodes;
         }), "node hierarchy deeper than 1024"},
        {"transform_overflows_float", variant("bigscale", [](auto& t) { t.json["nodes"][0]["scale"] = {1e39, 1, 1}; }),
         "has a transform outside the 32-bit float range"},
        {"zero_normal", variant("zeronormal", [&](auto& t) { withNormals(t, glm::vec3(0.0f)); }), "a NORMAL has zero length"},
        {"nan_normal", variant("nannormal", [&](auto& t) { withNormals(t, glm::vec3(nan, 0.0f, 1.0f)); }),
         "NORMAL 0 is not finite"},
        {"image_too_large", variant("hugeimage", [&](auto& t) { withTexture(t, hugePng); }),
         "image 0 is 10000 x 10000, over the limit"},
        {"light_negative_intensity", variant("darklight", [&](auto& t) {
             withLight(t, {{"type", "point"}, {"intensity", -1}});
         }), "light 0 has an invalid colour or intensity"},
        {"light_index_past_int", variant("hugelight", [&](auto& t) {
             withLight(t, {{"type", "point"}});
             t.json["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 1.1e40;
         }), "nodes[1].extensions.KHR_lights_punctual.light is not an index"},
        {"light_index_fraction", variant("halflight", [&](auto& t) {
             withLight(t, {{"type", "point"}});
             t.json["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 0.5;
         }), "nodes[1].extensions.KHR_lights_punctual.light is not an index"},
        {"light_index_missing", variant("nolight", [&](auto& t) {
             withLight(t, {{"type", "point"}});
             t.json["nodes"][1]["extensions"]["KHR_lights_punctual"].erase("light");
         }), "nodes[1].extensions.KHR_lights_punctual.light is not an index"},
        {"lod_index_past_int", variant("hugelod", [](auto& t) {
             t.json["nodes"][0]["extensions"]["MSFT_lod"]["ids"] = {0, -3e9};
         }), "nodes[0].extensions.MSFT_lod.ids[1] is not an index"},
        {"spot_cone_invalid", variant("widecone", [&](auto& t) {
             withLight(t, {{"type", "spot"}, {"spot", {{"outerConeAngle", 2.0}}}});
         }), "spot light 0 has an invalid cone"},
        {"truncated_glb", glb("truncated", [](auto& b) { b.resize(b.size() - 10); }), "truncated GLB"},
        {"bad_magic", glb("badmagic", [](auto& b) { b[3] = 'X'; }), "bad magic"},
        {"bin_chunk_past_end", glb("binpast", [](auto& b) { b[b.size() - 44 - 8] += 8; }), "truncated GLB chunk"},
        {"buffer_view_past_buffer", variant("viewpast", [](auto& t) { t.json["bufferViews"][1]["byteLength"] = 600; }),
         "bufferViews[1] runs past the end of its buffer"},
        {"accessor_past_view", variant("accpast", [](auto& t) { t.json["accessors"][0]["count"] = 4; }),
         "runs past the end of its buffer view"},
        {"index_past_vertex_count", variant("indexpast", [](auto& t) { t.bin[40] = 7; }),
         "index 7 is past the vertex count 3"},
        {"nan_position", variant("nan", [](auto& t) {
             float nan = std::numeric_limits<float>::quiet_NaN();
             std::memcpy(&t.bin[4], &nan, 4);
         }), "POSITION 0 is not finite"},
        {"missing_bin", variant("nobin", [](auto& t) { t.json["buffers"][0]["uri"] = "absent.bin"; }),
         "'absent.bin' is missing beside the model"},
        {"buffer_outside_folder", variant("outside", [](auto& t) { t.json["buffers"][0]["uri"] = "../triangle.bin"; }),
         "outside the model's folder"},
        {"zero_byte_length", variant("zerolen", [](auto& t) { t.json["buffers"][0]["byteLength"] = 0; }),
         "byteLength must be >= 1"},
        {"mesh_index_out_of_range", variant("meshidx", [](auto& t) { t.json["nodes"][0]["mesh"] = 5; }),
         "mesh 5 does not exist"},
        {"node_cycle", variant("cycle", [](auto& t) { t.json["nodes"][0]["children"] = {0}; }), "reached twice"},
        {"mode_negative", variant("modeneg", [](auto& t) { t.json["meshes"][0]["primitives"][0]["mode"] = -1; }),
         "primitive mode -1 is not valid (0 to 6)"},
        {"mode_past_six", variant("mode7", [](auto& t) { t.json["meshes"][0]["primitives"][0]["mode"] = 7; }),
         "primitive mode 7 is not valid (0 to 6)"},
        {"float_indices", variant("floatidx", [](auto& t) { t.json["accessors"][1]["componentType"] = 5126; }),
         "wrong component type"},
        {"stride_too_small", variant("stride", [](auto& t) { t.json["bufferViews"][0]["byteStride"] = 4; }),
         "byteStride is smaller than one element"},
        {"unknown_required_extension",
         variant("ext", [](auto& t) { t.json["extensionsRequired"] = {"KHR_draco_mesh_compression"}; }),
         "unsupported extension KHR_draco_mesh_compression"},
        {"sparse_index_past_count", variant("sparsepast", [](auto& t) { addSparseTexcoords(t, {1, 3}, {1, 0, 0, 1}); }),
         "has a sparse index past its count"},
        {"sparse_indices_not_increasing", variant("sparseorder", [](auto& t) { addSparseTexcoords(t, {2, 1}, {1, 0, 0, 1}); }),
         "sparse indices that do not increase"},
        {"sparse_values_past_view", variant("sparseshort", [](auto& t) { addSparseTexcoords(t, {1, 2}, {1, 0, 0}); }),
         "sparse values runs past the end of its buffer view"},
        {"texcoord_set_2", variant("texcoord2", [&](auto& t) {
             withTexture(t, kOnePixelPng);
             t.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 2;
         }), "reads a TEXCOORD set other than 0 and 1"},
        {"sampler_unknown_wrap", variant("wrap", [&](auto& t) {
             withTexture(t, kOnePixelPng);
             t.json["textures"][0]["sampler"] = 0;
             t.json["samplers"] = json::array({json{{"wrapS", 1234}}});
         }), "sampler 0 has an unknown wrap mode 1234"},
        {"texture_transform_not_numbers", variant("transform", [&](auto& t) {
             withTexture(t, kOnePixelPng);
             t.json["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"] =
                 {{"offset", {"a", 0}}};
         }), "KHR_texture_transform value that is not a finite number"},
        {"ior_below_one", variant("ior", [&](auto& t) {
             t.json["materials"] = json::array({json{{"extensions", {{"KHR_materials_ior", {{"ior", 0.5}}}}}}});
             t.json["meshes"][0]["primitives"][0]["material"] = 0;
         }), "material 0 has an ior below 1"},
        {"transmission_not_a_number", variant("transmission", [&](auto& t) {
             t.json["materials"] =
                 json::array({json{{"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", "clear"}}}}}}});
             t.json["meshes"][0]["primitives"][0]["material"] = 0;
         }), "material 0 has a KHR_materials_transmission transmissionFactor that is not a number"},
        {"deep_nesting", variant("deep", [&](auto& t) { t.json["extras"] = deep; }), "nested deeper than"},
        {"malformed_json", malformed, "malformed.gltf"},
        {"missing_file", dir + "/nothing.gltf", "no such file"},
    };
}

}  // namespace illum::test
