// Radiance .hdr files through decodeHdrMap, as `--environment FILE` reads
// them: each is refused or decodes to a map whose every value is finite,
// at least 0 and at most the 1e30 that the reader promises.
#include <stdexcept>
#include <vector>

#include "environment_sources.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<unsigned char> bytes(data, data + size);
    return illum::fuzz::refusedOrLoaded([&] {
        illum::EquirectMap map = illum::decodeHdrMap(bytes, "fuzz.hdr");
        for (const glm::vec3& texel : map.texels)
            for (int k = 0; k < 3; ++k)
                if (!(texel[k] >= 0.0f && texel[k] <= 1e30f)) throw std::logic_error("a texel out of bounds");
    });
}
