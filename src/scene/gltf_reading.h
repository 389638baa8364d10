// What the parts of the glTF reader share: its limits, its errors, and the
// steps loadGltf (gltf_loader.cpp) runs in order: the file parsed
// (gltf_file.cpp), then the materials and textures (gltf_materials.cpp),
// then the nodes, whose primitives gltf_geometry.cpp reads. Only those
// files include this.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "errors.h"
#include "model.h"
#include "scene_checks.h"

namespace illum::gltf {

constexpr uint64_t kMaxFileBytes = 512ull << 20;      // any file a model reads
constexpr uint64_t kMaxImagePixels = 64ull << 20;     // 8192 x 8192
constexpr int kMaxImageSide = 16384;
constexpr size_t kMaxNodeDepth = 1024;
constexpr uint64_t kMaxVertices = kMaxSceneVertices;  // so a model always fits a scene

[[noreturn]] inline void fail(const std::string& path, const std::string& problem) {
    throw Error(path + ": " + problem);
}

// The parsed file and the name its errors give it, with the check every
// index into it gets before it is followed.
struct FileReader {
    FileReader(const std::string& path, const tinygltf::Model& gltf) : path_(path), gltf_(gltf) {}

    template <typename T>
    void checkIndex(int index, const std::vector<T>& list, const std::string& what) const {
        if (index < 0 || size_t(index) >= list.size())
            fail(path_, what + " " + std::to_string(index) + " does not exist (" + std::to_string(list.size()) + " defined)");
    }

    const std::string& path_;
    const tinygltf::Model& gltf_;
};

// The file's bytes checked where tinygltf would misread them (the GLB
// container, the JSON's depth, empty buffers), then parsed by tinygltf with
// file access only inside the model's folder and images kept undecoded.
tinygltf::Model parseFile(const std::vector<unsigned char>& bytes, const std::string& path);

// Every buffer view inside its buffer (gltf_geometry.cpp).
void checkBufferViews(const FileReader& file);

// Whether a primitive mode (glTF's, a valid one) draws points or lines.
inline bool strokeMode(int mode) {
    return mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
           mode == TINYGLTF_MODE_LINE_STRIP;
}

// One primitive's triangles and attributes, checked and decoded, in model
// space; nullopt for points and lines (strokeMode), which
// readStrokePrimitive reads. Tangents are generated where its material has
// a normal map and the file none.
std::optional<MeshPart> readPrimitive(const FileReader& file, const tinygltf::Primitive& primitive,
                                      const std::vector<Material>& materials);

// A POINTS, LINES, LINE_LOOP or LINE_STRIP primitive's positions, COLOR_0
// and material, checked, in model space, its loops and strips made lists.
StrokePart readStrokePrimitive(const FileReader& file, const tinygltf::Primitive& primitive);

// Every material of the file, and the textures they read, each image
// decoded once (with a size cap) by stb_image.
struct Materials {
    std::vector<Material> materials;
    std::vector<Texture> textures;
};
Materials readMaterials(const FileReader& file);

}  // namespace illum::gltf
