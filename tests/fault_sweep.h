// The fault sweeps: one illum command run with ILLUM_FAIL_ALLOCATION (or
// ILLUM_FAIL_SUBMIT) = N for fault points N of the command. A first run with
// no fault and ILLUM_FAULT_CENSUS lists the points and the call site of each
// (src/gpu/fault_injection.h); it must succeed and write its output. Each run
// with a fault must end as a user should see it: one line on stderr naming
// the injected fault, exit status 1 and no output file. The commands run with
// --validation, whose layer reports any object left undestroyed at
// vkDestroyDevice: a leak on a failure path is a second line.
//
// Two kinds of sweep (tests/README.md, "Tiers"):
// - Sweep::Every (the full tier) tries every point;
// - Sweep::Sample (the quick tier) tries the first point at each call site,
//   so that every failure path of the command is taken once, and every
//   kSampleEvery-th point from an offset chosen by the seed (test_tiers.h),
//   which catches what depends on the objects made before the point rather
//   than on the site.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_illum.h"
#include "test_tiers.h"

namespace illum::test {

struct FaultPoint {
    std::string call;  // vkCreateBuffer
    std::string site;  // its file and line: one failure path
};

struct SweepResult {
    int faultPoints = 0;  // how many calls could be made to fail (the census)
    int runs = 0;         // how many of them were tried
    std::vector<std::string> errors;
    std::set<std::string> calls;  // every call the census lists
};

// How far apart a sample's evenly spaced points are.
inline constexpr int kSampleEvery = 16;

// Runs `command` with no fault and lists its points of `variable`, in order.
inline std::vector<FaultPoint> faultCensus(const std::string& variable, const std::vector<std::string>& command,
                                           const std::string& output, const std::string& dir) {
    std::string list = dir + "/census.txt";
    std::filesystem::remove(list);
    std::filesystem::remove(output);
    Outcome run = runIllum(command, dir, {"ILLUM_FAULT_CENSUS=" + list});
    EXPECT_EQ(run.status, 0) << "without a fault the command must succeed: " << run.err;
    EXPECT_TRUE(std::filesystem::exists(output)) << "without a fault the command must write " << output;
    std::vector<FaultPoint> points;
    std::istringstream lines(slurp(list));
    std::string name, call, site;
    size_t n;
    while (lines >> name >> n >> call >> site) {
        if (name != variable) continue;
        if (points.size() < n) points.resize(n);
        points[n - 1] = {call, site};
    }
    EXPECT_FALSE(points.empty()) << "the census lists no point of " << variable;
    for (size_t i = 0; i < points.size(); ++i) EXPECT_FALSE(points[i].call.empty()) << "the census misses point " << i + 1;
    return points;
}

// The points (counting from 1) that a sweep of `kind` tries.
inline std::vector<int> pointsToTry(const std::vector<FaultPoint>& points, Sweep kind, const std::string& sampleEndsAt) {
    std::vector<int> chosen;
    int count = int(points.size());
    if (kind == Sweep::Every) {
        for (int i = 1; i <= count; ++i) chosen.push_back(i);
        return chosen;
    }
    for (int i = 0; i < count && !sampleEndsAt.empty(); ++i)
        if (points[i].call == sampleEndsAt) {
            count = i + 1;
            break;
        }
    std::set<std::string> sites;
    for (int i = 0; i < count; ++i)
        if (sites.insert(points[i].site).second) chosen.push_back(i + 1);
    for (int n = 1 + int(sweepSeed() % kSampleEvery); n <= count; n += kSampleEvery) chosen.push_back(n);
    std::sort(chosen.begin(), chosen.end());
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    return chosen;
}

// `command` is illum's arguments, --validation included; it must write `output`.
// A sample may end at the first point at one call (`sampleEndsAt`, say the
// demo's first vkCreateShaderModule): for a command whose later points are
// all at call sites that other samples fail, behind a costly step.
inline SweepResult sweepFaults(Sweep kind, const std::string& variable, const std::vector<std::string>& command,
                               const std::string& output, const std::string& dir, const std::string& sampleEndsAt = "") {
    SweepResult result;
    std::vector<FaultPoint> points = faultCensus(variable, command, output, dir);
    result.faultPoints = int(points.size());
    if (testing::Test::HasFailure()) return result;
    for (const FaultPoint& p : points) result.calls.insert(p.call);
    std::vector<int> chosen = pointsToTry(points, kind, sampleEndsAt);
    std::string how = kind == Sweep::Every ? "every one"
                                           : "each call site's first, every " + std::to_string(kSampleEvery) +
                                                 "th from seed " + std::to_string(sweepSeed());
    if (kind == Sweep::Sample && !sampleEndsAt.empty()) how += ", up to the first " + sampleEndsAt;
    std::printf("sweep: %s, %zu fault points, trying %zu: %s; up to point %d\n", variable.c_str(), points.size(),
                chosen.size(), how.c_str(), chosen.empty() ? 0 : chosen.back());
    for (int n : chosen) {
        std::filesystem::remove(output);
        std::string setting = variable + "=" + std::to_string(n);
        std::string where = setting + " (" + points[n - 1].call + " at " + points[n - 1].site + ")";
        Outcome run = runIllum(command, dir, {setting});
        ++result.runs;
        result.errors.push_back(run.err);
        EXPECT_EQ(run.status, 1) << where << ": " << run.err;
        EXPECT_EQ(lineCount(run.err), 1u) << where << ": " << run.err;
        EXPECT_EQ(run.err.rfind("illum: ", 0), 0u) << where << ": " << run.err;
        EXPECT_NE(run.err.find("[injected: " + setting + "]"), std::string::npos) << where << ": " << run.err;
        // The run failed where the census said it would (memory failures say how much, not the call).
        std::string named = points[n - 1].call == "vkAllocateMemory" ? "memory allocating" : points[n - 1].call + " returned";
        EXPECT_NE(run.err.find(named), std::string::npos) << where << ": " << run.err;
        EXPECT_FALSE(std::filesystem::exists(output)) << where;
        if (testing::Test::HasFailure()) return result;  // one broken path is enough to read
    }
    return result;
}

inline bool anyContains(const std::vector<std::string>& errors, const std::string& text) {
    return std::any_of(errors.begin(), errors.end(), [&](const std::string& e) { return e.find(text) != std::string::npos; });
}

}  // namespace illum::test
