#include "shader_modules.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "errors.h"
#include "vk_check.h"

namespace illum {

VkShaderModule loadShaderModule(VkDevice device, const std::string& name) {
    const char* overrideDir = std::getenv("ILLUM_SHADER_DIR");
    std::string path = std::string(overrideDir && *overrideDir ? overrideDir : ILLUM_DEFAULT_SHADER_DIR) +
                       "/" + name + ".spv";
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw Error(path + ": shader not found (build illum, or set ILLUM_SHADER_DIR)");
    std::streamsize size = in.tellg();
    constexpr uint32_t kSpirvMagic = 0x07230203;
    std::vector<uint32_t> code(size_t(size > 0 ? size : 0) / 4);
    in.seekg(0);
    if (size < 20 || size % 4 != 0 || !in.read(reinterpret_cast<char*>(code.data()), size) ||
        code[0] != kSpirvMagic)
        throw Error(path + ": not a SPIR-V file (rebuild illum)");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = size_t(size);
    info.pCode = code.data();
    VkShaderModule module;
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
    return module;
}

}  // namespace illum
