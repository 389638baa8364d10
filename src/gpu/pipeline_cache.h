// The pipelines' cache on disk: a VkPipelineCache that every pipeline is
// created through, read at start from one file per device and driver and
// written back at the end when the driver's data changed, so that a later
// run finds what this one compiled. The file lives in
// $XDG_CACHE_HOME/illum/ (else ~/.cache/illum/), named by the device's
// vendor, device, driver version and pipelineCacheUUID; its header repeats
// them with a hash of illum's SPIR-V and a checksum of the data. A file that
// is corrupt, cut short or from another device is ignored with one note
// line; one from other shaders is replaced without one. docs/design.md,
// "What a pipeline costs to create", says how much each driver honours it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "vk_handle.h"

namespace illum {

class PipelineCacheFile {
public:
    // `enabled` false (--no-pipeline-cache): an empty cache in memory, never read or written.
    PipelineCacheFile(VkDevice device, const VkPhysicalDeviceProperties& properties, bool enabled);
    // Writes the file back (a temporary file, then a rename) where the data changed.
    ~PipelineCacheFile();
    PipelineCacheFile(const PipelineCacheFile&) = delete;
    PipelineCacheFile& operator=(const PipelineCacheFile&) = delete;

    VkPipelineCache handle() const { return cache_; }
    // Where the file is, or "" where there is none (disabled, or no folder to keep it in).
    const std::string& path() const { return path_; }

    // The file's bytes for `data` (the header, then the data), and the data
    // back from them: empty with `problem` set where they are not a file of
    // this device and these shaders. Exposed for the tests.
    struct Identity {
        uint32_t vendor = 0, device = 0, driver = 0;
        uint8_t uuid[VK_UUID_SIZE] = {};
        uint64_t shaders = 0;  // illumShaderHash()
    };
    static std::vector<uint8_t> encode(const Identity& identity, const std::vector<uint8_t>& data);
    static std::vector<uint8_t> decode(const Identity& identity, const std::vector<uint8_t>& file, std::string& problem,
                                       bool& foreignShaders);

private:
    void write() const;

    VkDevice device_;
    Identity identity_;
    std::string path_;
    size_t loadedBytes_ = 0;  // the data read; the file is written only when the driver's differs
    uint64_t loadedHash_ = 0;
    OwnedPipelineCache cache_;
};

// The FNV-1a hash of every .spv file in the shader folder (shaderFolder),
// names and bytes in name order: a rebuilt shader is another cache.
uint64_t illumShaderHash();

}  // namespace illum
