// The parameters of procedural scenes and meshes, builtin:NAME?key=value&...
// The first byte picks a scene (even) or a mesh placed as a scene (odd).
#include "builtin_meshes.h"
#include "builtin_scenes.h"
#include "fuzz_target.h"
#include "scene_builder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    std::string spec = "builtin:" + std::string(reinterpret_cast<const char*>(data) + 1, size - 1);
    bool scene = data[0] % 2 == 0;
    return illum::fuzz::refusedOrLoaded([&] {
        illum::Scene built = scene ? illum::builtinScene(spec) : illum::sceneFromModel(illum::builtinMesh(spec));
        illum::checkScene(built, spec);
    });
}
