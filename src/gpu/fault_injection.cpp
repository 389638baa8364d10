#include "fault_injection.h"

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace illum {
namespace {

// ILLUM_FAULT_CENSUS's file, opened on the first fault point; never closed,
// since points are counted until the process exits.
class Census {
public:
    void record(const char* variable, uint64_t n, const char* call, const char* site) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!opened_) {
            opened_ = true;
            if (const char* path = std::getenv("ILLUM_FAULT_CENSUS")) file_ = std::fopen(path, "a");
        }
        if (!file_) return;
        std::string name(call);
        name = name.substr(0, name.find('('));
        std::fprintf(file_, "%s %llu %s %s\n", variable, static_cast<unsigned long long>(n), name.c_str(), site);
        std::fflush(file_);  // a run that fails later still leaves its points
    }

private:
    std::mutex mutex_;
    bool opened_ = false;
    std::FILE* file_ = nullptr;
};

struct FaultPoint {
    const char* variable;
    uint64_t failAt = 0;  // 0: never
    bool census = std::getenv("ILLUM_FAULT_CENSUS") != nullptr;
    std::atomic<uint64_t> count{0};

    explicit FaultPoint(const char* name) : variable(name) {
        if (const char* value = std::getenv(name)) failAt = std::strtoull(value, nullptr, 10);
    }
};

Census& census() {
    static Census file;
    return file;
}
FaultPoint& allocations() {
    static FaultPoint point("ILLUM_FAIL_ALLOCATION");
    return point;
}
FaultPoint& submissions() {
    static FaultPoint point("ILLUM_FAIL_SUBMIT");
    return point;
}

thread_local std::string lastInjected;

bool due(FaultPoint& point, const char* call, const char* site) {
    uint64_t n = point.count.fetch_add(1, std::memory_order_relaxed) + 1;
    if (point.census) census().record(point.variable, n, call, site);
    if (point.failAt == 0 || n != point.failAt) return false;
    lastInjected = std::string(point.variable) + "=" + std::to_string(n);
    return true;
}

}  // namespace

bool allocationFaultDue(const char* call, const char* site) { return due(allocations(), call, site); }
bool submitFaultDue(const char* call, const char* site) { return due(submissions(), call, site); }
const char* injectedFaultName() { return lastInjected.c_str(); }
bool faultPointsCounted() {
    return allocations().failAt || submissions().failAt || allocations().census;
}

}  // namespace illum
