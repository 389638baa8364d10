#include "pipeline_cache.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "shader_modules.h"
#include "startup_phases.h"
#include "vk_check.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'i', 'l', 'l', 'u', 'm', 'p', 'c', '1'};
// The header: the magic, vendor, device, driver, UUID, shader hash, data size, data hash.
constexpr size_t kHeaderBytes = sizeof(kMagic) + 3 * 4 + VK_UUID_SIZE + 3 * 8;
// Larger than any cache illum's pipelines make (a few MB): a bigger file is not ours.
constexpr uint64_t kMaxDataBytes = uint64_t(1) << 30;

uint64_t fnv1a(const uint8_t* bytes, size_t size, uint64_t hash = 0xcbf29ce484222325ull) {
    for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}

template <typename T>
void put(std::vector<uint8_t>& out, T value) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.insert(out.end(), bytes, bytes + sizeof(T));
}

template <typename T>
T get(const std::vector<uint8_t>& in, size_t& at) {
    T value;
    std::memcpy(&value, in.data() + at, sizeof(T));
    at += sizeof(T);
    return value;
}

// $XDG_CACHE_HOME/illum, else $HOME/.cache/illum, else "" (nowhere to keep it).
fs::path cacheFolder() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg == '/') return fs::path(xdg) / "illum";
    const char* home = std::getenv("HOME");
    if (home && *home) return fs::path(home) / ".cache" / "illum";
    return {};
}

std::string hex(uint64_t value, int digits) {
    char text[24];
    std::snprintf(text, sizeof(text), "%0*llx", digits, static_cast<unsigned long long>(value));
    return text;
}

std::vector<uint8_t> readFile(const fs::path& path, bool& present) {
    std::ifstream in(path, std::ios::binary);
    present = bool(in);
    if (!present) return {};
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void note(const std::string& text) { std::fprintf(stderr, "illum: note: %s\n", text.c_str()); }

}  // namespace

uint64_t illumShaderHash() {
    std::vector<fs::path> files;
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(shaderFolder(), error))
        if (entry.path().extension() == ".spv") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    uint64_t hash = fnv1a(nullptr, 0);
    for (const fs::path& file : files) {
        const std::string name = file.filename().string();
        hash = fnv1a(reinterpret_cast<const uint8_t*>(name.data()), name.size(), hash);
        bool present;
        std::vector<uint8_t> bytes = readFile(file, present);
        hash = fnv1a(bytes.data(), bytes.size(), hash);
    }
    return hash;
}

std::vector<uint8_t> PipelineCacheFile::encode(const Identity& identity, const std::vector<uint8_t>& data) {
    std::vector<uint8_t> out(kMagic, kMagic + sizeof(kMagic));
    put(out, identity.vendor);
    put(out, identity.device);
    put(out, identity.driver);
    out.insert(out.end(), identity.uuid, identity.uuid + VK_UUID_SIZE);
    put(out, identity.shaders);
    put(out, uint64_t(data.size()));
    put(out, fnv1a(data.data(), data.size()));
    out.insert(out.end(), data.begin(), data.end());
    return out;
}

std::vector<uint8_t> PipelineCacheFile::decode(const Identity& identity, const std::vector<uint8_t>& file,
                                               std::string& problem, bool& foreignShaders) {
    foreignShaders = false;
    if (file.size() < kHeaderBytes || std::memcmp(file.data(), kMagic, sizeof(kMagic)) != 0) {
        problem = file.size() < kHeaderBytes ? "shorter than its header" : "not an illum pipeline cache";
        return {};
    }
    size_t at = sizeof(kMagic);
    const uint32_t vendor = get<uint32_t>(file, at), device = get<uint32_t>(file, at), driver = get<uint32_t>(file, at);
    const bool sameUuid = std::memcmp(file.data() + at, identity.uuid, VK_UUID_SIZE) == 0;
    at += VK_UUID_SIZE;
    const uint64_t shaders = get<uint64_t>(file, at), size = get<uint64_t>(file, at), hash = get<uint64_t>(file, at);
    if (vendor != identity.vendor || device != identity.device || driver != identity.driver || !sameUuid) {
        problem = "from another device or driver";
        return {};
    }
    if (size > kMaxDataBytes || size != file.size() - kHeaderBytes) {
        problem = "cut short or overlong (" + std::to_string(file.size() - kHeaderBytes) + " bytes of data, its header says " +
                  std::to_string(size) + ")";
        return {};
    }
    std::vector<uint8_t> data(file.begin() + long(kHeaderBytes), file.end());
    if (fnv1a(data.data(), data.size()) != hash) {
        problem = "corrupt (its checksum does not match)";
        return {};
    }
    if (shaders != identity.shaders) {
        foreignShaders = true;  // made by another build's shaders: stale, not wrong
        return {};
    }
    return data;
}

