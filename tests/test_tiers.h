// The two tiers of the suite (tests/README.md, "Tiers"): the quick tier
// samples what the full tier does exhaustively. Every sample is seeded by
// ILLUM_SWEEP_SEED (default 1), so that a failure can be run again as it
// was, and another seed samples other points.
#pragma once

#include <cstdlib>

namespace illum::test {

// What a test of a sweep does: try every case (the full tier) or a sample
// of them (the quick tier).
enum class Sweep { Every, Sample };

inline unsigned sweepSeed() {
    const char* seed = std::getenv("ILLUM_SWEEP_SEED");
    return seed ? unsigned(std::strtoul(seed, nullptr, 10)) : 1u;
}

}  // namespace illum::test
