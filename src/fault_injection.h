// Test switches that make one Vulkan call fail the way a real fault would,
// so that the tests can show every failure path ends in a clean error with
// nothing leaked. Read once from the environment:
//   ILLUM_FAIL_ALLOCATION=N  the Nth object creation or memory allocation of
//                            the process (counting from 1) returns
//                            VK_ERROR_OUT_OF_DEVICE_MEMORY for memory and
//                            VK_ERROR_OUT_OF_HOST_MEMORY for any other object
//   ILLUM_FAIL_SUBMIT=N      the Nth queue submission returns VK_ERROR_DEVICE_LOST
// Unset (the normal case), each check is one relaxed atomic increment.
// VK_CHECK_CREATE and VK_CHECK_SUBMIT (vk_check.h) are where the calls ask.
#pragma once

namespace illum {

// Counts one creation or allocation; true when it is the one to fail.
bool allocationFaultDue();
// Counts one queue submission; true when it is the one to fail.
bool submitFaultDue();
// "ILLUM_FAIL_ALLOCATION=7" when the last failure was injected, else "".
const char* injectedFaultName();

}  // namespace illum
