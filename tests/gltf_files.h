// Writes small glTF files for the tests: a valid one-triangle model, and
// broken copies of it, one defect each.
#pragma once

#include <nlohmann/json.hpp>

#include <cstring>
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

inline void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// Writes <dir>/<name>.gltf and, unless withoutBin, <dir>/triangle.bin.
inline std::string writeGltf(const std::string& dir, const std::string& name, const TriangleGltf& t,
                             bool withoutBin = false) {
    std::string path = dir + "/" + name + ".gltf";
    std::ofstream(path) << t.json.dump();
    if (!withoutBin) writeBytes(dir + "/triangle.bin", t.bin);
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

}  // namespace illum::test
