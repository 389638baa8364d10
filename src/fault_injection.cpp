#include "fault_injection.h"

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace illum {
namespace {

struct FaultPoint {
    const char* variable;
    uint64_t failAt = 0;  // 0: never
    std::atomic<uint64_t> count{0};

    explicit FaultPoint(const char* name) : variable(name) {
        if (const char* value = std::getenv(name)) failAt = std::strtoull(value, nullptr, 10);
    }
};

FaultPoint& allocations() {
    static FaultPoint point("ILLUM_FAIL_ALLOCATION");
    return point;
}
FaultPoint& submissions() {
    static FaultPoint point("ILLUM_FAIL_SUBMIT");
    return point;
}

thread_local std::string lastInjected;

bool due(FaultPoint& point) {
    uint64_t n = point.count.fetch_add(1, std::memory_order_relaxed) + 1;
    if (point.failAt == 0 || n != point.failAt) return false;
    lastInjected = std::string(point.variable) + "=" + std::to_string(n);
    return true;
}

}  // namespace

bool allocationFaultDue() { return due(allocations()); }
bool submitFaultDue() { return due(submissions()); }
const char* injectedFaultName() { return lastInjected.c_str(); }

}  // namespace illum
