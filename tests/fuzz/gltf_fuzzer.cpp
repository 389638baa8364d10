// glTF and GLB bytes through illum's pre-checks, tinygltf, illum's checks
// after it, and the scene a model becomes (`illum render model.glb`).
#include <vector>

#include "fuzz_target.h"
#include "gltf_loader.h"
#include "scene_builder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<unsigned char> bytes(data, data + size);
    return illum::fuzz::refusedOrLoaded([&] {
        const std::string path = illum::fuzz::kInputFolder + "model.gltf";
        illum::Scene scene = illum::sceneFromModel(illum::loadGltfFromMemory(bytes, path));
        illum::checkScene(scene, path);
    });
}
