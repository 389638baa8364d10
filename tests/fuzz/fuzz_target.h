// What every fuzz target shares: an input either loads or is refused with an
// illum::Error. Anything else, another exception, a crash, a sanitizer
// report, is a finding: the exception escapes and libFuzzer reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "errors.h"
#include "scene.h"
#include "scene_checks.h"

namespace illum::fuzz {

// A folder that does not exist: relative file references in the input
// (meshes, buffers, images) resolve there and are refused, as they are for
// a user's file whose neighbours are missing.
inline const std::string kInputFolder = "/nonexistent/illum-fuzz/";

template <typename Load>
int refusedOrLoaded(Load&& load) {
    try {
        load();
    } catch (const illum::Error&) {
        // The clean refusal every bad input must get.
    }
    return 0;
}

}  // namespace illum::fuzz