PipelineCacheFile::PipelineCacheFile(VkDevice device, const VkPhysicalDeviceProperties& properties, bool enabled)
    : device_(device) {
    std::vector<uint8_t> data;
    if (enabled) {
        PhaseTimer phase("pipeline cache: read");
        identity_.vendor = properties.vendorID;
        identity_.device = properties.deviceID;
        identity_.driver = properties.driverVersion;
        std::memcpy(identity_.uuid, properties.pipelineCacheUUID, VK_UUID_SIZE);
        identity_.shaders = illumShaderHash();
        const fs::path folder = cacheFolder();
        if (!folder.empty()) {
            std::string uuid;
            for (uint8_t byte : identity_.uuid) uuid += hex(byte, 2);
            path_ = (folder / ("pipelines-" + hex(identity_.vendor, 4) + "-" + hex(identity_.device, 4) + "-" +
                               hex(identity_.driver, 8) + "-" + uuid + ".bin"))
                        .string();
            bool present = false;
            std::vector<uint8_t> file = readFile(path_, present);
            std::string problem;
            bool foreignShaders = false;
            if (present) data = decode(identity_, file, problem, foreignShaders);
            if (!problem.empty()) note("pipeline cache " + path_ + " ignored: " + problem);
            phase.setDetail(!present         ? "none yet at " + path_
                            : foreignShaders ? "made by other shaders, replaced at the end: " + path_
                            : problem.empty() ? std::to_string(data.size()) + " bytes from " + path_
                                              : "ignored");
        } else {
            phase.setDetail("none: neither XDG_CACHE_HOME nor HOME is set");
        }
    }
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = data.size();
    info.pInitialData = data.empty() ? nullptr : data.data();
    VkPipelineCache cache;
    VK_CHECK_CREATE(vkCreatePipelineCache(device, &info, nullptr, &cache));
    cache_ = OwnedPipelineCache(device, cache);
    loadedBytes_ = data.size();
    loadedHash_ = fnv1a(data.data(), data.size());
}

PipelineCacheFile::~PipelineCacheFile() {
    try {
        if (!path_.empty()) write();
    } catch (const std::exception& e) {
        note("pipeline cache " + path_ + " not written: " + e.what());
    }
}

void PipelineCacheFile::write() const {
    size_t size = 0;
    if (vkGetPipelineCacheData(device_, cache_, &size, nullptr) != VK_SUCCESS) return;
    std::vector<uint8_t> data(size);
    if (vkGetPipelineCacheData(device_, cache_, &size, data.data()) != VK_SUCCESS) return;
    data.resize(size);
    if (data.size() == loadedBytes_ && fnv1a(data.data(), data.size()) == loadedHash_) return;  // nothing new
    PhaseTimer phase("pipeline cache: write");
    phase.setDetail(std::to_string(data.size()) + " bytes to " + path_);
    const std::vector<uint8_t> file = encode(identity_, data);
    // Another process may write the same file at once: each writes its own
    // temporary file and renames it over the old one, so the file is always
    // one whole cache.
    const fs::path target(path_);
    fs::create_directories(target.parent_path());
    const fs::path temporary = target.string() + ".tmp." + std::to_string(getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(file.data()), std::streamsize(file.size()));
        out.close();
        if (!out) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw std::runtime_error("could not write " + temporary.string());
        }
    }
    std::error_code error;
    fs::rename(temporary, target, error);
    if (error) {
        fs::remove(temporary, error);
        throw std::runtime_error("could not rename its temporary file into place");
    }
}

}  // namespace illum
