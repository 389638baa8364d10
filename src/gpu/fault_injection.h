// Test switches that make one Vulkan call fail the way a real fault would,
// so that the tests can show every failure path ends in a clean error with
// nothing leaked. Read once from the environment:
//   ILLUM_FAIL_ALLOCATION=N  the Nth object creation or memory allocation of
//                            the process (counting from 1) returns
//                            VK_ERROR_OUT_OF_DEVICE_MEMORY for memory and
//                            VK_ERROR_OUT_OF_HOST_MEMORY for any other object
//   ILLUM_FAIL_SUBMIT=N      the Nth queue submission returns VK_ERROR_DEVICE_LOST
//   ILLUM_FAULT_CENSUS=PATH  each call that could be failed appends one line
//                            "VARIABLE N CALL FILE:LINE" to PATH: the fault
//                            sweeps' list of points, and where each one is
// Unset (the normal case), each check is one relaxed atomic increment.
// VK_CHECK_CREATE and VK_CHECK_SUBMIT (vk_check.h) are where the calls ask.
#pragma once

#define ILLUM_FAULT_STRINGIFY_(x) #x
#define ILLUM_FAULT_STRINGIFY(x) ILLUM_FAULT_STRINGIFY_(x)
// The call site a fault point is counted at, for the census.
#define ILLUM_FAULT_SITE __FILE__ ":" ILLUM_FAULT_STRINGIFY(__LINE__)

namespace illum {

// Counts one creation or allocation, `call` (its text; the census keeps the
// name before the parenthesis) at `site`; true when it is the one to fail.
bool allocationFaultDue(const char* call, const char* site);
// Counts one queue submission; true when it is the one to fail.
bool submitFaultDue(const char* call, const char* site);
// "ILLUM_FAIL_ALLOCATION=7" when the last failure was injected, else "".
const char* injectedFaultName();
// True where a variable above is set: the calls' order must then be the
// same in every run (work that could run on worker threads runs on one).
bool faultPointsCounted();

}  // namespace illum
