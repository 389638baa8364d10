// The fault sweeps: one illum command run with ILLUM_FAIL_ALLOCATION (or
// ILLUM_FAIL_SUBMIT) = 1, 2, ... until it succeeds. Every run before that
// must end as a user should see it: one line on stderr naming the injected
// fault, exit status 1 and no output file. The commands run with
// --validation, whose layer reports any object left undestroyed at
// vkDestroyDevice: a leak on a failure path is a second line.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "run_illum.h"

namespace illum::test {

struct SweepResult {
    int faultPoints = 0;  // how many calls could be made to fail
    int runs = 0;         // how many of them were tried
    std::vector<std::string> errors;
};

// A run of like fault points that the sweep may sample rather than try one
// by one: consecutive failures whose message contains one of `messages`
// (say, the pipelines the demo compiles up front) are tried every
// `stride`-th. Each unwinds the same objects, and the sweep goes back over
// the tail of a stride that passed the run's end, so no other point is skipped.
struct SweepSampling {
    std::vector<std::string> messages;
    int stride = 1;
};

// `command` is illum's arguments, --validation included; it must write `output`.
inline SweepResult sweepFaults(const std::string& variable, const std::vector<std::string>& command,
                               const std::string& output, const std::string& dir, const SweepSampling& sampling = {}) {
    SweepResult result;
    std::filesystem::remove(output);
    constexpr int kMaxPoints = 1000;  // far more than a command makes; stops a sweep that never succeeds
    bool previousAlike = false;       // the last run failed with one of sampling.messages
    int strideFrom = 0;               // the point the last stride started from; 0: the last step was 1
    int noStrideBelow = 0;            // after an overshoot: one by one up to here
    for (int n = 1; n <= kMaxPoints;) {
        std::string setting = variable + "=" + std::to_string(n);
        Outcome run = runIllum(command, dir, {setting});
        ++result.runs;
        bool alike = run.status != 0 && std::any_of(sampling.messages.begin(), sampling.messages.end(),
                                                    [&](const std::string& m) { return run.err.find(m) != std::string::npos; });
        if (strideFrom && !alike) {  // the stride went past the end of the run: try its tail one by one
            noStrideBelow = n;
            n = strideFrom + 1;
            strideFrom = 0;
            previousAlike = true;
            std::filesystem::remove(output);
            continue;
        }
        if (run.status == 0) {
            EXPECT_TRUE(std::filesystem::exists(output)) << setting;
            return result;
        }
        result.faultPoints = std::max(result.faultPoints, n);
        result.errors.push_back(run.err);
        EXPECT_EQ(run.status, 1) << setting << ": " << run.err;
        EXPECT_EQ(lineCount(run.err), 1u) << setting << ": " << run.err;
        EXPECT_EQ(run.err.rfind("illum: ", 0), 0u) << setting << ": " << run.err;
        EXPECT_NE(run.err.find("[injected: " + setting + "]"), std::string::npos) << run.err;
        EXPECT_FALSE(std::filesystem::exists(output)) << setting;
        if (testing::Test::HasFailure()) return result;  // one broken path is enough to read
        bool stride = alike && previousAlike && sampling.stride > 1 && n >= noStrideBelow;
        strideFrom = stride ? n : 0;
        n += stride ? sampling.stride : 1;
        previousAlike = alike;
    }
    ADD_FAILURE() << "the command never succeeded in " << kMaxPoints << " tries";
    return result;
}

inline bool anyContains(const std::vector<std::string>& errors, const std::string& text) {
    return std::any_of(errors.begin(), errors.end(), [&](const std::string& e) { return e.find(text) != std::string::npos; });
}

}  // namespace illum::test
