// Scene files (docs/scene-format.md) through parseSceneJson and the final
// scene check, as `illum render scene.json` reads them.
#include "fuzz_target.h"
#include "scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    return illum::fuzz::refusedOrLoaded([&] { illum::parseSceneJson(text, illum::fuzz::kInputFolder + "scene.json"); });
}
