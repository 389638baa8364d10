#include "shader_modules.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "errors.h"
#include "vk_check.h"

namespace illum {

namespace {

// A driver may crash on a damaged module (lavapipe does on a truncated one),
// so illum checks the structure before it hands the words over: the header,
// and an instruction stream that ends exactly at the end of the file, holds
// an entry point and ends with OpFunctionEnd, as every module's last section
// (function definitions) does; a file cut short anywhere fails one of these.
void checkSpirvStructure(const std::string& path, const std::vector<uint32_t>& code) {
    constexpr uint32_t kOpEntryPoint = 15, kOpFunctionEnd = 56;
    auto corrupt = [&](const std::string& problem) {
        throw Error(path + ": corrupt SPIR-V, " + problem + " (rebuild illum)");
    };
    if (code[1] > 0x00010600u || code[3] == 0 || code[4] != 0) corrupt("bad header");
    bool entryPoint = false;
    uint32_t lastOpcode = 0;
    for (size_t at = 5; at < code.size();) {
        uint32_t words = code[at] >> 16;
        if (words == 0 || words > code.size() - at) corrupt("an instruction runs past the end");
        lastOpcode = code[at] & 0xffffu;
        entryPoint |= lastOpcode == kOpEntryPoint;
        at += words;
    }
    if (!entryPoint) corrupt("no entry point");
    if (lastOpcode != kOpFunctionEnd) corrupt("it ends inside a function");
}

// Where an installed illum keeps its shaders: ../share/illum/shaders from
// the folder of the running executable (the prefix's bin/), or "" where
// the executable's path cannot be read.
std::string installedShaderFolder() {
    std::error_code error;
    std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error || executable.empty()) return "";
    return (executable.parent_path() / ".." / "share" / "illum" / "shaders").lexically_normal().string();
}

}  // namespace

std::string shaderFolder() {
    const char* overrideDir = std::getenv("ILLUM_SHADER_DIR");
    if (overrideDir && *overrideDir) return overrideDir;  // as set, even where it is wrong: the error says so
    std::vector<std::string> places = {installedShaderFolder(), ILLUM_DEFAULT_SHADER_DIR};
    std::string looked;
    for (const std::string& place : places) {
        if (place.empty()) continue;
        std::error_code error;
        if (std::filesystem::is_directory(place, error)) return place;
        looked += (looked.empty() ? "" : ", ") + place;
    }
    throw Error("no shader folder: looked in " + looked + " (build illum, install it, or set ILLUM_SHADER_DIR)");
}

OwnedShaderModule loadShaderModule(VkDevice device, const std::string& name) {
    return loadShaderModuleFile(device, shaderFolder() + "/" + name + ".spv");
}


OwnedShaderModule loadShaderModuleFile(VkDevice device, const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw Error(path + ": shader not found (build illum, or set ILLUM_SHADER_DIR)");
    std::streamsize size = in.tellg();
    constexpr uint32_t kSpirvMagic = 0x07230203;
    std::vector<uint32_t> code(size_t(size > 0 ? size : 0) / 4);
    in.seekg(0);
    if (size < 20 || size % 4 != 0 || !in.read(reinterpret_cast<char*>(code.data()), size) ||
        code[0] != kSpirvMagic)
        throw Error(path + ": not a SPIR-V file (rebuild illum)");
    checkSpirvStructure(path, code);
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = size_t(size);
    info.pCode = code.data();
    VkShaderModule module;
    VK_CHECK_CREATE(vkCreateShaderModule(device, &info, nullptr, &module));
    return OwnedShaderModule(device, module);
}

}  // namespace illum
